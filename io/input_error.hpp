// InputError: a problem with an input file, already formatted as one line
// "FILE:LINE:COLUMN: KEY: what is wrong" (LINE and COLUMN 1-based; absent when unknown).
#pragma once

#include <stdexcept>

namespace dropgrid {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dropgrid
