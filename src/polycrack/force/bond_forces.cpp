#include "polycrack/force/bond_forces.hpp"

#include <cmath>
#include <iterator>

#include "polycrack/core/assert.hpp"

namespace polycrack {
double beamShearFlexibility(const BondParameters& p) {
  if (p.model != BondModel::Beam || p.beamTheory == BeamTheory::EulerBernoulli) return 0.0;
  return 2.0 * (1.0 + p.poissonRatio) / p.shearFactor;  // E / (kappa G), G = E / (2 (1 + nu))
}

std::uint32_t addBond(System& s, std::uint32_t i, std::uint32_t j, double h, double bondModulus,
                      double shearFlexibility, double strengthFactor) {
  POLYCRACK_ASSERT(i != j && i < s.particleCount() && j < s.particleCount(), "bond ends must be two particles");
  if (i > j) std::swap(i, j);
  BondArrays& b = s.bonds;
  const Vec2 d = s.position[j] - s.position[i];
  const double restLength = length(d);
  POLYCRACK_ASSERT(restLength > 0.0, "bonded centroids must differ");
  const double area = h * s.thickness;                    // A_b = h d
  const double secondMoment = s.thickness * h * h * h / 12.0;  // I_b = d h^3 / 12
  const double slenderness = h / restLength;
  const double phi = shearFlexibility * slenderness * slenderness;  // 12 E I / (kappa G A L0^2)
  b.first.push_back(i);
  b.second.push_back(j);
  b.restLength.push_back(restLength);
  b.sharedEdgeLength.push_back(h);
  b.axialStiffness.push_back(bondModulus * area / restLength);
  b.bendingStiffness.push_back(bondModulus * secondMoment / restLength / (1.0 + phi));
  b.shearParameter.push_back(phi);
  b.restChordDirection.push_back((1.0 / restLength) * d);
  b.reducedMass.push_back(s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]));
  b.strengthFactor.push_back(strengthFactor);
  b.broken.push_back(0);
  b.justBroken.push_back(0);
  b.breakEnergy.push_back(0.0);
  b.breakForce.push_back({});
  b.strain.push_back(0.0);
  b.forceOnFirst.push_back({});
  b.torqueFirst.push_back(0.0);
  b.torqueSecond.push_back(0.0);
  const std::size_t k = b.size() - 1;
  withBondKind(bondKindOf(s.bondLaw), [&](auto kind) {
    using K = decltype(kind);
    if constexpr (K::kStateColumns > 0) {
      b.lawState.insert(b.lawState.end(), std::begin(K::kInitialState), std::end(K::kInitialState));
    }
    if constexpr (K::kConstantColumns > 0) {
      b.lawConstants.resize(b.lawConstants.size() + K::kConstantColumns);
      K::setConstants(s.bondLaw, b, k, bondModulus, &b.lawConstants[k * K::kConstantColumns]);
    }
  });
  return static_cast<std::uint32_t>(k);
}

BondBreak breakRecord(const System& s, std::size_t k) {
  const BondArrays& b = s.bonds;
  const std::uint32_t i = b.first[k], j = b.second[k];
  const Vec2 d = s.position[j] - s.position[i];
  BondBreak record;
  record.bond = static_cast<std::uint32_t>(k);
  record.step = s.stepCount;
  record.time = s.time;
  record.midpoint = 0.5 * (s.position[i] + s.position[j]);
  record.angle = std::atan2(d.y, d.x);
  record.strain = b.strain[k];
  record.energy = b.breakEnergy[k];
  record.force = b.breakForce[k];
  record.chord = d;
  return record;
}

void recordBreaks(System& s) {
  BondArrays& b = s.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.justBroken[k]) continue;
    b.justBroken[k] = 0;
    s.breaks.push_back(breakRecord(s, k));
  }
}

}  // namespace polycrack
