// OutputError: a result file or folder that cannot be written (see core/error.hpp for the
// whole taxonomy). The message names the path and the reason on one line.
#pragma once

#include <stdexcept>

namespace dropgrid {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dropgrid
