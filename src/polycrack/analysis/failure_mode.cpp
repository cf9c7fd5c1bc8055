#include "polycrack/analysis/failure_mode.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {
namespace {

using namespace failure_rule;

// Point p inside the triangle (a, b, c), any orientation, boundary included.
bool insideTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return !((d1 < 0.0 || d2 < 0.0 || d3 < 0.0) && (d1 > 0.0 || d2 > 0.0 || d3 > 0.0));
}

// A crack's direction as a whole: |trend| [deg], [0, 90], when it is elongated enough to have one.
bool elongated(const Crack& c) { return c.elongation >= kElongated; }
bool trendWithin(const Crack& c, double loDeg, double hiDeg) {
  return elongated(c) && std::abs(c.trendDeg) >= loDeg && std::abs(c.trendDeg) <= hiDeg;
}

struct Frame {
  double width = 0.0, height = 0.0, centreX = 0.0;
};

// The dominant cracks: macro-cracks (extent >= kMacroExtent * min(W, H)) at least kDominantLength
// of the longest macro-crack's length. Empty when there is no macro-crack.
std::vector<const Crack*> dominantCracks(const CrackPattern& pattern, const Frame& frame) {
  std::vector<const Crack*> macro;
  double longest = 0.0;
  for (const Crack& c : pattern.cracks) {
    if (c.extent < kMacroExtent * std::min(frame.width, frame.height)) continue;
    macro.push_back(&c);
    longest = std::max(longest, c.length);
  }
  std::vector<const Crack*> dominant;
  for (const Crack* c : macro) {
    if (c->length >= kDominantLength * longest) dominant.push_back(c);
  }
  return dominant;
}

double totalLength(const std::vector<const Crack*>& cracks) {
  double l = 0.0;
  for (const Crack* c : cracks) l += c->length;
  return l;
}

bool axialSplitting(const std::vector<const Crack*>& dominant, const Frame& frame) {
  double axialLength = 0.0, axialSpan = 0.0;
  for (const Crack* c : dominant) {
    if (!trendWithin(*c, 0.0, kAxialDeg)) continue;
    axialLength += c->length;
    axialSpan = std::max(axialSpan, c->spanAlongLoad);
  }
  return axialLength >= kShare * totalLength(dominant) && axialSpan >= kAxialSpan * frame.height;
}

bool shearBand(const std::vector<const Crack*>& dominant, const Frame& frame) {
  double inclined = 0.0, counterClockwise = 0.0, extent = 0.0;
  for (const Crack* c : dominant) {
    if (!elongated(*c) || std::abs(c->trendDeg) <= kAxialDeg || std::abs(c->trendDeg) >= kInclinedMaxDeg) continue;
    inclined += c->length;
    if (c->trendDeg > 0.0) counterClockwise += c->length;
    extent = std::max(extent, c->extent);
  }
  const double oneSense = std::max(counterClockwise, inclined - counterClockwise);
  return inclined >= kShare * totalLength(dominant) && inclined > 0.0 && oneSense >= kOneSense * inclined &&
         extent >= kShearExtent * frame.height;
}

// Intact cones under the platens, damage towards the free faces: of all the crack length (face
// midpoints, current), at most kConePlatenShare in the two platen triangles (base a loaded face,
// apex kConeApex * H inside on the axis), at least kConeSideShare on each side of the axis
// outside them.
bool cone(const std::vector<CrackFace>& faces, const FailureGeometry& g, const Frame& frame) {
  const Vec2 topLeft{g.boxMin.x, g.boxMax.y}, topRight = g.boxMax, bottomRight{g.boxMax.x, g.boxMin.y};
  const Vec2 topApex{frame.centreX, g.boxMax.y - kConeApex * frame.height};
  const Vec2 bottomApex{frame.centreX, g.boxMin.y + kConeApex * frame.height};
  double total = 0.0, platen = 0.0, left = 0.0, right = 0.0;
  for (const CrackFace& f : faces) {
    const double l = f.length();
    const Vec2 m = f.midpoint();
    total += l;
    if (insideTriangle(m, topLeft, topRight, topApex) || insideTriangle(m, g.boxMin, bottomRight, bottomApex)) {
      platen += l;
    } else if (m.x < frame.centreX) {
      left += l;
    } else {
      right += l;
    }
  }
  return total > 0.0 && platen <= kConePlatenShare * total && left >= kConeSideShare * total &&
         right >= kConeSideShare * total;
}

bool diametralSplit(const std::vector<CrackFace>& faces, const CrackPattern& pattern,
                    const std::vector<const Crack*>& dominant, const Frame& frame) {
  for (const Crack* c : dominant) {
    if (!trendWithin(*c, 0.0, kAxialDeg) || c->spanAlongLoad < kAxialSpan * frame.height) continue;
    double offset = 0.0, length = 0.0;  // length-weighted mean |x - centre| of its faces [m]
    for (std::uint32_t f : pattern.cracks[c->id].faces) {
      offset += faces[f].length() * std::abs(faces[f].midpoint().x - frame.centreX);
      length += faces[f].length();
    }
    if (length > 0.0 && offset / length <= kDiametralOffset * frame.height) return true;
  }
  return false;
}

bool notchCrack(const std::vector<CrackFace>& faces, const CrackPattern& pattern, const std::vector<const Crack*>& dominant,
                const FailureGeometry& g, const Frame& frame) {
  const Vec2 tip{frame.centreX, g.boxMin.y + g.notchDepth};
  const double reach = std::max(2.0 * g.particleSize, kNotchReach * frame.height);
  for (const Crack* c : dominant) {
    if (!trendWithin(*c, 0.0, kNotchDeg) || c->spanAlongLoad < kNotchSpan * (frame.height - g.notchDepth)) continue;
    double nearest = INFINITY;
    for (std::uint32_t f : pattern.cracks[c->id].faces) {
      nearest = std::min({nearest, length(faces[f].start - tip), length(faces[f].end - tip)});
    }
    if (nearest <= reach) return true;
  }
  return false;
}

bool transverseCrack(const std::vector<const Crack*>& dominant, const Frame& frame) {
  for (const Crack* c : dominant) {
    if (trendWithin(*c, kTransverseDeg, 90.0) && c->spanAcrossLoad >= kTransverseSpan * frame.width) return true;
  }
  return false;
}

}  // namespace

std::string_view failureModeName(FailureMode mode) {
  switch (mode) {
    case FailureMode::None: return "none";
    case FailureMode::AxialSplitting: return "axial_splitting";
    case FailureMode::ShearBand: return "shear_band";
    case FailureMode::Cone: return "cone";
    case FailureMode::DiametralSplit: return "diametral_split";
    case FailureMode::NotchCrack: return "notch_crack";
    case FailureMode::TransverseCrack: return "transverse_crack";
    case FailureMode::Mixed: return "mixed";
  }
  return "mixed";
}

FailureMode classifyFailure(const std::vector<CrackFace>& faces, const CrackPattern& pattern,
                            const FailureGeometry& g) {
  const Frame frame{g.boxMax.x - g.boxMin.x, g.boxMax.y - g.boxMin.y, 0.5 * (g.boxMin.x + g.boxMax.x)};
  const std::vector<const Crack*> dominant = dominantCracks(pattern, frame);
  if (dominant.empty()) return FailureMode::None;
  switch (g.kind) {
    case TestKind::Compression:
    case TestKind::Biaxial:
    case TestKind::Triaxial:
      if (axialSplitting(dominant, frame)) return FailureMode::AxialSplitting;
      if (shearBand(dominant, frame)) return FailureMode::ShearBand;
      if (cone(faces, g, frame)) return FailureMode::Cone;
      return FailureMode::Mixed;
    case TestKind::Brazilian:
      return diametralSplit(faces, pattern, dominant, frame) ? FailureMode::DiametralSplit : FailureMode::Mixed;
    case TestKind::Bending:
      return notchCrack(faces, pattern, dominant, g, frame) ? FailureMode::NotchCrack : FailureMode::Mixed;
    case TestKind::Tension:
      return transverseCrack(dominant, frame) ? FailureMode::TransverseCrack : FailureMode::Mixed;
  }
  return FailureMode::Mixed;
}

}  // namespace polycrack
