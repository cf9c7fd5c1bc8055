#include "polycrack/integrate/verlet.hpp"

#include <cstdint>

#include "polycrack/core/parallel.hpp"

namespace polycrack {

void moveBodies(System& s) {
  const double dt = s.timeStep;
  for (Body& w : s.bodies) {
    const Vec2 shift = dt * w.velocity;
    for (int v = 0; v < w.polygon.count; ++v) w.polygon[v] += shift;
    w.displacement += shift;
  }
}


}  // namespace polycrack
