// SourceMap: where each key path of a model file ("members[3].nodes", "materials.steel.E") is
// in the file, so that errors found later by core/ (which knows key paths, not files) can name
// the file and line. It keeps the parsed document and looks a key path up only when an error
// needs it.
#pragma once

#include <memory>
#include <string>

#include "core/error.hpp"
#include "io/input_error.hpp"

namespace dropgrid {

struct SourceLocation {
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based
};

/// "FILE:LINE:COLUMN: KEY: message" (location and key left out when unknown or empty), printable.
std::string format_problem(const std::string& file, SourceLocation at, const std::string& key, const std::string& message);
/// The InputError of that line, with its parts.
InputError input_error(const std::string& file, SourceLocation at, const std::string& key, const std::string& message);

class YamlDocument;

class SourceMap {
 public:
  explicit SourceMap(std::string file = {}, std::shared_ptr<const YamlDocument> document = {})
      : file_(std::move(file)), document_(std::move(document)) {}

  const std::string& file() const { return file_; }

  /// Location of `key`, or of its longest recorded prefix ("members[3]" for "members[3].nodes").
  SourceLocation find(const std::string& key) const;

  /// "FILE:LINE:COLUMN: KEY: message" for a problem at `key`.
  std::string format(const std::string& key, const std::string& message) const;
  std::string format(const ModelError& error) const { return format(error.key(), error.message()); }
  /// A mechanism at the line of its node ("nodes.ID").
  std::string format(const MechanismError& error) const { return format(node_key(error), error.what()); }
  /// The same as InputErrors, to throw.
  InputError error(const std::string& key, const std::string& message) const { return input_error(file_, find(key), key, message); }
  InputError error(const ModelError& e) const { return error(e.key(), e.message()); }
  InputError error(const MechanismError& e) const { return error(node_key(e), e.what()); }

  /// The parsed document (null for a map made without one).
  const std::shared_ptr<const YamlDocument>& document() const { return document_; }

 private:
  static std::string node_key(const MechanismError& e) { return "nodes." + std::to_string(e.node_id()); }

  std::string file_;
  std::shared_ptr<const YamlDocument> document_;
};

}  // namespace dropgrid
