// short_number: a number in a message, at most 3 significant digits ("1e-20", "6e+19", "0.63").
#pragma once

#include <cstdio>
#include <string>

namespace dropgrid {

inline std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace dropgrid
