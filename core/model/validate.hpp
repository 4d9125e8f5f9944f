// validate(): the one check of a Model's content, run by every entry point (the model reader,
// the generators, StructuralSystem for models built in code), so that a model made in code gets
// the same errors as a file. It throws ModelError with the key path of the offending entry in
// the file's own naming ("members[3].nodes", "nodes.7", "cushion_materials.hc.curve"), which the
// reader maps back to file, line and column.
//
// It checks what the model says on its own: references in range, finite numbers, signs, one pad
// per node, a law's needs (elastic_plastic needs a modulus), the analysis block's consistency.
// What only the assembled structure can tell (no mass at all, a mechanism, a dashpot without
// mass) is StructuralSystem's check.
#pragma once

#include "core/model/model.hpp"

namespace dropgrid {

/// Throws ModelError for the first problem found.
void validate(const Model& model);

}  // namespace dropgrid
