// modes.json (model-format.md): frequencies in Hz (ascending, rigid-body modes as 0), the count
// of rigid-body modes, and M*-normalised shapes at the output nodes.
#pragma once

#include <string>

#include "core/structure/modal_analysis.hpp"
#include "core/structure/structural_system.hpp"

namespace dropgrid {

std::string modes_json(const StructuralSystem& system, const ModalResult& modes);

/// Writes `dir`/modes.json atomically (the folder is created when missing).
void write_modes_json(const std::string& dir, const StructuralSystem& system, const ModalResult& modes);

}  // namespace dropgrid
