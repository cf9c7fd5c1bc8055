#include "polycrack/experiments3d/bending3d.hpp"

#include <cmath>
#include <string>

#include "polycrack/experiments/bending.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {

double bendingStripWidth3D(const SimulationParameters& parameters) {
  return parameters.specimen.particleSize;
}

std::vector<RigBody3DSpec> bendingRig3D(const SimulationParameters& parameters, const Specimen3D& specimen) {
  const std::vector<RigBody3DSpec> platens = compressionPlatens3D(parameters, specimen);
  const Vec3 lo = specimen.outline.lo, hi = specimen.outline.hi;
  const double xMid = 0.5 * (lo.x + hi.x), span = supportSpan(parameters);
  const double halfWidth = 0.5 * bendingStripWidth3D(parameters), depth = 0.25 * (hi.y - lo.y);
  const auto strip = [&](const RigBody3DSpec& platen, const char* name, double x) {
    RigBody3DSpec body = platen;
    body.name = name;
    body.lo.x = x - halfWidth, body.hi.x = x + halfWidth;
    body.lo.z = lo.z, body.hi.z = hi.z;
    const bool support = platen.velocity.y == 0.0;
    body.lo.y = support ? lo.y - depth : hi.y;
    body.hi.y = support ? lo.y : hi.y + depth;
    return body;
  };
  const RigBody3DSpec& lower = platens[kLowerPlaten3D];
  return {strip(lower, BendingExperiment::kLeftSupport, xMid - 0.5 * span),
          strip(platens[kUpperPlaten3D], BendingExperiment::kNose, xMid),
          strip(lower, BendingExperiment::kRightSupport, xMid + 0.5 * span)};
}

CrackMouthGauge3D crackMouthGauge3D(const SimulationParameters& parameters, const Specimen3D& specimen,
                                    const System3D& system) {
  const SpecimenParameters& p = parameters.specimen;
  const double a = p.particleSize, xMid = 0.5 * (specimen.outline.lo.x + specimen.outline.hi.x);
  const double halfMouth = 0.5 * (p.notchDepth > 0.0 ? notchWidth(p) : a), bottom = specimen.outline.lo.y;
  const double zMid = 0.5 * (specimen.outline.lo.z + specimen.outline.hi.z);
  CrackMouthGauge3D gauge;
  const System3DState& x = system.state;
  for (int side = 0; side < 2; ++side) {
    const double edge = side == 0 ? xMid - halfMouth : xMid + halfMouth;
    for (std::uint32_t i = 0; i < x.position.size(); ++i) {
      const Vec3 c = x.position[i];
      const double outward = side == 0 ? edge - c.x : c.x - edge;  // >= 0 outside the slot
      if (!(outward >= 0.0 && outward < a && c.y < bottom + a)) continue;
      gauge.particles[side].push_back(i);
      gauge.offset[side].push_back(rotateInverse(x.orientation[i], Vec3{edge, bottom, zMid} - c));
    }
    if (gauge.particles[side].empty()) {
      throw SpecimenError(std::string("3D bending prism: no particle centroid within a particle size (") +
                          formatRoundTrip(a) + " m) of the notch mouth's " + (side == 0 ? "left" : "right") +
                          " edge on the bottom face, for the crack mouth gauge");
    }
  }
  gauge.initialLength = length(crackMouthPoint3D(system, gauge, 1) - crackMouthPoint3D(system, gauge, 0));
  return gauge;
}

Vec3 crackMouthPoint3D(const System3D& system, const CrackMouthGauge3D& gauge, int side) {
  const System3DState& x = system.state;
  Vec3 sum{};
  const std::vector<std::uint32_t>& group = gauge.particles[side];
  for (std::size_t k = 0; k < group.size(); ++k) {
    sum += x.position[group[k]] + rotate(x.orientation[group[k]], gauge.offset[side][k]);
  }
  return (1.0 / static_cast<double>(group.size())) * sum;
}

double crackMouthOpening3D(const System3D& system, const CrackMouthGauge3D& gauge) {
  return length(crackMouthPoint3D(system, gauge, 1) - crackMouthPoint3D(system, gauge, 0)) -
         gauge.initialLength;
}

SimulationParameters bendingPrism3DParameters(const SimulationParameters& base, const BendingPrism3D& prism) {
  SimulationParameters p = base;
  const double a = base.specimen.particleSize, depth = prism.depthParticles * a;
  p.test.kind = TestKind::Bending;
  p.specimen.dimensions = 3;
  p.specimen.shape = SpecimenShape::Box;
  p.specimen.width = 4.0 * depth;
  p.specimen.height = depth;
  p.specimen.depth = depth;
  p.specimen.notchDepth = 0.2 * depth;
  p.specimen.notchWidth = a;
  p.loading.span = 0.8 * p.specimen.width;
  p.loading.velocity = prism.velocity;
  p.run.endLoadFraction = prism.endLoadFraction;
  p.run.maxDisplacement = prism.maxDeflection * depth;
  p.run.maxStrain = 0.0;
  return p;
}

}  // namespace polycrack
