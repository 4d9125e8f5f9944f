// Writes a Model as a model file of the contract (docs/model-format.md), for
// `dropgrid generate`. Sections are written as rigidities {EI, GJ}; masses given as weight are
// written as weight. The file reads back into the same model (tested).
#pragma once

#include <string>

#include "core/model/model.hpp"

namespace dropgrid {

/// The YAML text; `comment` (several lines allowed) goes on top, each line prefixed "# ".
std::string model_yaml(const Model& model, const std::string& comment = "");

/// Writes model_yaml() to `path` atomically.
void write_model_file(const std::string& path, const Model& model, const std::string& comment = "");

}  // namespace dropgrid
