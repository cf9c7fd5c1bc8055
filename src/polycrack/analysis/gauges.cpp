#include "polycrack/analysis/gauges.hpp"

#include "polycrack/model/system.hpp"

namespace polycrack {
namespace {

Vec2 meanInitial(const System& s, const std::vector<std::uint32_t>& band) {
  Vec2 sum{};
  for (std::uint32_t i : band) sum += s.initialPosition[i];
  return (1.0 / static_cast<double>(band.size())) * sum;
}

Vec2 meanDisplacement(const System& s, const std::vector<std::uint32_t>& band) {
  Vec2 sum{};
  for (std::uint32_t i : band) sum += s.position[i] - s.initialPosition[i];
  return (1.0 / static_cast<double>(band.size())) * sum;
}

}  // namespace

GaugeBands makeGaugeBands(const System& s, Vec2 lo, Vec2 hi, double bandDepth) {
  GaugeBands bands;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    const Vec2 x = s.initialPosition[i];
    if (x.y > hi.y - bandDepth) bands.top.push_back(i);
    if (x.y < lo.y + bandDepth) bands.bottom.push_back(i);
    if (x.x > hi.x - bandDepth) bands.right.push_back(i);
    if (x.x < lo.x + bandDepth) bands.left.push_back(i);
  }
  POLYCRACK_ASSERT(!bands.top.empty() && !bands.bottom.empty() && !bands.left.empty() && !bands.right.empty(),
                   "every gauge band needs particles");
  bands.initialHeight = meanInitial(s, bands.top).y - meanInitial(s, bands.bottom).y;
  bands.initialWidth = meanInitial(s, bands.right).x - meanInitial(s, bands.left).x;
  return bands;
}

GaugeStrains measureGauges(const System& s, const GaugeBands& bands) {
  GaugeStrains g;
  g.longitudinal = (meanDisplacement(s, bands.top).y - meanDisplacement(s, bands.bottom).y) / bands.initialHeight;
  g.lateral = (meanDisplacement(s, bands.right).x - meanDisplacement(s, bands.left).x) / bands.initialWidth;
  g.ratio = g.longitudinal != 0.0 ? -g.lateral / g.longitudinal : 0.0;
  return g;
}

}  // namespace polycrack
