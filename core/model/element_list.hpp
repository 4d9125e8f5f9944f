// ElementList: the elements of one structure, owned. Built from a Model by build_elements().
#pragma once

#include <memory>
#include <vector>

#include "core/model/model.hpp"
#include "elements/element.hpp"

namespace dropgrid {

using ElementList = std::vector<std::unique_ptr<Element>>;

/// What to include when turning a model into elements.
struct ElementSelection {
  bool dampers = true;  // vertical dashpots
  bool loads = true;    // constant nodal loads (gravity is not an element)
};

/// Members, springs, masses and, as selected, dashpots and loads of `model`, in the order of the
/// model file's lists (members, springs, dampers, masses, loads).
ElementList build_elements(const Model& model, ElementSelection selection = {});

}  // namespace dropgrid
