#pragma once
// The stiffness (or damping) matrix of a two-particle element in the generalised coordinates
// (x_i, y_i, s_i, x_j, y_j, s_j), s = rho phi (rho = sqrt(theta / m) the radius of gyration): what
// each interaction kind adds to the time-step bound (sim/time_step, docs/model.md section 6).
#include <array>

namespace polycrack {

using ElementVector = std::array<double, 6>;
using ElementMatrix = std::array<std::array<double, 6>, 6>;

// K_e += k b b^T: a spring (or a damper) of stiffness k along the generalised direction b.
inline void addRankOne(ElementMatrix* m, const ElementVector& b, double k) {
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) (*m)[r][c] += k * b[r] * b[c];
  }
}

}  // namespace polycrack
