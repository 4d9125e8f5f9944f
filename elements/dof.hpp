// Degrees of freedom of a grid node: vertical displacement w (positive up) and the rotations rx, ry
// about the global x and y axes (right-hand rule). Units follow the model (length, radian).
#pragma once

#include <cstdint>
#include <string_view>

namespace dropgrid {

enum class Dof : std::uint8_t { w = 0, rx = 1, ry = 2 };

inline constexpr int kDofsPerNode = 3;

/// One degree of freedom of one node; `node` is the model's internal node index (0-based).
struct NodeDof {
  std::int32_t node = 0;
  Dof dof = Dof::w;
};

constexpr std::string_view dof_name(Dof d) {
  switch (d) {
    case Dof::w: return "w";
    case Dof::rx: return "rx";
    case Dof::ry: return "ry";
  }
  return "?";
}

}  // namespace dropgrid
