#include "io/source_map.hpp"

namespace dropgrid {

SourceLocation SourceMap::find(const std::string& key) const {
  std::string k = key;
  while (!k.empty()) {
    const auto it = locations_.find(k);
    if (it != locations_.end()) return it->second;
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) break;
    k.resize(cut);
  }
  return {};
}

std::string SourceMap::format(const std::string& key, const std::string& message) const {
  return format_problem(file_, find(key), key, message);
}

std::string format_problem(const std::string& file, SourceLocation at, const std::string& key, const std::string& message) {
  std::string s = file;
  if (at.line > 0) s.append(":").append(std::to_string(at.line)).append(":").append(std::to_string(at.column));
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + message;
}

}  // namespace dropgrid
