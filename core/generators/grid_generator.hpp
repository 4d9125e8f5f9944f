// The benchmark family "grid" (issue 4): nx x ny nodes `spacing` apart in x and y, members
// between neighbours, one section, a weight at every node, and `report` pads at every
// pad_every-th node in both directions with a crush force of pad_g times their tributary weight.
// Used by the benchmarks, the tests and `dropgrid generate grid`.
#pragma once

#include "core/model/model.hpp"

namespace dropgrid {

struct GridSpec {
  int nx = 10, ny = 10;
  double spacing = 12.0;   // in
  double E = 29.0e6;       // psi
  double G = 11.2e6;       // psi
  double I = 0.3393;       // in^4
  double J = 0.6786;       // in^4
  double node_weight = 10.0;  // lbf
  int pad_every = 4;          // 0 = no pads
  double pad_g = 12.0;        // pad force / tributary weight
  double drop_height = 18.0;  // in
};

/// Model in ips units; node ids are 1 + i + nx * j for column i, row j.
Model make_grid_model(const GridSpec& spec);

}  // namespace dropgrid
