#pragma once
// The bonds' evaluation, shared by every bond kind (force/bond_kind.hpp): the deformation of a
// bond, its kind's law, the break branch and the break record, and the assembly of a bond.
#include <cstddef>
#include <cstdint>

#include "polycrack/core/small_angle.hpp"
#include "polycrack/core/wrap_angle.hpp"
#include "polycrack/force/bond_kinds.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {

// The beam's shear flexibility E_b / (kappa G_b) = 2 (1 + nu_b) / kappa [-] of the parameters: the
// factor in Phi = 12 E_b I_b / (kappa G_b A_b L0^2) = (E_b / (kappa G_b)) (h / L0)^2 (I_b / A_b =
// h^2 / 12). 0 for Euler-Bernoulli beams and for bars, whose bonds then have Phi = 0.
double beamShearFlexibility(const BondParameters& parameters);

// Adds a bond between particles i and j that share an edge of length h [m]; E_b [Pa] the bond
// modulus, shearFlexibility E_b / (kappa G_b) [-] (beamShearFlexibility; 0: Euler-Bernoulli).
// Rest length = current centroid distance, A_b = h d, I_b = d h^3 / 12,
// Phi = shearFlexibility (h / L0)^2, strength factor s_k [-] > 0 (BondArrays::strengthFactor);
// the kind's state (kStateColumns of the System's bond law, which must be set before) starts at
// its kInitialState (0 for kinds without one), its per-bond constants (kConstantColumns) are
// its setConstants of these. Returns its index.
std::uint32_t addBond(System& system, std::uint32_t i, std::uint32_t j, double sharedEdgeLength,
                      double bondModulus, double shearFlexibility = 0.0, double strengthFactor = 1.0);

// The break branch of every kind, the one place where a bond breaks: bond k is flagged broken
// (for the rest of the run) and justBroken (recordBreaks makes its record after the sweep), what
// it releases is kept for its record (its stored energy [J], its kind's storedEnergy, and the
// force slot of its last evaluation), and its force slots are cleared (it carries no load from
// this step on).
inline void breakBond(BondArrays& b, std::size_t k, double releasedEnergy) {
  b.breakEnergy[k] = releasedEnergy;
  b.breakForce[k] = b.forceOnFirst[k];
  b.broken[k] = 1;
  b.justBroken[k] = 1;
  b.forceOnFirst[k] = {};
  b.torqueFirst[k] = b.torqueSecond[k] = 0.0;
}

// The record of bond k's break, made from the state after the evaluation that broke it.
BondBreak breakRecord(const System& system, std::size_t k);

// Appends the records of the flagged bonds (breakRecord) in bond order, so that they do not
// depend on the thread count, and clears the flags.
void recordBreaks(System& system);

// The bonds' incidence for the sweep's deferral, the same for every bond kind: every bond of
// particle i as second, broken or not, has its first at or above a (the lowest first of each
// particle, kept by the bond incidence).
inline bool bondPartnersFrom(const StepWorkspace& w, std::uint32_t i, std::uint32_t a) {
  return w.bondIncidence.lowestFirst[i] >= a;
}

// Evaluates the intact bond k of kind K (the step's sweep, sim/particle_sweep, instantiated per
// kind): its strain, then its kind's law, which either breaks it (breakBond; returns true) or
// gives its loads (written to its force slots).
template <class K>
inline bool evaluateBond(System& s, std::size_t k) {
  BondArrays& b = s.bonds;
  const std::uint32_t i = b.first[k], j = b.second[k];
  const Vec2 d = s.position[j] - s.position[i];
  BondDeformation deformation;
  deformation.length = length(d);
  deformation.direction = (1.0 / deformation.length) * d;
  deformation.restLength = b.restLength[k];
  deformation.strain = (deformation.length - deformation.restLength) / deformation.restLength;
  b.strain[k] = deformation.strain;
  if constexpr (K::kEndRotations) {
    // end rotations relative to the chord (co-rotational frame): the chord's rotation since the
    // start is the angle from its rest direction r0 to d, atan2(r0 x d, r0 . d), small in a test
    // (no difference of two angles near pi)
    const Vec2 r0 = b.restChordDirection[k];
    const double chordRotation = atan2Small(cross(r0, d), dot(r0, d));
    deformation.rotationFirst = wrapAngle(s.angle[i] - chordRotation);
    deformation.rotationSecond = wrapAngle(s.angle[j] - chordRotation);
  }
  deformation.elongationRate = dot(s.velocity[j] - s.velocity[i], deformation.direction);
  double* state = nullptr;
  if constexpr (K::kStateColumns > 0) state = &b.lawState[k * K::kStateColumns];
  BondLoads loads;
  if (K::evaluate(s.bondLaw, b, k, deformation, state, &loads)) {
    breakBond(b, k, K::storedEnergy(b, k, deformation));
    return true;
  }
  b.forceOnFirst[k] = loads.forceOnFirst;
  b.torqueFirst[k] = loads.torqueFirst;
  b.torqueSecond[k] = loads.torqueSecond;
  return false;
}

}  // namespace polycrack
