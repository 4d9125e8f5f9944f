#include "io/yaml_field.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

namespace dropgrid {
namespace {

std::string join(std::initializer_list<std::string_view> words) {
  std::string s;
  for (auto w : words) s += (s.empty() ? "" : ", ") + std::string(w);
  return s;
}

}  // namespace

YamlField::YamlField(const YamlDocument& document, const std::string& file)
    : doc_(&document), node_(document.root()), file_(&file) {}

std::string YamlField::shown() const {
  if (is_map()) return "a map";
  if (is_sequence()) return "a list";
  if (is_null()) return "nothing";
  std::string s(1, '\'');
  s.append(scalar()).push_back('\'');
  return s;
}

SourceLocation YamlField::location() const { return doc_->location(node_); }

void YamlField::fail(const std::string& message) const {
  throw input_error(*file_, location(), key_, message);
}

void YamlField::require_map() const {
  if (!is_map()) fail("expected a map of keys, got " + shown());
}

void YamlField::require_sequence() const {
  if (!is_sequence()) fail("expected a list, got " + shown());
}

void YamlField::check_keys(std::initializer_list<std::string_view> allowed,
                           std::initializer_list<std::string_view> required) const {
  require_map();
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < size(); ++i) {
    const YamlDocument::Index k = doc_->key(node_, i);
    const bool plain = doc_->kind(k) == YamlDocument::Kind::scalar;
    const std::string_view name = plain ? doc_->text(k) : std::string_view();
    const YamlField key_field = child(k, key_.empty() ? std::string(name) : key_ + "." + std::string(name));
    if (!plain) key_field.fail("a key must be a plain word");
    bool known = false;
    for (auto a : allowed) known = known || a == name;
    if (!known) key_field.fail("unknown key '" + std::string(name) + "' (expected one of: " + join(allowed) + ")");
    if (!seen.insert(name).second) key_field.fail("duplicate key '" + std::string(name) + "'");
  }
  for (auto r : required)
    if (!seen.count(r)) fail("missing required key '" + std::string(r) + "'");
}

bool YamlField::has(std::string_view name) const { return doc_->find(node_, name) != YamlDocument::npos; }

std::optional<YamlField> YamlField::get(std::string_view name) const {
  const YamlDocument::Index v = doc_->find(node_, name);
  if (v == YamlDocument::npos) return std::nullopt;
  const std::string n(name);
  return child(v, key_.empty() ? n : key_ + "." + n);
}

YamlField YamlField::at(std::string_view name) const {
  auto f = get(name);
  if (!f) fail("missing required key '" + std::string(name) + "'");
  return *f;
}

std::vector<std::pair<YamlField, YamlField>> YamlField::entries() const {
  require_map();
  std::vector<std::pair<YamlField, YamlField>> out;
  out.reserve(size());
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < size(); ++i) {
    const YamlDocument::Index k = doc_->key(node_, i);
    const bool plain = doc_->kind(k) == YamlDocument::Kind::scalar;
    const std::string name = plain ? std::string(doc_->text(k)) : std::string("?");
    std::string path = key_.empty() ? name : key_ + "." + name;
    YamlField key_field = child(k, path);
    if (!plain) key_field.fail("a key must be a plain word or number");
    if (!seen.insert(doc_->text(k)).second) key_field.fail("duplicate key '" + name + "'");
    out.emplace_back(std::move(key_field), child(doc_->value(node_, i), std::move(path)));
  }
  return out;
}

std::vector<YamlField> YamlField::items() const {
  require_sequence();
  std::vector<YamlField> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back(child(doc_->item(node_, i), key_ + "[" + std::to_string(i) + "]"));
  return out;
}

double YamlField::number() const {
  if (!is_scalar() || is_null()) fail("expected a number, got " + shown());
  const std::string s(scalar());
  if (doc_->quoted(node_)) fail("expected a number, got the quoted string '" + s + "'");
  if (s == ".nan" || s == ".NaN" || s == ".NAN") fail("NaN is not allowed");
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "-.inf" || s == "-.Inf" || s == "-.INF")
    fail("infinite values are not allowed");
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') fail("expected a number, got '" + s + "'");
  if (!std::isfinite(v) || errno == ERANGE) fail("'" + s + "' is not a finite number");
  return v;
}

double YamlField::positive() const {
  const double v = number();
  if (!(v > 0)) fail("must be positive, got " + std::string(scalar()));
  return v;
}

double YamlField::nonnegative() const {
  const double v = number();
  if (v < 0) fail("must not be negative, got " + std::string(scalar()));
  return v;
}

int YamlField::positive_integer(bool quoted_ok) const {
  if (!is_scalar() || is_null() || (doc_->quoted(node_) && !quoted_ok)) fail("expected a positive integer, got " + shown());
  const std::string s(scalar());
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    fail("expected a positive integer, got '" + s + "'");
  }
  if (used != s.size()) fail("expected a positive integer, got '" + s + "'");
  if (v <= 0 || v > 2147483647L) fail("must be a positive integer, got " + s);
  return static_cast<int>(v);
}

std::string YamlField::text() const {
  if (!is_scalar() || is_null()) fail("expected text, got " + shown());
  return std::string(scalar());
}

std::string YamlField::choice(std::initializer_list<std::string_view> words) const {
  const std::string s = text();
  for (auto w : words)
    if (s == w) return s;
  fail("'" + s + "' is not one of: " + join(words));
}

std::optional<double> YamlField::optional_positive(std::string_view name) const {
  if (auto f = get(name)) return f->positive();
  return std::nullopt;
}

std::optional<double> YamlField::optional_nonnegative(std::string_view name) const {
  if (auto f = get(name)) return f->nonnegative();
  return std::nullopt;
}

}  // namespace dropgrid
