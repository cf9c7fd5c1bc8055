// The 3D engine's step (sim3d/step3d) on generated specimens:
//  - a free bonded specimen with random velocities and spins keeps its linear and angular momentum
//    to 1e-10 relative under the whole step, contacts and breaks included (every contact and bond
//    is a force pair at one point with opposite couples: docs/model.md section 12);
//  - a specimen pressed between two frictionless platens (no contact stiffness between its particles)
//    has the initial stiffness E A / H of the bond kind's elastic constants (rigid-body spring:
//    E = E0 (2 + 3 alpha) / (4 + alpha)), in series with the two platens' contacts (the sum of
//    k A_f / (2 r) over the loaded faces' cells, each);
//  - pressed on, it reaches its first breaks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "polycrack/analysis/linear_fit.hpp"
#include "support/system3d_specimen.hpp"

namespace polycrack {
namespace {

struct Momenta {
  Vec3 linear, angular;
  double linearScale = 0.0, angularScale = 0.0;
};

Momenta momenta(const System3D& s) {
  Momenta m;
  for (std::size_t k = 0; k < s.particleCount(); ++k) {
    const Vec3 p = s.constants.mass[k] * s.state.velocity[k];
    const Vec3 orbital = cross(s.state.position[k], p);
    const Vec3 spin = worldAngularMomentum(s.state.orientation[k], s.state.rotationMomentum[k]);
    m.linear += p;
    m.angular += orbital + spin;
    m.linearScale += length(p);
    m.angularScale += length(orbital) + length(spin);
  }
  return m;
}

TEST(System3D, FreeSpecimenKeepsMomentaWithContactsAndBreaks) {
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    const Specimen3D specimen = generateSpecimen3D(testing::boxSpecimen3D(0.03, 0.03, 0.03, 0.005, 4));
    System3DParameters p = testing::concrete3D(kind);
    p.bondStrainLimit = 1e-5;
    p.bondRotationLimit = 1e-4;
    p.bondTwistLimit = 1e-4;
    p.contact.normalDamping = 1e4;
    p.contact.tangentialDamping = 1e4;
    p.bondDamping = 1e4;
    System3D s = buildSystem3D(specimen, p, {});
    testing::randomMotion(&s, 0.5, 50.0, 17);
    const Momenta start = momenta(s);
    std::int64_t contactSteps = 0;
    for (int k = 0; k < 2500; ++k) {
      step3D(s);
      contactSteps += s.workspace.activeContacts > 0;
    }
    const Momenta end = momenta(s);
    const double linear = length(end.linear - start.linear) / start.linearScale;
    const double angular = length(end.angular - start.angular) / start.angularScale;
    std::printf("%s: %zu cells, %zu of %zu bonds broken, %lld contacts at the end, list built %lld times; "
                "momentum drift %.2g, angular %.2g\n",
                std::string(bondLaw3DKindName(kind)).c_str(), s.particleCount(), s.state.breaks.size(),
                s.constants.bondRest.size(), static_cast<long long>(s.workspace.activeContacts),
                static_cast<long long>(s.workspace.list.builds), linear, angular);
    EXPECT_GT(s.state.breaks.size(), 0u);
    EXPECT_GT(contactSteps, 100);
    EXPECT_LT(linear, 1e-10);
    EXPECT_LT(angular, 1e-10);
  }
}

struct Pressed {
  double measuredStiffness = 0.0, expectedStiffness = 0.0;  // [N/m]
  double strainAtFirstBreak = 0.0;                          // [-]
  std::size_t breaksAtEnd = 0;
  std::size_t fitPoints = 0;
};

// Frictionless platens at 0.02 m/s (the specimen's strain rate about 0.7 / s, its first mode's
// period about 1e-5 s), contact and bond damping against the ringing.
Pressed press(double strainLimit, int maxSteps) {
  const Specimen3D specimen = generateSpecimen3D(testing::boxSpecimen3D(0.03, 0.03, 0.03, 0.005, 4));
  System3DParameters p = testing::concrete3D(BondLaw3DKind::RigidBodySpring);
  p.friction = 0.0;
  // no contact stiffness between particles: a pressed bonded face would add k A / l to its normal
  // spring (docs/model.md section 6), and the stiffness tested is the bonds' alone
  p.contact.stiffness = 0.0;
  p.bondDamping = 2e5;
  p.contact.normalDamping = 2e5;
  p.bondStrainLimit = strainLimit;
  const double platenStiffness = 10.0 * p.bondMaterial.modulus;  // [Pa]
  const double speed = 0.02;
  System3D s = buildSystem3D(specimen, p, testing::platens3D(specimen, speed, {platenStiffness, 2e5, 0.0, 0.0}, 0.0));
  Vec3 lo, hi;
  testing::specimenExtents(specimen, &lo, &hi);
  const double height = hi.y - lo.y, area = (hi.x - lo.x) * (hi.z - lo.z);
  const double e = rigidBodySpringModulus(p.bondMaterial.modulus, p.bondMaterial.shearRatio);
  // the platens' contacts: each face cell F = k A_f delta / (2 r) over the loaded face, in series
  double contactCompliance = 0.0;
  {
    double sumFaceStiffness = 0.0;  // sum over the cells on y = lo.y of k A_f / (2 r)
    const CellComplex& c = specimen.cells;
    for (int cell = 0; cell < specimen.cellCount(); ++cell) {
      for (int f = c.cellFaceBegin[cell]; f < c.cellFaceBegin[cell + 1]; ++f) {
        if (c.faceNeighbour[f] >= 0) continue;
        Vec3 normal;
        double offset = 0.0;
        facePlane(c, f, &normal, &offset);
        if (normal.y > -0.999) continue;
        // the face's area by its fan
        Vec3 s2;
        for (int k = 1; k + 1 < c.faceCornerCount(f); ++k) s2 += cross(c.corner(f, k) - c.corner(f, 0), c.corner(f, k + 1) - c.corner(f, 0));
        sumFaceStiffness += platenStiffness * 0.5 * length(s2) / (2.0 * equivalentRadius3D(specimen.volume[static_cast<std::size_t>(cell)]));
      }
    }
    contactCompliance = 2.0 / sumFaceStiffness;
  }
  Pressed out;
  out.expectedStiffness = 1.0 / (height / (e * area) + contactCompliance);
  std::vector<double> displacement, load;
  // the fit's range: strains 5e-5 (two of the specimen's periods after the start) to 3e-4, before
  // the first break
  for (int k = 0; k < maxSteps; ++k) {
    step3D(s);
    const double d = speed * s.state.time;
    const double f = 0.5 * (s.state.bodies[1].reaction.y - s.state.bodies[0].reaction.y);
    if (s.state.breaks.empty() && d > 5e-5 * height && d < 3e-4 * height) {
      displacement.push_back(d);
      load.push_back(f);
    }
    if (out.strainAtFirstBreak == 0.0 && !s.state.breaks.empty()) out.strainAtFirstBreak = d / height;
  }
  out.measuredStiffness = fitLine(displacement, load).slope;
  out.breaksAtEnd = s.state.breaks.size();
  out.fitPoints = load.size();
  std::printf("pressed: dt %.3g s, %zu steps, stiffness %.4g N/m (E A / H with the contacts %.4g, E A / H %.4g), "
              "first break at strain %.3g (limit %.3g), %zu breaks\n",
              s.state.timeStep, static_cast<std::size_t>(s.state.step), out.measuredStiffness, out.expectedStiffness,
              e * area / height, out.strainAtFirstBreak, strainLimit, out.breaksAtEnd);
  // breaks in step order, bond order within a step
  for (std::size_t k = 1; k < s.state.breaks.size(); ++k) {
    const BondBreak3D &a = s.state.breaks[k - 1], &b = s.state.breaks[k];
    EXPECT_TRUE(a.step < b.step || (a.step == b.step && a.bond < b.bond));
  }
  return out;
}

TEST(System3D, PressedSpecimenHasTheBondKindsStiffnessAndBreaks) {
  const Pressed r = press(1e-4, 3500);
  // measured 1.138: the network of 6 x 6 x 6 cells is stiffer than the homogeneous bulk's E by the
  // cut cells at its faces and its bodies' reference points at the centroids (the formula's
  // lattice has them at the generators, on the chord normal to the face)
  EXPECT_NEAR(r.measuredStiffness / r.expectedStiffness, 1.0, 0.15);
  EXPECT_GT(r.fitPoints, 200u);
  EXPECT_GT(r.breaksAtEnd, 0u);
  EXPECT_GT(r.strainAtFirstBreak, 0.0);
}

}  // namespace
}  // namespace polycrack
