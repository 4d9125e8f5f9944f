#include "io/yaml_field.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace dropgrid {
namespace {

std::string join(std::initializer_list<std::string_view> words) {
  std::string s;
  for (auto w : words) s += (s.empty() ? "" : ", ") + std::string(w);
  return s;
}

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "nothing";
}

}  // namespace

YamlField::YamlField(YAML::Node node, std::string key, SourceMap& sources)
    : node_(std::move(node)), key_(std::move(key)), sources_(&sources) {
  sources_->record(key_, location());
}

SourceLocation YamlField::location() const {
  const YAML::Mark m = node_.Mark();
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

void YamlField::fail(const std::string& message) const {
  throw InputError(format_problem(sources_->file(), location(), key_, message));
}

void YamlField::require_map() const {
  if (!node_.IsMap()) fail("expected a map of keys, got " + shown(node_));
}

void YamlField::require_sequence() const {
  if (!node_.IsSequence()) fail("expected a list, got " + shown(node_));
}

void YamlField::check_keys(std::initializer_list<std::string_view> allowed,
                           std::initializer_list<std::string_view> required) const {
  require_map();
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const YAML::Node& k = kv.first;
    const std::string name = k.IsScalar() ? k.Scalar() : std::string();
    YamlField key_field = child(k, key_.empty() ? name : key_ + "." + name);
    if (!k.IsScalar()) key_field.fail("a key must be a plain word");
    bool known = false;
    for (auto a : allowed) known = known || a == name;
    if (!known) key_field.fail("unknown key '" + name + "' (expected one of: " + join(allowed) + ")");
    if (!seen.insert(name).second) key_field.fail("duplicate key '" + name + "'");
  }
  for (auto r : required)
    if (!seen.count(std::string(r))) fail("missing required key '" + std::string(r) + "'");
}

bool YamlField::has(std::string_view name) const {
  return node_.IsMap() && node_[std::string(name)].IsDefined();
}

std::optional<YamlField> YamlField::get(std::string_view name) const {
  if (!has(name)) return std::nullopt;
  const std::string n(name);
  return child(node_[n], key_.empty() ? n : key_ + "." + n);
}

YamlField YamlField::at(std::string_view name) const {
  auto f = get(name);
  if (!f) fail("missing required key '" + std::string(name) + "'");
  return *f;
}

std::vector<std::pair<YamlField, YamlField>> YamlField::entries() const {
  require_map();
  std::vector<std::pair<YamlField, YamlField>> out;
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const std::string k = key_.empty() ? name : key_ + "." + name;
    YamlField key_field = child(kv.first, k);
    if (!kv.first.IsScalar()) key_field.fail("a key must be a plain word or number");
    if (!seen.insert(name).second) key_field.fail("duplicate key '" + name + "'");
    out.emplace_back(key_field, child(kv.second, k));
  }
  return out;
}

std::vector<YamlField> YamlField::items() const {
  require_sequence();
  std::vector<YamlField> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(child(node_[i], key_ + "[" + std::to_string(i) + "]"));
  return out;
}

double YamlField::number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + shown(node_));
  const std::string& s = node_.Scalar();
  if (node_.Tag() == "!") fail("expected a number, got the quoted string '" + s + "'");
  if (s == ".nan" || s == ".NaN" || s == ".NAN") fail("NaN is not allowed");
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "-.inf" || s == "-.Inf" || s == "-.INF")
    fail("infinite values are not allowed");
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (s.empty() || end == begin || *end != '\0') fail("expected a number, got '" + s + "'");
  if (!std::isfinite(v) || errno == ERANGE) fail("'" + s + "' is not a finite number");
  return v;
}

double YamlField::positive() const {
  const double v = number();
  if (!(v > 0)) fail("must be positive, got " + node_.Scalar());
  return v;
}

double YamlField::nonnegative() const {
  const double v = number();
  if (v < 0) fail("must not be negative, got " + node_.Scalar());
  return v;
}

int YamlField::positive_integer(bool quoted_ok) const {
  if (!node_.IsScalar() || (node_.Tag() == "!" && !quoted_ok)) fail("expected a positive integer, got " + shown(node_));
  const std::string& s = node_.Scalar();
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
  if (!node_.IsScalar()) fail("expected text, got " + shown(node_));
  return node_.Scalar();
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

YamlField YamlField::child(const YAML::Node& n, std::string key) const { return YamlField(n, std::move(key), *sources_); }

}  // namespace dropgrid
