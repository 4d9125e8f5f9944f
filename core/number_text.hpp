// Numbers as text. short_number: in a message, at most 3 (or `digits`) significant digits ("1e-20", "6e+19",
// "0.63"). exact_number: the shortest of 12, 15 and 17 significant digits that reads back as the
// same double (a written model runs exactly as the one in memory; plain numbers stay plain).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace dropgrid {

inline std::string exact_number(double v) {
  char b[40];
  for (int digits : {12, 15, 17}) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

inline std::string short_number(double v, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

}  // namespace dropgrid
