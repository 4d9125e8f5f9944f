#include "elements/grid_member.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dropgrid {

double MemberEndForces::max_abs_moment() const { return std::max(std::abs(moment_a), std::abs(moment_b)); }
double MemberEndForces::max_abs_torque() const { return std::max(std::abs(torque_a), std::abs(torque_b)); }

GridMember::GridMember(int a, int b, double xa, double ya, double xb, double yb, double EI, double GJ)
    : dofs_{{{a, Dof::w}, {a, Dof::rx}, {a, Dof::ry}, {b, Dof::w}, {b, Dof::rx}, {b, Dof::ry}}},
      length_(std::hypot(xb - xa, yb - ya)),
      c_(0),
      s_(0),
      EI_(EI),
      GJ_(GJ) {
  assert(length_ > 0 && EI > 0 && GJ >= 0);
  c_ = (xb - xa) / length_;
  s_ = (yb - ya) / length_;
}

ElementMatrix GridMember::local_stiffness() const {
  const double L = length_;
  const double kb = EI_ / (L * L * L);
  const double kt = GJ_ / L;
  ElementMatrix k = ElementMatrix::Zero(6, 6);
  // Bending on (w_a, b_a, w_b, b_b) = local indices (0, 2, 3, 5).
  const int w_a = 0, t_a = 1, b_a = 2, w_b = 3, t_b = 4, b_b = 5;
  const double kbend[4][4] = {{12, -6 * L, -12, -6 * L},
                              {-6 * L, 4 * L * L, 6 * L, 2 * L * L},
                              {-12, 6 * L, 12, 6 * L},
                              {-6 * L, 2 * L * L, 6 * L, 4 * L * L}};
  const int bend[4] = {w_a, b_a, w_b, b_b};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) k(bend[i], bend[j]) = kb * kbend[i][j];
  k(t_a, t_a) = kt;
  k(t_b, t_b) = kt;
  k(t_a, t_b) = -kt;
  k(t_b, t_a) = -kt;
  return k;
}

ElementMatrix GridMember::transformation() const {
  ElementMatrix t = ElementMatrix::Zero(6, 6);
  for (int n = 0; n < 2; ++n) {
    const int o = 3 * n;
    t(o, o) = 1;
    t(o + 1, o + 1) = c_;
    t(o + 1, o + 2) = s_;
    t(o + 2, o + 1) = -s_;
    t(o + 2, o + 2) = c_;
  }
  return t;
}

ElementMatrix GridMember::stiffness() const {
  const ElementMatrix t = transformation();
  ElementMatrix k = t.transpose() * local_stiffness() * t;
  // Exact symmetry (the triple product is symmetric only up to rounding).
  return (0.5 * (k + k.transpose())).eval();
}

MemberEndForces GridMember::end_forces(const ElementVector& u) const {
  const ElementVector f = local_stiffness() * (transformation() * u);
  return {f(0), f(1), f(2), f(3), f(4), f(5)};
}

}  // namespace dropgrid
