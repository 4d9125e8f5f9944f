// SourceMap: where each key path of a model file ("members[3].nodes", "materials.steel.E") was
// read, so that errors found later by core/ (which knows key paths, not files) can name the
// file and line.
#pragma once

#include <string>
#include <unordered_map>

#include "core/error.hpp"

namespace dropgrid {

struct SourceLocation {
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based
};

/// "FILE:LINE:COLUMN: KEY: message" (location and key left out when unknown or empty).
std::string format_problem(const std::string& file, SourceLocation at, const std::string& key, const std::string& message);

class SourceMap {
 public:
  explicit SourceMap(std::string file = {}) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  void record(const std::string& key, SourceLocation where) { locations_.emplace(key, where); }

  /// Location of `key`, or of its longest recorded prefix ("members[3]" for "members[3].nodes").
  SourceLocation find(const std::string& key) const;

  /// "FILE:LINE:COLUMN: KEY: message" for a problem at `key`.
  std::string format(const std::string& key, const std::string& message) const;
  std::string format(const ModelError& error) const { return format(error.key(), error.message()); }

 private:
  std::string file_;
  std::unordered_map<std::string, SourceLocation> locations_;
};

}  // namespace dropgrid
