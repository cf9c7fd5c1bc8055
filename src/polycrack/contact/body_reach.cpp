#include "polycrack/contact/body_reach.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {

void updateBodyReach(const NeighbourList& list, const std::vector<double>& boundingRadius, Vec2 lo, Vec2 hi,
                     BodyReach* reach) {
  const std::size_t n = boundingRadius.size();
  const bool boxInside = lo.x >= reach->lo.x && lo.y >= reach->lo.y && hi.x <= reach->hi.x && hi.y <= reach->hi.y;
  if (reach->listBuild == list.builds && reach->particleCount == n && boxInside) return;
  const double allowance = 0.5 * list.skin;                  // a [m]: how far the box may move
  // m [m]: how far a centroid may move, and the rounding of both tests at these coordinates
  const double coordinates = std::max(std::max(std::abs(lo.x), std::abs(lo.y)), std::max(std::abs(hi.x), std::abs(hi.y)));
  const double move = (1.0 + 1e-6) * (0.5 * list.skin) + 1e-12 * coordinates;
  reach->listBuild = list.builds;
  reach->particleCount = n;
  reach->lo = {lo.x - allowance, lo.y - allowance};
  reach->hi = {hi.x + allowance, hi.y + allowance};
  reach->particles.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec2 x = list.referencePosition[i];
    const double r = boundingRadius[i] + move;
    // The step's exclusion test with the grown box and radius (a build position that is not a
    // number is kept, as the step's test keeps it).
    if (x.x + r < reach->lo.x || x.x - r > reach->hi.x || x.y + r < reach->lo.y || x.y - r > reach->hi.y) continue;
    reach->particles.push_back(i);
  }
}

}  // namespace polycrack
