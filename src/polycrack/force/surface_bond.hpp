#pragma once
// The beam with the bond failure surface (docs/model.md section 3, "The bond failure surface"):
// the plane frame element of force/frame_bond.hpp (Timoshenko, or Euler-Bernoulli where the
// bond's Phi is 0), whose strength is the surface of force/bond_failure_surface on the face
// strains of its end rotations (beamFaceStrains) and which softens with its fracture energy
// instead of breaking at once: every force and moment of the element, the axial damper's too, is
// the intact element's times (1 - d). It breaks (is flagged and removed, breakBond) once it counts
// as broken (bondCountsAsBroken: (1 - d) lambda_max <= r_b). A bond kind (force/bond_kind.hpp).
#include <cstddef>

#include "polycrack/force/bond_failure_surface.hpp"
#include "polycrack/force/bond_kind.hpp"
#include "polycrack/force/frame_bond.hpp"

namespace polycrack {

struct SurfaceBond {
  static constexpr bool kEndRotations = true;
  // BondFailureState: d, lambda_max; a new bond starts intact, inside the surface.
  static constexpr std::size_t kStateColumns = 2;
  static constexpr double kInitialState[kStateColumns] = {BondFailureState{}.damage, BondFailureState{}.maxLoadingRatio};
  // BondSoftening (E, 1 / E, S, m) and the BeamFaceGeometry's two factors (h / (2 L0 (1 + Phi)),
  // h^2 / (2 alpha L0^2 (1 + Phi))), built once per bond (setConstants) so that a call only multiplies.
  static constexpr std::size_t kConstantColumns = 6;

  // Bond k's constants from its modulus E_b [Pa], rest length, section depth h, Phi and strength
  // factor s_k (the bond arrays' columns, set before).
  static void setConstants(const BondLaw& law, const BondArrays& b, std::size_t k, double modulus, double* constants) {
    const BondSoftening softening = bondSoftening(law.surface, modulus, b.restLength[k], b.strengthFactor[k]);
    const BeamFaceGeometry face =
        beamFaceGeometry(b.shearParameter[k], b.sharedEdgeLength[k], b.restLength[k], law.surface.stiffnessRatio);
    constants[0] = softening.modulus;
    constants[1] = softening.inverseModulus;
    constants[2] = softening.strengthScale;
    constants[3] = softening.ductility;
    constants[4] = face.bendingFactor;
    constants[5] = face.shearFactor;
  }

  static bool evaluate(const BondLaw& law, const BondArrays& b, std::size_t k, const BondDeformation& d,
                       double* state, BondLoads* loads) {
    const double* c = &b.lawConstants[k * kConstantColumns];
    const BondSoftening softening{c[0], c[1], c[2], c[3]};
    const BeamFaceGeometry face{b.shearParameter[k], c[4], c[5]};
    const BondFaceStrains strains = beamFaceStrains(d.strain, d.rotationFirst, d.rotationSecond, face);
    BondFailureState failure{state[0], state[1]};
    const double damage = updateBondFailure(law.surface, softening, strains, failure);
    state[0] = failure.damage;
    state[1] = failure.maxLoadingRatio;
    if (bondCountsAsBroken(failure, law.surface)) return true;
    // (the bond's column Phi: Timoshenko's, or 0 for Euler-Bernoulli bonds)
    TimoshenkoBond::elasticLoads(law, b, k, d, loads);
    const double intact = 1.0 - damage;
    loads->forceOnFirst = intact * loads->forceOnFirst;
    loads->torqueFirst *= intact;
    loads->torqueSecond *= intact;
    return false;
  }

  // The secant energy (1 - d) U of the frame element's elastic energy U (FrameBond::storedEnergy)
  // at the bond's damage: what unloading along the secant to the origin would give back.
  static double storedEnergy(const BondArrays& b, std::size_t k, const BondDeformation& d) {
    return (1.0 - b.lawState[k * kStateColumns]) * TimoshenkoBond::storedEnergy(b, k, d);
  }

  // The undamaged element: its stiffness bounds the softened one's, (1 - d) K <= K, so the time
  // step bound stays safe as bonds soften.
  static void addStiffness(const BondArrays& b, std::size_t k, const BondFrame& frame, ElementMatrix* element) {
    TimoshenkoBond::addStiffness(b, k, frame, element);
  }
};

}  // namespace polycrack
