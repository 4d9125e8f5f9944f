// Uses the installed dropgrid package: builds a 4 x 3 grid and prints its rigid-mode count,
// which must be 3 (translation and two tilts of a free plane grid).
#include <cstdio>

#include "core/generators/grid_generator.hpp"
#include "core/structure/modal_analysis.hpp"

int main() {
  const dropgrid::Model m = dropgrid::make_grid_model({.nx = 4, .ny = 3});
  dropgrid::StructuralSystem s(m);
  const dropgrid::ModalResult r = dropgrid::compute_modes(s);
  std::printf("rigid-body modes: %d\n", r.rigid_modes);
  return r.rigid_modes == 3 ? 0 : 1;
}
