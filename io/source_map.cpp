#include "io/source_map.hpp"

#include <cstdlib>

#include "io/printable.hpp"

#include "io/yaml_document.hpp"

namespace dropgrid {

// Walks the key path ("members[3].nodes", "materials.steel.A36.E") down the document. A map key
// may itself contain dots, so at a map the longest key that matches up to a '.', a '[' or the
// end is taken. Stops at the deepest node found.
SourceLocation SourceMap::find(const std::string& key) const {
  if (!document_) return {};
  const YamlDocument& doc = *document_;
  YamlDocument::Index node = doc.root();
  SourceLocation at{};
  std::size_t pos = 0;
  while (pos < key.size()) {
    if (key[pos] == '[') {
      const std::size_t close = key.find(']', pos);
      if (close == std::string::npos || doc.kind(node) != YamlDocument::Kind::sequence) break;
      const std::size_t i = std::strtoul(key.c_str() + pos + 1, nullptr, 10);
      if (i >= doc.size(node)) break;
      node = doc.item(node, i);
      at = doc.location(node);
      pos = close + 1;
      continue;
    }
    if (key[pos] == '.') ++pos;
    if (doc.kind(node) != YamlDocument::Kind::map) break;
    std::size_t best = 0, best_length = 0;
    bool found = false;
    for (std::size_t i = 0; i < doc.size(node); ++i) {
      const YamlDocument::Index k = doc.key(node, i);
      if (doc.kind(k) != YamlDocument::Kind::scalar) continue;
      const std::string_view name = doc.text(k);
      const std::size_t end = pos + name.size();
      if (key.compare(pos, name.size(), name) != 0 || (end < key.size() && key[end] != '.' && key[end] != '[')) continue;
      if (!found || name.size() > best_length) best = i, best_length = name.size(), found = true;
    }
    if (!found) break;
    at = doc.location(doc.key(node, best));
    node = doc.value(node, best);
    pos += best_length;
  }
  if (at.line == 0 && key.empty()) at = doc.location(node);
  return at;
}

std::string SourceMap::format(const std::string& key, const std::string& message) const {
  return format_problem(file_, find(key), key, message);
}

std::string format_problem(const std::string& file, SourceLocation at, const std::string& key, const std::string& message) {
  std::string s = file;
  if (at.line > 0) s.append(":").append(std::to_string(at.line)).append(":").append(std::to_string(at.column));
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return printable(s + message);
}

InputError input_error(const std::string& file, SourceLocation at, const std::string& key, const std::string& message) {
  return InputError(format_problem(file, at, key, message), file, at.line, at.column, key, message);
}

}  // namespace dropgrid
