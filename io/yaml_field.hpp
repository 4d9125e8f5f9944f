// YamlField: a node of a YamlDocument together with its key path, for reading model files with
// errors that name the file, line, column and key. Every accessor checks type and value and
// throws InputError with a one-line message.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/input_error.hpp"
#include "io/source_map.hpp"
#include "io/yaml_document.hpp"

namespace dropgrid {

class YamlField {
 public:
  /// The root of `document`; `file` names it in errors.
  YamlField(const YamlDocument& document, const std::string& file);

  const std::string& key() const { return key_; }
  SourceLocation location() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool is_null() const { return doc_->is_null(node_); }
  bool is_map() const { return doc_->kind(node_) == YamlDocument::Kind::map; }
  bool is_sequence() const { return doc_->kind(node_) == YamlDocument::Kind::sequence; }
  void require_map() const;
  void require_sequence() const;

  /// Checks a map's keys: each is one of `allowed`, none repeats, and all `required` are present.
  void check_keys(std::initializer_list<std::string_view> allowed,
                  std::initializer_list<std::string_view> required = {}) const;
  bool has(std::string_view name) const;
  std::optional<YamlField> get(std::string_view name) const;
  YamlField at(std::string_view name) const;  // required key
  /// Key/value pairs of a map (keys as fields for their own location); repeated keys are errors.
  std::vector<std::pair<YamlField, YamlField>> entries() const;
  /// Items of a sequence.
  std::vector<YamlField> items() const;
  std::size_t size() const { return doc_->size(node_); }

  /// A finite number (plain YAML scalar; quoted strings are not numbers).
  double number() const;
  double positive() const;     // > 0
  double nonnegative() const;  // >= 0
  /// A positive integer (node ids). Map keys may be quoted (JSON quotes every key).
  int positive_integer(bool quoted_ok = false) const;
  /// A scalar as text.
  std::string text() const;
  /// One of the given words.
  std::string choice(std::initializer_list<std::string_view> words) const;

  std::optional<double> optional_positive(std::string_view name) const;
  std::optional<double> optional_nonnegative(std::string_view name) const;

 private:
  YamlField(const YamlDocument* document, YamlDocument::Index node, std::string key, const std::string* file)
      : doc_(document), node_(node), key_(std::move(key)), file_(file) {}
  YamlField child(YamlDocument::Index n, std::string key) const { return YamlField(doc_, n, std::move(key), file_); }
  bool is_scalar() const { return doc_->kind(node_) == YamlDocument::Kind::scalar; }
  std::string_view scalar() const { return doc_->text(node_); }
  std::string shown() const;

  const YamlDocument* doc_;
  YamlDocument::Index node_;
  std::string key_;
  const std::string* file_;
};

}  // namespace dropgrid
