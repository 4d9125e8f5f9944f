#include "elements/lumped_mass.hpp"

namespace dropgrid {

ElementMatrix LumpedMass::mass() const {
  ElementMatrix m = ElementMatrix::Zero(3, 3);
  m(0, 0) = m_;
  m(1, 1) = Ix_;
  m(2, 2) = Iy_;
  return m;
}

}  // namespace dropgrid
