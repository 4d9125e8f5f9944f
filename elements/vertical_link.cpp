#include "elements/vertical_link.hpp"

namespace dropgrid {

ElementMatrix VerticalLink::link_matrix() const {
  ElementMatrix m(2, 2);
  m << value_, -value_, -value_, value_;
  return m;
}

}  // namespace dropgrid
