#pragma once
// The bond failure surface on a 3D face bond (docs/model.md section 12, "The failure surface in
// 3D"): the surface and softening of force/bond_failure_surface (a pure law of a face's strains
// and state) read from the section's elastic resultants of force3d/bond_laws3d, for both bond
// forms. With E the bond's normal modulus, alpha the surface's stiffness ratio and, in the bond's
// local frame, A the face's area, I_y, I_z its second moments, I_p its polar moment, c_y, c_z, r
// its largest extents along y, along z and from its centroid (over its corners):
//   eps_N = the bond's normal strain (t_N = E eps_N at the centroid: the facet's E0 gap_n / L0,
//           the beam's E (L - L0) / L0)
//   eps_T = (|V| / A + |T| r / I_p) / (alpha E)     the shear and the torsion's shear at the rim
//   eps_B = max over the ends of (|M_y| c_z / I_y + |M_z| c_y / I_z) / E
// E eps_B bounds the bending's normal traction at every corner of the face (tight for bending about
// one principal axis of a rectangle) and alpha E eps_T the shear traction: |V| / A is the mean
// shear, as the plane beam takes it, and T r / I_p the torsion's at the rim, exact for the facet
// (its torsional spring beta E0 I_p / L0 is the sum of springs beta E0 / L0 per area, each loaded
// by the twist theta_x times its radius) and the polar formula for the beam. The surface holds at
// the fibres eps_N +- eps_B, each with eps_T (faceLoadingRatio). With no torsion and bending about
// one axis it is the plane beam's surface (force/surface_bond.hpp). The stiffness ratio alpha
// cancels: it scales eps_T, and the surface reads alpha eps_T.
// A softening bond scales all its forces and moments (its damper's too) by (1 - d), as the plane's.
#include <cstddef>

#include "polycrack/core/vec3.hpp"
#include "polycrack/force/bond_failure_surface.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"

namespace polycrack {

// The face's largest extents from its centroid in the bond's local frame [m].
struct BondFaceExtent3D {
  double alongY = 0.0;  // c_y = max |(p - c) . y|
  double alongZ = 0.0;  // c_z = max |(p - c) . z|
  double radius = 0.0;  // r = max |p - c|
};
// Over the face's corners p (world, at rest; count >= 3) about its centroid c.
BondFaceExtent3D bondFaceExtent3D(const BondSection3D& section, Vec3 centroid, const Vec3* corners, std::size_t count);

// A bond's constants of the law, built once when the bond is made.
struct BondSurface3D {
  BondSoftening softening;         // E, 1 / E, S, m (force/bond_failure_surface bondSoftening)
  double shearPerForce = 0.0;      // 1 / (alpha E A) [1/N]
  double shearPerTorque = 0.0;     // r / (alpha E I_p) [1/(N m)]
  double bendingPerMomentY = 0.0;  // c_z / (E I_y) [1/(N m)]
  double bendingPerMomentZ = 0.0;  // c_y / (E I_z) [1/(N m)]
};
// E [Pa] > 0 (the facet's E0, the beam's E), L0 [m] > 0 (the crack band), the section and its
// extents; the bond's strength factor s_k [-] > 0 (its strength scatter, force/strength_scatter;
// 1 without it), which scales the whole surface as in the plane (bondSoftening).
BondSurface3D makeBondSurface3D(const BondFailureConstants& constants, double modulus, double restLength,
                                const BondSection3D& section, const BondFaceExtent3D& extent,
                                double strengthFactor = 1.0);

// The face strains of a bond's deformation (force3d/bond_laws3d evaluateBond3D).
inline BondFaceStrains bondFaceStrains3D(const BondSurface3D& s, const BondDeformation3D& d) {
  BondFaceStrains e;
  e.normal = d.normalStrain;
  e.shear = s.shearPerForce * d.shearForce + s.shearPerTorque * std::abs(d.torque);
  const double bendingI = s.bendingPerMomentY * std::abs(d.momentI[0]) + s.bendingPerMomentZ * std::abs(d.momentI[1]);
  const double bendingJ = s.bendingPerMomentY * std::abs(d.momentJ[0]) + s.bendingPerMomentZ * std::abs(d.momentJ[1]);
  e.bending = std::max(bendingI, bendingJ);
  return e;
}

// (1 - d) times every force and torque of a bond.
inline void scaleBondForces3D(double intact, BondForces3D* f) {
  f->forceOnJ = intact * f->forceOnJ;
  f->torqueOnI = intact * f->torqueOnI;
  f->torqueOnJ = intact * f->torqueOnJ;
}

}  // namespace polycrack
