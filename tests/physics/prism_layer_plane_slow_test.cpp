// A layer of prisms (specimen3d/extrusion: the plane specimen's cells extruded by t) reproduces
// the plane compression test per unit thickness (docs/model.md section 12, "Prisms: consistency
// with the plane model"). The plane run is LabTest's (d = 0.1 m), the 3D one the 3D engine's on
// the prisms (t = 4 a = 0.02 m) with the 3D compression test's platens, bonds.model_3d =
// "timoshenko"; no mass scaling (the 3D engine has none). What agrees to rounding, and what within
// what tolerance and why:
//  - masses and the moments of inertia about z, per unit thickness: rounding (1e-13 asserted);
//  - the bonds' constants per unit thickness, E A / L0, E I_z / (L0 (1 + Phi)) and Phi, with
//    A = h t, I_z = t h^3 / 12 the face's (the plane beam's h d, d h^3 / 12): rounding (1e-12);
//  - the step's bound: the 3D rows of the free layer within 1 % of the plane's (the rotations
//    about the in-plane axes and the contact sites on the faces are rows the plane lacks); the
//    rig's bound lower, 0.71 of it (the platens' sites take the bounding sphere's disc, radius
//    >= t / 2: a bound, no physics); the runs below share the smaller step;
//  - the forces on one plane state copied into the layer (elastic, and after eight breaks), F the
//    load over the cells across the width: with the plane's characteristic length (r = sqrt(A /
//    pi); the 3D law's volume radius differs by a shape factor) and without the dampers they agree
//    to rounding (2e-11 F measured, 1e-9 asserted: the bond's chord rotation, the clips of thin
//    overlaps); with the dampers within 5e-3 F (2e-2 asserted: a contact's v_n is taken at the
//    overlap's centroid, the plane's at the contact line's midpoint, and differs by w x (c - m));
//    the torques about z within 0.035 F a (0.1 asserted: the contact force acts at c, not m, a
//    lever along the contact line); the z forces and the torques about x, y are rounding (1e-12
//    F, F t measured, 1e-10 asserted);
//  - the run to the first breaks (both on the smaller step): the platen loads within 1.1e-3 per
//    unit thickness until the first break (2e-3 asserted: those torques and dampers turn the cells
//    otherwise, by 15-20 % of the rotations' size), the first eight broken bonds the same bonds in
//    the same order, each 1.5-1.8 % of the plane's step later (3 % asserted: the rotations enter
//    the break rule); the layer's z motion stays below 2.5e-7 a (1e-6 asserted: no z platens, by
//    symmetry every force on a prism lies in its mid-plane, to rounding).
//  - the 3D compression test of the prisms as it runs (experiments3d/compression3d: its own step
//    and the 3D law's radius r = (3 V / (4 pi))^(1/3), 1.76 times the plane's for t = 4 a, so
//    that every contact is 0.57 as stiff), to the same platen travel in the elastic part: the
//    stress 0.681 of the plane's (the platens' contacts in series with 8 cells across carry most
//    of the compliance), the band gauges' secant modulus 0.935 of it (a pressed face's contact in
//    parallel with its bond), the strain ratio of the x gauge 0.177 against the plane's 0.193
//    (0.02, 0.02 and 0.03 asserted). No cell of a layer lies in a z band (both are within two a
//    of the z faces, the centroids at t / 2 = 2 a): strain_lat_z is NaN, strain_lat the x gauge
//    and strain_ratio its ratio.
// The masses, inertias, bond constants, undamped forces and loads were checked to fail when the
// layer's thickness enters the comparison as 1.01 t (kThicknessScale).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/integrate/rigid_rotation.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/sim3d/step3d.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen3d/extrusion.hpp"
#include "support/small_run.hpp"

namespace polycrack {
namespace {

constexpr double kLayer = 0.02;          // t [m], 4 a; the plane's d is 0.1 m
constexpr double kThicknessScale = 1.0;  // t as the comparison takes it (1.001 to see each check fail)

// The small compression test (4 cm square of 5 mm cells, 64) at 0.5 m/s, a row every 50 steps.
SimulationParameters consistencyParameters() {
  SimulationParameters p = testing::smallCompressionParameters();
  p.run.massScaling = 0.0;
  p.bonds.model3d = BondModel3D::Timoshenko;
  p.output.every = 50;
  p.loading.velocity = 0.5;
  return p;
}

double perLayer() { return kThicknessScale * kLayer; }

// The layer's world axis of a principal axis k of particle i.
Vec3 principalAxis(const System3D& s, std::size_t i, int k) {
  return rotate(s.state.orientation[i], {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0});
}

// The plane's characteristic length in the layer: r = sqrt(A / pi) with A = V / t.
void usePlaneRadii(const Specimen3D& prisms, System3D* s) {
  for (std::size_t i = 0; i < prisms.volume.size(); ++i) {
    s->constants.equivalentRadius[i] = std::sqrt(prisms.volume[i] / (kLayer * std::numbers::pi));
  }
}

// The plane state (particles, broken bonds, platens) in the layer: centroids at their z, each
// prism turned about z by the plane angle from its rest orientation q0, spin about z.
void copyPlaneState(const System& s2, const std::vector<Quaternion>& q0, const Specimen3D& prisms, System3D* s3) {
  System3DState& x = s3->state;
  for (std::size_t i = 0; i < x.position.size(); ++i) {
    x.position[i] = {s2.position[i].x, s2.position[i].y, prisms.centroid[i].z};
    x.velocity[i] = {s2.velocity[i].x, s2.velocity[i].y, 0.0};
    x.orientation[i] = quaternionFromAxisAngle({0.0, 0.0, 1.0}, s2.angle[i]) * q0[i];
    const Vec3 body = rotateInverse(x.orientation[i], {0.0, 0.0, s2.angularVelocity[i]});
    const Vec3 inv = s3->constants.inversePrincipalInertia[i];
    x.rotationMomentum[i] = rotationMomentumOf(x.orientation[i], {body.x / inv.x, body.y / inv.y, body.z / inv.z});
  }
  for (std::size_t k = 0; k < x.bondBroken.size(); ++k) x.bondBroken[k] = s2.bonds.broken[k];
  for (std::size_t b = 0; b < x.bodies.size(); ++b) {
    x.bodies[b].position = {0.0, s2.bodies[b].displacement.y, 0.0};
    x.bodies[b].velocity = {s2.bodies[b].velocity.x, s2.bodies[b].velocity.y, 0.0};
  }
  s3->workspace.list.valid = false;
}

TEST(PrismLayerPlane, MassesBondsAndTheStepPerUnitThickness) {
  const SimulationParameters p = consistencyParameters();
  const Specimen plane = generateSpecimen(p.specimen);
  const Specimen3D prisms = extrudeSpecimen(plane, kLayer);
  const double d = p.specimen.thickness, t = perLayer();
  const System s2 = buildSystem(plane, p);
  const System3D s3 = buildSystem3D(prisms, system3DParameters(p), compressionPlatens3D(p, prisms));
  double mass = 0.0, inertia = 0.0;
  for (std::size_t i = 0; i < plane.particles.size(); ++i) {
    mass = std::max(mass, std::abs(s3.constants.mass[i] / t - s2.mass[i] / d) / (s2.mass[i] / d));
    // the principal axis along z (a prism's z axis is principal by its mirror symmetry)
    double aboutZ = 0.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 inv = s3.constants.inversePrincipalInertia[i];
      if (std::abs(principalAxis(s3, i, k).z) > 0.5) aboutZ = 1.0 / (k == 0 ? inv.x : (k == 1 ? inv.y : inv.z));
    }
    const double plane2 = 1.0 / s2.inverseInertia[i] / d;
    inertia = std::max(inertia, std::abs(aboutZ / t - plane2) / plane2);
  }
  std::printf("masses per unit thickness within %.2g, moments of inertia about z within %.2g\n", mass, inertia);
  EXPECT_LT(mass, 1e-13);
  EXPECT_LT(inertia, 1e-13);

  // The beam per unit thickness: the rest frame's axis along world z carries the plane bending.
  ASSERT_EQ(s3.constants.bondRest.size(), s2.bonds.size());
  double axial = 0.0, bending = 0.0, shear = 0.0;
  for (std::size_t k = 0; k < s2.bonds.size(); ++k) {
    const BondRest3D& b = s3.constants.bondRest[k];
    const Quaternion frame = s3.state.orientation[s3.constants.bondFirst[k]] * b.frameInI;
    const bool yIsZ = std::abs(rotate(frame, {0.0, 1.0, 0.0}).z) > 0.5;
    const double bend3 = yIsZ ? b.rotationStiffness.y : b.rotationStiffness.z;
    const double phi3 = yIsZ ? b.shearParameterY : b.shearParameterZ;
    axial = std::max(axial, std::abs(b.translationStiffness.x / t - s2.bonds.axialStiffness[k] / d) /
                                (s2.bonds.axialStiffness[k] / d));
    bending = std::max(bending, std::abs(bend3 / t - s2.bonds.bendingStiffness[k] / d) / (s2.bonds.bendingStiffness[k] / d));
    shear = std::max(shear, std::abs(phi3 - s2.bonds.shearParameter[k]) / s2.bonds.shearParameter[k]);
  }
  std::printf("bonds per unit thickness: E A / L0 within %.2g, E I / (L0 (1 + Phi)) within %.2g, Phi within %.2g\n",
              axial, bending, shear);
  EXPECT_LT(axial, 1e-12);
  EXPECT_LT(bending, 1e-11);
  EXPECT_LT(shear, 1e-11);

  // The step: the free layer's 3D rows against the plane's, and the rig's platen sites.
  const System3D free = buildSystem3D(prisms, system3DParameters(p), {});
  const double planeStep = stableTimeStep(s2, p.run.timeStepSafety);
  std::printf("dt: plane %.6g s, free layer %.6g s (%.4f), layer with platens %.6g s (%.4f)\n", planeStep,
              free.state.timeStep, free.state.timeStep / planeStep, s3.state.timeStep, s3.state.timeStep / planeStep);
  EXPECT_NEAR(free.state.timeStep / planeStep, 1.0, 0.01);
  EXPECT_NEAR(s3.state.timeStep / planeStep, 0.707, 0.01);
}

TEST(PrismLayerPlane, ForcesOnTheSameStatePerUnitThickness) {
  const SimulationParameters p = consistencyParameters();
  const Specimen plane = generateSpecimen(p.specimen);
  const Specimen3D prisms = extrudeSpecimen(plane, kLayer);
  const double d = p.specimen.thickness, t = perLayer(), a = p.specimen.particleSize;
  LabTest test2(p, plane);
  System& s2 = test2.system();
  System3D s3 = buildSystem3D(prisms, system3DParameters(p), compressionPlatens3D(p, prisms));
  usePlaneRadii(prisms, &s3);
  s2.timeStep = s3.state.timeStep;
  const std::vector<Quaternion> q0 = s3.state.orientation;
  // the elastic state at step 3000 and the one after the first breaks (a load near its peak)
  int checked = 0;
  while (test2.advance() && checked < 2) {
    const bool elastic = s2.stepCount == 3000, broken = s2.breaks.size() >= 8 && checked == 1;
    if (!elastic && !broken) continue;
    ++checked;
    // both laws at the state's velocities (the step's own evaluation had the half step's), with
    // the dampers and without them
    for (bool damped : {true, false}) {
      if (!damped) {
        s2.contactLaw.normalDamping = s2.contactLaw.tangentialDamping = s2.bondLaw.damping = 0.0;
        System3DParameters& q = s3.constants.parameters;
        q.contact.normalDamping = q.contact.tangentialDamping = q.bondDamping = 0.0;
        for (RigBody3DSpec& b : s3.constants.bodySpec) b.law.normalDamping = b.law.tangentialDamping = 0.0;
      }
      computeForces(s2);
      copyPlaneState(s2, q0, prisms, &s3);
      computeForces3D(s3);
      // the scale of a contact's or a bond's force: the load over the cells across the width
      const double largest = s2.bodies[1].reaction.y / d * a / 0.04;
      double force = 0.0, forceZ = 0.0, torque = 0.0, torqueXY = 0.0;
      for (std::size_t i = 0; i < s2.force.size(); ++i) {
        const Vec3 f = (1.0 / t) * s3.state.force[i], tau = (1.0 / t) * s3.state.torque[i];
        const Vec2 f2 = (1.0 / d) * s2.force[i];
        force = std::max(force, length(Vec2{f.x - f2.x, f.y - f2.y}) / largest);
        forceZ = std::max(forceZ, std::abs(f.z) / largest);
        torque = std::max(torque, std::abs(tau.z - s2.torque[i] / d) / (largest * a));
        torqueXY = std::max(torqueXY, length(Vec2{tau.x, tau.y}) / (largest * t));
      }
      std::printf("step %lld, %zu broken, %s: forces within %.2g F (the load over the cells across), z "
                  "forces %.2g F, torques about z within %.2g F a, about x and y %.2g F t\n",
                  static_cast<long long>(s2.stepCount), s2.breaks.size(), damped ? "damped" : "undamped", force, forceZ,
                  torque, torqueXY);
      EXPECT_LT(force, damped ? 0.02 : 1e-9);
      EXPECT_LT(forceZ, 1e-10);
      EXPECT_LT(torque, 0.1);
      EXPECT_LT(torqueXY, 1e-10);
    }
    // back to the run's laws for the second state
    s2.contactLaw = buildSystem(plane, p).contactLaw;
    s2.bondLaw.damping = p.bonds.damping;
    s3.constants.parameters = system3DParameters(p);
    s3.constants.bodySpec = compressionPlatens3D(p, prisms);
  }
  EXPECT_EQ(checked, 2);
}

TEST(PrismLayerPlane, TheLayerFollowsThePlaneRunPastTheFirstBreaks) {
  const SimulationParameters p = consistencyParameters();
  const Specimen plane = generateSpecimen(p.specimen);
  const Specimen3D prisms = extrudeSpecimen(plane, kLayer);
  const double d = p.specimen.thickness, t = perLayer(), a = p.specimen.particleSize;
  LabTest test2(p, plane);
  System& s2 = test2.system();
  System3D s3 = buildSystem3D(prisms, system3DParameters(p), compressionPlatens3D(p, prisms));
  usePlaneRadii(prisms, &s3);
  s2.timeStep = s3.state.timeStep;  // the smaller one (above): the runs share the step
  computeForces3D(s3);
  updateRigBodyControls3D(s3);
  const std::size_t kBreaks = 8;
  double load = 0.0, z = 0.0;
  while (test2.advance() && s2.breaks.size() < kBreaks + 4) {
    for (std::int64_t k = 0; k < p.output.every; ++k) step3D(s3);
    ASSERT_EQ(s2.stepCount, s3.state.step);
    for (std::size_t i = 0; i < prisms.centroid.size(); ++i) z = std::max(z, std::abs(s3.state.position[i].z - prisms.centroid[i].z));
    if (!s2.breaks.empty()) continue;  // the loads until the first break
    const double upper2 = s2.bodies[1].reaction.y / d, upper3 = s3.state.bodies[1].reaction.y / t;
    const double lower2 = s2.bodies[0].reaction.y / d, lower3 = s3.state.bodies[0].reaction.y / t;
    load = std::max({load, std::abs(upper3 - upper2) / upper2, std::abs(lower3 - lower2) / upper2});
  }
  // and the 3D run past its own eighth break
  while (s3.state.breaks.size() < kBreaks && s3.state.step < 2 * s2.stepCount) step3D(s3);
  std::printf("platen loads per unit thickness within %.2g until the first break (step %lld), z motion %.2g a\n", load,
              static_cast<long long>(s2.breaks.front().step), z / a);
  EXPECT_LT(load, 2e-3);
  EXPECT_LT(z, 1e-6 * a);
  ASSERT_GE(s2.breaks.size(), kBreaks);
  ASSERT_GE(s3.state.breaks.size(), kBreaks);
  for (std::size_t k = 0; k < kBreaks; ++k) {
    const double lag = static_cast<double>(s3.state.breaks[k].step - s2.breaks[k].step) / static_cast<double>(s2.breaks[k].step);
    std::printf("break %zu: bond %u at step %lld in the plane, bond %u at step %lld in the layer (%+.2f %%)\n", k,
                s2.breaks[k].bond, static_cast<long long>(s2.breaks[k].step), s3.state.breaks[k].bond,
                static_cast<long long>(s3.state.breaks[k].step), 100.0 * lag);
    EXPECT_EQ(s3.state.breaks[k].bond, s2.breaks[k].bond);
    EXPECT_LT(std::abs(lag), 0.03);
  }
}


// The secant modulus of the band gauge at the last row: stress / -strain_long [Pa].
double secantModulus(const Series& series) {
  return series.last(channel::kStress) / -series.last(channel::kStrainLong);
}

TEST(PrismLayerPlane, TheCompressionTest3DOfThePrismsOnItsOwnStepAndRadii) {
  const SimulationParameters p = consistencyParameters();
  const Specimen plane = generateSpecimen(p.specimen);
  const Specimen3D prisms = extrudeSpecimen(plane, kLayer);
  LabTest test2(p, plane);
  Compression3DTest test3(p, prisms);
  // to the same platen travel, in the elastic part (the plane's first break comes at 4e-4 s)
  const double travel = 0.5 * 1.5e-4;
  while (test2.advance() && test2.series().last(channel::kDisplacement) < travel) {}
  while (test3.advance() && test3.series().last(channel::kDisplacement) < travel) {}
  const Series& a = test2.series();
  const Series& b = test3.series();
  std::printf("dt plane %.4g s, 3D %.4g s; at %.3g m: stress plane %.4g MPa, 3D %.4g MPa (%.4f); gauge modulus %.4g, %.4g GPa (%.4f); "
              "platen strain %.4g %.4g; breaks %zu %zu; strain ratio %.4f %.4f\n",
              test2.system().timeStep, test3.system().state.timeStep, travel, 1e-6 * a.last(channel::kStress), 1e-6 * b.last(channel::kStress),
              b.last(channel::kStress) / a.last(channel::kStress), 1e-9 * secantModulus(a), 1e-9 * secantModulus(b),
              secantModulus(b) / secantModulus(a), a.last(channel::kStrainLongPlaten), b.last(channel::kStrainLongPlaten),
              test2.system().breaks.size(), test3.system().state.breaks.size(), a.last(channel::kStrainRatio), b.last(channel::kStrainRatio));
  double radius = 0.0;
  for (std::size_t i = 0; i < prisms.volume.size(); ++i) {
    radius += test3.system().constants.equivalentRadius[i] / test2.system().equivalentRadius[i];
  }
  radius /= static_cast<double>(prisms.volume.size());
  std::printf("3D radius / plane radius %.4f; lateral x gauge %.4g vs plane %.4g (%.4f)\n", radius,
              b.last(channel::kStrainLatX), a.last(channel::kStrainLat), b.last(channel::kStrainLatX) / a.last(channel::kStrainLat));
  // the 3D radius of a prism 4 a thick is 1.76 times the plane's: every contact 0.57 as stiff
  EXPECT_NEAR(radius, 1.757, 0.01);
  ASSERT_TRUE(test2.system().breaks.empty() && test3.system().state.breaks.empty());
  // the platen contacts, in series with the specimen (8 cells across): 0.68 of the plane's stress
  EXPECT_NEAR(b.last(channel::kStress) / a.last(channel::kStress), 0.681, 0.02);
  // the gauges see the lattice alone: a pressed face's contact in parallel with its bond
  EXPECT_NEAR(secantModulus(b) / secantModulus(a), 0.935, 0.02);
  // the lateral gauge along x against the plane's; the z gauge of a layer has no bands, so
  // strain_lat is the x gauge and strain_ratio its ratio
  const double ratio2 = -a.last(channel::kStrainLat) / a.last(channel::kStrainLong);
  const double ratio3 = -b.last(channel::kStrainLatX) / b.last(channel::kStrainLong);
  std::printf("strain ratio plane %.4f, 3D along x %.4f\n", ratio2, ratio3);
  EXPECT_NEAR(ratio3, ratio2, 0.03);
  EXPECT_TRUE(std::isnan(b.last(channel::kStrainLatZ)));
  EXPECT_EQ(b.last(channel::kStrainLat), b.last(channel::kStrainLatX));
  EXPECT_DOUBLE_EQ(b.last(channel::kStrainRatio), ratio3);
}

}  // namespace
}  // namespace polycrack
