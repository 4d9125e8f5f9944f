#include "elements/nodal_load.hpp"

namespace dropgrid {

ElementVector NodalLoad::load() const {
  ElementVector f(1);
  f(0) = force_;
  return f;
}

}  // namespace dropgrid
