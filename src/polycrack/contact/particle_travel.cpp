#include "polycrack/contact/particle_travel.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "polycrack/core/parallel.hpp"

namespace polycrack {
namespace {

// The smallest double above a + b for a, b >= 0 finite: the sum rounded upwards (and one unit
// of the last place beyond, when a + b is exact), so that T_i never falls below the exact sum
// of its increments however many steps it adds up.
inline double sumRoundedUp(double a, double b) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(a + b) + 1u);
}

}  // namespace

void updateParticleTravel(const std::vector<Vec2>& position, const std::vector<double>& angle,
                          const std::vector<double>& boundingRadius, ParticleTravel* t) {
  const std::size_t n = position.size();
  if (t->travel.size() != n) {
    t->travel.assign(n, 0.0);
    t->lastPosition.assign(position.begin(), position.end());
    t->lastAngle.assign(angle.begin(), angle.end());
    return;
  }
  double* travel = t->travel.data();
  Vec2* lastPosition = t->lastPosition.data();
  double* lastAngle = t->lastAngle.data();
  const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= parallelMinimumItems())
  for (std::int64_t ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const Vec2 shift = position[i] - lastPosition[i];
    const double turn = angle[i] - lastAngle[i];
    const double moved = (std::abs(shift.x) + std::abs(shift.y)) + boundingRadius[i] * std::abs(turn);
    travel[i] = sumRoundedUp(travel[i], moved);
    lastPosition[i] = position[i];
    lastAngle[i] = angle[i];
  }
}

}  // namespace polycrack
