#pragma once
// What every bond law (a bond kind) provides, and what the kinds share: the deformation of a
// bond that the step hands to its kind, the loads the kind returns, the axial spring and damper
// every kind has. The kinds themselves are one unit each (force/bar_bond.hpp,
// force/frame_bond.hpp), registered in force/bond_kinds.hpp; docs/architecture.md, "Interaction
// kinds", says how a new one is added.
//
// A kind K is a struct of static members (no virtual call, no allocation: the step switches on
// the kind once, outside its loops, and runs a loop instantiated for K):
//   K::kEndRotations     bool: whether its evaluation needs the end rotations th_i, th_j
//   K::kStateColumns     doubles of per-bond state in BondArrays::lawState (k-th bond at
//                        [k kStateColumns, (k + 1) kStateColumns)); saved, loaded and compared
//                        with the state (sim/system_state "bond law state")
//   K::kInitialState     (kinds with kStateColumns > 0) a new bond's state columns
//   K::kConstantColumns  doubles of per-bond constants in BondArrays::lawConstants (k-th bond at
//                        [k kConstantColumns, (k + 1) kConstantColumns)), built once by addBond
//   K::setConstants(law, bonds, k, modulus, constants)
//                        (kinds with kConstantColumns > 0) bond k's constants from its columns
//                        (set before) and its modulus E_b [Pa]
//   K::evaluate(law, bonds, k, deformation, state, &loads) -> bool
//                        its break decision (true: the bond breaks now and carries no load from
//                        now on; loads are not read) and otherwise its loads; may update its state
//   K::storedEnergy(bonds, k, deformation) -> double
//                        its stored elastic energy [J] in that deformation (what a break releases:
//                        the acoustic emission's source energy, docs/emission.md)
//   K::addStiffness(bonds, k, frame, &element)
//                        its rows of the time-step bound: its stiffness matrix in the reference
//                        configuration (the damper is the shared axial one, addBondDamping)
// The step's incidence for the sweep's deferral is the bond incidence, the same for every kind
// (every kind is a bond between two particles of BondArrays).
#include <cstddef>

#include "polycrack/core/vec2.hpp"
#include "polycrack/force/element_matrix.hpp"
#include "polycrack/model/bonds.hpp"

namespace polycrack {

// The bond's deformation in the current configuration: chord d = x_j - x_i, its length L and
// direction e, the rest length L0, the strain (L - L0) / L0, the elongation rate (v_j - v_i) . e,
// and (for kinds with kEndRotations) the end rotations against the chord [rad].
struct BondDeformation {
  Vec2 direction{};             // e [-]
  double length = 0.0;          // L [m]
  double restLength = 0.0;      // L0 [m]
  double strain = 0.0;          // [-]
  double elongationRate = 0.0;  // [m/s]
  double rotationFirst = 0.0;   // th_i [rad]
  double rotationSecond = 0.0;  // th_j [rad]
};

// What an intact bond exerts: the force on its first particle (the second gets the opposite)
// and the torques on both.
struct BondLoads {
  Vec2 forceOnFirst{};        // [N]
  double torqueFirst = 0.0;   // [N m]
  double torqueSecond = 0.0;  // [N m]
};

// The axial force N (positive in tension) of every kind: E_b A_b / L0 (L - L0) + m_red c dL/dt.
inline double axialForce(const BondLaw& law, const BondArrays& b, std::size_t k, const BondDeformation& d) {
  return b.axialStiffness[k] * (d.length - d.restLength) + b.reducedMass[k] * law.damping * d.elongationRate;
}

// The axial spring's stored energy of every kind, 1/2 E_b A_b / L0 (L - L0)^2 [J].
inline double axialEnergy(const BondArrays& b, std::size_t k, const BondDeformation& d) {
  const double stretch = d.length - d.restLength;
  return 0.5 * b.axialStiffness[k] * stretch * stretch;
}

// The bond's frame in the reference configuration, for its rows of the time-step bound: the
// chord's direction e, n = perp(e), the radii of gyration of its ends rho_i, rho_j [m].
struct BondFrame {
  Vec2 direction{};
  double gyrationFirst = 0.0;   // rho_i [m]
  double gyrationSecond = 0.0;  // rho_j [m]
  // The generalised direction of the chord's stretch: (-e, 0, e, 0).
  ElementVector axial() const { return {-direction.x, -direction.y, 0.0, direction.x, direction.y, 0.0}; }
};

// The axial spring E_b A_b / L0 of every kind, in the time-step bound.
inline void addAxialStiffness(const BondArrays& b, std::size_t k, const BondFrame& frame, ElementMatrix* element) {
  addRankOne(element, frame.axial(), b.axialStiffness[k]);
}

// The axial damper m_red c of every kind, in the time-step bound's damping rows.
inline void addBondDamping(const BondLaw& law, const BondArrays& b, std::size_t k, const BondFrame& frame,
                           ElementMatrix* element) {
  addRankOne(element, frame.axial(), b.reducedMass[k] * law.damping);
}

}  // namespace polycrack
