#include "polycrack/analysis/crack_faces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/specimen/tolerances.hpp"

namespace polycrack {
namespace {

ConvexPolygon referencePolygon(const System& s, std::uint32_t i) {
  ConvexPolygon p;
  placeShape(s.shape[i], s.initialPosition[i], Rotation{}, &p);
  return p;
}

// x_k + R(theta_k) (p0 - X_k): where particle k has carried its material point p0 [m].
Vec2 carried(const System& s, std::uint32_t k, Vec2 p0) {
  return s.position[k] + Rotation::fromAngle(s.angle[k]).apply(p0 - s.initialPosition[k]);
}

}  // namespace

bool referenceFace(const System& s, std::uint32_t bond, Vec2* start, Vec2* end) {
  const std::uint32_t i = s.bonds.first[bond], j = s.bonds.second[bond];
  const double size = std::max(s.shape[i].boundingRadius, s.shape[j].boundingRadius);
  return commonEdge(referencePolygon(s, i), referencePolygon(s, j), specimen_tolerance::kCollinearEdge * size, start, end);
}

Vec2 materialDisplacement(const System& s, std::uint32_t particle, Vec2 p0) { return carried(s, particle, p0) - p0; }

std::vector<CrackFace> crackFaces(const System& s) {
  // The break record of each bond (a bond breaks once).
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> recordOf(s.bonds.size(), kNone);
  for (std::size_t r = 0; r < s.breaks.size(); ++r) recordOf[s.breaks[r].bond] = static_cast<std::uint32_t>(r);

  std::vector<CrackFace> faces;
  for (std::uint32_t k = 0; k < s.bonds.size(); ++k) {
    if (!s.bonds.broken[k]) continue;
    CrackFace f;
    if (!referenceFace(s, k, &f.referenceStart, &f.referenceEnd)) continue;
    f.bond = k;
    f.first = s.bonds.first[k];
    f.second = s.bonds.second[k];
    f.referenceLength = length(f.referenceEnd - f.referenceStart);
    // Current end points: the mean of the two particles' images of each reference end point.
    f.start = 0.5 * (carried(s, f.first, f.referenceStart) + carried(s, f.second, f.referenceStart));
    f.end = 0.5 * (carried(s, f.first, f.referenceEnd) + carried(s, f.second, f.referenceEnd));
    // Jump at the reference midpoint, u_j(m0) - u_i(m0) = carried_j(m0) - carried_i(m0).
    const Vec2 m0 = 0.5 * (f.referenceStart + f.referenceEnd);
    const Vec2 jump = (s.position[f.second] - s.position[f.first]) +
                      (Rotation::fromAngle(s.angle[f.second]).apply(m0 - s.initialPosition[f.second]) -
                       Rotation::fromAngle(s.angle[f.first]).apply(m0 - s.initialPosition[f.first]));
    const Vec2 t = normalized(f.end - f.start);
    const Vec2 n = -perp(t);
    f.opening = dot(jump, n);
    f.sliding = dot(jump, t);
    if (recordOf[k] != kNone) {
      const BondBreak& b = s.breaks[recordOf[k]];
      f.birthTime = b.time;
      f.birthLoad = b.load;
      f.birthStep = b.step;
    } else {
      f.birthTime = std::numeric_limits<double>::quiet_NaN();
      f.birthLoad = std::numeric_limits<double>::quiet_NaN();
    }
    faces.push_back(f);
  }
  return faces;
}

}  // namespace polycrack
