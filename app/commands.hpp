// Sub-commands of the dropgrid program. Each returns the process exit status; errors are thrown
// and reported by main() as one line.
#pragma once

#include <string>

namespace dropgrid::app {

struct ModesArgs {
  std::string model;
  int count = 12;
  std::string out = ".";
  std::string method = "auto";
  std::string ordering = "amd";
  double shift_hz = 0;  // 0 = default shift
};

int run_modes(const ModesArgs& args);

}  // namespace dropgrid::app

namespace dropgrid::app {

struct RunArgs {
  std::string model;
  std::string out;
  std::string ordering = "amd";
  bool quiet = false;
};

int run_drop(const RunArgs& args);

}  // namespace dropgrid::app
