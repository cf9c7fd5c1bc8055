// The 3D Timoshenko bond (force3d/bond_laws3d) reduces to the plane beam of section 3
// (force/bond_forces evaluateBond) for the face of an extruded prism, h x d, in plane motion: the
// same force in the plane, no force out of it, the same end moments about z, for random small
// motions and for Euler-Bernoulli and Timoshenko beams. The two compute the chord rotation in
// different ways (atan2 of the chord against its rest direction; the quaternion of the co-rotated
// frame), so they agree to rounding, not bit for bit: 1e-9 of the largest term asserted (the
// rotations' rounding, 1e-16 rad, against end rotations of 1e-5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/force/bond_kinds.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kLength = 0.01, kThickness = 0.1, kModulus = 30e9, kDensity = 2400.0;

TEST(Beam3DPlane, TimoshenkoReducesToThePlaneBeam) {
  Rng rng(21);
  double largest = 0.0;  // the largest difference, relative to the scale
  for (double kappa : {5.0 / 6.0, 0.0}) {
    for (double h : {0.004, 0.01, 0.015}) {
      BondParameters parameters;
      parameters.beamTheory = kappa > 0.0 ? BeamTheory::Timoshenko : BeamTheory::EulerBernoulli;
      parameters.poissonRatio = 0.2;
      parameters.shearFactor = kappa > 0.0 ? kappa : 5.0 / 6.0;
      System s;
      s.thickness = kThickness;
      s.bondLaw.model = BondModel::Beam;
      s.bondLaw.maxStrain = s.bondLaw.maxRotation = 1.0;
      s.bondLaw.damping = 0.0;
      addParticle(s, testing::rectangle({0.0, 0.0}, kLength, h), kDensity);
      addParticle(s, testing::rectangle({kLength, 0.0}, kLength, h), kDensity);
      addBond(s, 0, 1, h, kModulus, beamShearFlexibility(parameters));

      // the shared face: h along y, d along z, at the chord's midpoint
      BondFace3D face;
      face.area = h * kThickness;
      face.centroid = {0.5 * kLength, 0.0, 0.0};
      face.normal = {1.0, 0.0, 0.0};
      const double aboutY = h * kThickness * kThickness * kThickness / 12.0;  // int z^2 dA
      const double aboutZ = kThickness * h * h * h / 12.0;                    // int y^2 dA: the plane's I_b
      if (aboutY < aboutZ) {
        face.minorAxis = {0.0, 1.0, 0.0}, face.majorAxis = {0.0, 0.0, 1.0};
        face.secondMomentMinor = aboutY, face.secondMomentMajor = aboutZ;
      } else {
        face.minorAxis = {0.0, 0.0, 1.0}, face.majorAxis = {0.0, -1.0, 0.0};
        face.secondMomentMinor = aboutZ, face.secondMomentMajor = aboutY;
      }
      BondMaterial3D m;
      m.modulus = kModulus;
      m.poissonRatio = 0.2;
      m.shearFactor = kappa;
      const BondRest3D rest = makeBondRest3D(BondLaw3DKind::Timoshenko, m, face, {}, {}, s.mass[0],
                                             {kLength, 0.0, 0.0}, {}, s.mass[1]);
      const Vec2 restPosition[2] = {s.position[0], s.position[1]};
      for (int trial = 0; trial < 50; ++trial) {
        BondEnd3D ends[2];
        for (int p = 0; p < 2; ++p) {
          s.position[static_cast<std::size_t>(p)] =
              restPosition[p] + 1e-6 * Vec2{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
          s.angle[static_cast<std::size_t>(p)] = 1e-4 * rng.uniform(-1.0, 1.0);
          const Vec2 x = s.position[static_cast<std::size_t>(p)];
          ends[p].position = {x.x, x.y, 0.0};
          ends[p].orientation =
              quaternionFromAxisAngle({0.0, 0.0, 1.0}, s.angle[static_cast<std::size_t>(p)]);
        }
        ASSERT_FALSE(withBondKind(bondKindOf(s.bondLaw), [&](auto kind) { return evaluateBond<decltype(kind)>(s, 0); }));
        BondForces3D f;
        BondDeformation3D g;
        evaluateBond3D(rest, 0.0, ends[0], ends[1], &f, &g);
        const Vec2 onFirst = s.bonds.forceOnFirst[0];
        const double scale =
            std::max(length(onFirst),
                     (std::abs(s.bonds.torqueFirst[0]) + std::abs(s.bonds.torqueSecond[0])) / kLength);
        largest = std::max({largest, std::abs(f.forceOnJ.x + onFirst.x) / scale,
                            std::abs(f.forceOnJ.y + onFirst.y) / scale,
                            std::abs(f.torqueOnJ.z - s.bonds.torqueSecond[0]) / (scale * kLength)});
        EXPECT_NEAR(-f.forceOnJ.x, onFirst.x, 1e-9 * scale) << h << " " << kappa;
        EXPECT_NEAR(-f.forceOnJ.y, onFirst.y, 1e-9 * scale);
        EXPECT_NEAR(f.forceOnJ.z, 0.0, 1e-9 * scale);
        EXPECT_NEAR(f.torqueOnI.z, s.bonds.torqueFirst[0], 1e-9 * scale * kLength);
        EXPECT_NEAR(f.torqueOnJ.z, s.bonds.torqueSecond[0], 1e-9 * scale * kLength);
        EXPECT_NEAR(length(Vec3{f.torqueOnI.x, f.torqueOnI.y, 0.0}), 0.0, 1e-9 * scale * kLength);
        EXPECT_NEAR(g.normalStrain, s.bonds.strain[0], 1e-12);
      }
    }
  }
  std::printf("the 3D Timoshenko bond against the plane beam: within %.2g of the largest term\n", largest);
}

}  // namespace
}  // namespace polycrack
