#include "polycrack/sim/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "polycrack/sim/system.hpp"

namespace polycrack {

double stableTimeStep(const System& s, double safetyFactor) {
  const std::uint32_t n = s.particleCount();
  std::vector<double> stiffness(n, 0.0);
  const BondArrays& b = s.bonds;
  const bool beams = s.bondLaw.model == BondModel::Beam;
  for (std::size_t k = 0; k < b.size(); ++k) {
    double kb = b.axialStiffness[k];
    if (beams) kb = std::max(kb, 12.0 * b.bendingStiffness[k] / (b.restLength[k] * b.restLength[k]));
    stiffness[b.first[k]] += kb;
    stiffness[b.second[k]] += kb;
  }
  // A wall's tangential spring k_s d at the particle's bounding radius r_b: translational plus
  // rotational compliance, k_eff = k_s d m (1/m + r_b^2 / I) (counted for every particle).
  double shearStiffness = 0.0;
  for (const Wall& w : s.walls) shearStiffness = std::max(shearStiffness, w.shearStiffness);
  double dt = INFINITY;
  for (std::uint32_t i = 0; i < n; ++i) {
    const ConvexPolygon& v = s.shape[i].local;
    double perimeter = 0.0;
    for (int e = 0; e < v.count; ++e) perimeter += length(v[(e + 1) % v.count] - v[e]);
    const double contactStiffness =
        s.contactLaw.stiffness * s.thickness * perimeter / (2.0 * s.equivalentRadius[i]);
    double k = stiffness[i] + contactStiffness;
    if (shearStiffness > 0.0) {
      const double r = s.boundingRadius[i];
      k += shearStiffness * s.thickness * (1.0 + s.mass[i] * r * r * s.inverseInertia[i]);
    }
    if (k > 0.0) dt = std::min(dt, std::sqrt(s.mass[i] / k));
  }
  const double damping = std::max(s.contactLaw.normalDamping, s.contactLaw.tangentialDamping);
  dt = safetyFactor * dt;
  if (damping > 0.0) dt = std::min(dt, safetyFactor / damping);
  return dt;
}

}  // namespace polycrack
