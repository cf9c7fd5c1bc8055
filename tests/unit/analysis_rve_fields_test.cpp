// RVE strain and stress (analysis/rve_fields): patch tests of the strain against affine
// displacement fields on a generated specimen, which particles get a value, the stress sum and
// its symmetrisation on a hand-built scene, thread independence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/core/parallel.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/sim/step_workspace.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

// A 6 cm square of 3 mm particles (400 particles, full disorder) and its System; RVE radius
// 4 a = 12 mm, so the particles with a value are those whose initial centroid lies at least
// 12 mm inside every face.
struct GeneratedScene {
  static constexpr double kSide = 0.06, kParticleSize = 0.003, kRadius = 4.0 * kParticleSize;
  SimulationParameters parameters;
  Specimen specimen;
  System system;
  GeneratedScene(double side = kSide, double particleSize = kParticleSize) {
    parameters.specimen.width = side;
    parameters.specimen.height = side;
    parameters.specimen.particleSize = particleSize;
    parameters.specimen.seed = 7;
    specimen = generateSpecimen(parameters.specimen);
    system = buildSystem(specimen, parameters);
  }
  // x = X + displacement(X) for every centroid, and the world polygons placed there.
  template <class Field>
  void displace(Field displacement) {
    for (std::uint32_t i = 0; i < system.particleCount(); ++i) {
      system.position[i] = system.initialPosition[i] + displacement(system.initialPosition[i]);
      placeShape(system.shape[i], system.position[i], Rotation{}, &system.worldPolygon[i]);
    }
  }
};

struct Matrix2 {
  double xx, xy, yx, yy;
  Vec2 apply(Vec2 v) const { return {xx * v.x + xy * v.y, yx * v.x + yy * v.y}; }
};

TEST(RveStrain, AffinePatchTestGivesTheImposedStrainAtEveryParticleWithAValue) {
  // u = H X + t with a general (non-symmetric) H of entries ~1e-3: eps = (H + H^T) / 2 at every
  // particle with a value, to 1e-10 absolute (strains of order 1e-3; the formula is exact for
  // affine fields, what remains is rounding of order 1e-15).
  GeneratedScene scene;
  const Matrix2 h{1.3e-3, -0.7e-3, 0.4e-3, -2.1e-3};
  const Vec2 t{2.0e-5, -3.0e-5};
  scene.displace([&](Vec2 x) { return h.apply(x) + t; });
  RveAnalysis rve(scene.system, scene.specimen.outline, GeneratedScene::kRadius);
  RveFields fields;
  rve.evaluate(scene.system, &fields);
  ASSERT_GE(fields.valueCount(), 100u);  // about (36 mm / 3 mm)^2 = 144 particles
  EXPECT_EQ(fields.valueCount(), rve.insideSpecimenCount());  // intact lattice: every RVE closes
  double worst = 0.0;
  for (std::uint32_t i = 0; i < fields.size(); ++i) {
    if (!fields.hasValue(i)) continue;
    worst = std::max({worst, std::abs(fields.strainXx[i] - h.xx), std::abs(fields.strainYy[i] - h.yy),
                      std::abs(fields.strainXy[i] - 0.5 * (h.xy + h.yx))});
  }
  std::printf("largest deviation from (H + H^T) / 2: %.3g\n", worst);
  EXPECT_LE(worst, 1e-10);
}

TEST(RveStrain, RigidTranslationGivesZeroStrain) {
  GeneratedScene scene;
  scene.displace([](Vec2) { return Vec2{3.0e-4, -1.5e-4}; });
  RveAnalysis rve(scene.system, scene.specimen.outline, GeneratedScene::kRadius);
  RveFields fields;
  rve.evaluate(scene.system, &fields);
  ASSERT_GE(fields.valueCount(), 100u);
  for (std::uint32_t i = 0; i < fields.size(); ++i) {
    if (!fields.hasValue(i)) continue;
    EXPECT_LE(std::abs(fields.strainXx[i]), 1e-10) << i;
    EXPECT_LE(std::abs(fields.strainYy[i]), 1e-10) << i;
    EXPECT_LE(std::abs(fields.strainXy[i]), 1e-10) << i;
  }
}

TEST(RveStrain, SmallRigidRotationGivesStrainOfOrderThetaSquared) {
  // u = (R - I)(X - X0): the small-strain tensor is (cos theta - 1) I = -theta^2 / 2 I + O(theta^4)
  // exactly for the affine field, so |eps_ij| <= theta^2 holds with a factor 2 to spare; the
  // diagonal is checked against cos theta - 1 to 1e-12 (relative 2e-6 of theta^2 = 1e-6).
  GeneratedScene scene;
  const double theta = 1e-3;
  const Rotation rotation = Rotation::fromAngle(theta);
  const Vec2 pivot{0.5 * GeneratedScene::kSide, 0.5 * GeneratedScene::kSide};
  scene.displace([&](Vec2 x) { return rotation.apply(x - pivot) + pivot - x; });
  RveAnalysis rve(scene.system, scene.specimen.outline, GeneratedScene::kRadius);
  RveFields fields;
  rve.evaluate(scene.system, &fields);
  ASSERT_GE(fields.valueCount(), 100u);
  for (std::uint32_t i = 0; i < fields.size(); ++i) {
    if (!fields.hasValue(i)) continue;
    EXPECT_LE(std::abs(fields.strainXx[i]), theta * theta) << i;
    EXPECT_LE(std::abs(fields.strainYy[i]), theta * theta) << i;
    EXPECT_LE(std::abs(fields.strainXy[i]), theta * theta) << i;
    EXPECT_NEAR(fields.strainXx[i], std::cos(theta) - 1.0, 1e-12) << i;
    EXPECT_NEAR(fields.strainYy[i], std::cos(theta) - 1.0, 1e-12) << i;
  }
}

TEST(RveFields, ParticlesWhoseInitialCircleLeavesTheOutlineGetNoValueMarkedNaN) {
  // For the square [0, L]^2 the rule "inside the outline, distance to every edge >= r" reads
  // min(x, L - x, y, L - y) >= r for the initial centroid.
  GeneratedScene scene;
  const double r = GeneratedScene::kRadius, side = GeneratedScene::kSide;
  RveAnalysis rve(scene.system, scene.specimen.outline, r);
  RveFields fields;
  rve.evaluate(scene.system, &fields);
  std::size_t inside = 0;
  for (std::uint32_t i = 0; i < fields.size(); ++i) {
    const Vec2 x = scene.system.initialPosition[i];
    const bool expected = std::min({x.x, side - x.x, x.y, side - x.y}) >= r;
    inside += expected;
    EXPECT_EQ(rve.insideSpecimen(i), expected) << i;
    if (!expected) {
      EXPECT_EQ(fields.status[i], static_cast<std::uint8_t>(RveStatus::OutsideSpecimen)) << i;
      for (const std::vector<double>* v : {&fields.stressXx, &fields.stressYy, &fields.stressXy, &fields.strainXx,
                                           &fields.strainYy, &fields.strainXy}) {
        EXPECT_TRUE(std::isnan((*v)[i])) << i;
      }
    } else {
      EXPECT_TRUE(fields.hasValue(i)) << i;
      EXPECT_EQ(fields.strainXx[i], 0.0) << i;  // undeformed: exactly no displacement
    }
  }
  EXPECT_EQ(inside, rve.insideSpecimenCount());
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, fields.size());
}

TEST(RveFields, SameFieldsForOneAndSeveralThreads) {
  if (!parallelThreadsAvailable()) GTEST_SKIP() << "built without OpenMP (POLYCRACK_OPENMP=OFF): one thread only";
  // 2304 particles (above the parallel threshold): each particle writes only its own entry,
  // so the fields are bitwise equal for 1 and 2 threads.
  GeneratedScene scene(0.12, 0.0025);
  ASSERT_GE(scene.system.particleCount(), 2048u);
  const Matrix2 h{1.0e-3, 0.5e-3, -0.2e-3, -1.5e-3};
  scene.displace([&](Vec2 x) { return h.apply(x); });
  RveAnalysis rve(scene.system, scene.specimen.outline, 0.01);
  RveFields one, two;
  scene.system.threadCount = 1;
  rve.evaluate(scene.system, &one);
  scene.system.threadCount = 2;
  rve.evaluate(scene.system, &two);
  ASSERT_GT(one.valueCount(), 1000u);
  EXPECT_EQ(one.status, two.status);
  for (std::uint32_t i = 0; i < one.size(); ++i) {
    if (!one.hasValue(i)) continue;
    EXPECT_EQ(one.strainXx[i], two.strainXx[i]);
    EXPECT_EQ(one.strainXy[i], two.strainXy[i]);
    EXPECT_EQ(one.stressYy[i], two.stressYy[i]);
  }
}

// A 5 x 5 block of 1 cm squares centred on the origin (particle 12 in the middle), RVE radius
// 1.45 cm around the middle one: the set S is the middle particle and its 8 neighbours
// (|x| <= sqrt(2) cm < 1.45 cm, area 9 cm^2), and those 8 are the boundary particles.
struct BlockScene {
  static constexpr double kCell = 0.01, kRadius = 0.0145, kThickness = 0.1;
  System system;
  std::vector<Vec2> outline{{-2.5 * kCell, -2.5 * kCell}, {2.5 * kCell, -2.5 * kCell},
                            {2.5 * kCell, 2.5 * kCell}, {-2.5 * kCell, 2.5 * kCell}};
  BlockScene() {
    system.thickness = kThickness;
    for (int row = -2; row <= 2; ++row) {
      for (int column = -2; column <= 2; ++column) {
        addParticle(system, testing::rectangle({column * kCell, row * kCell}, kCell, kCell), 2400.0);
      }
    }
  }
  static std::uint32_t at(int column, int row) { return static_cast<std::uint32_t>((row + 2) * 5 + column + 2); }
  // A particle contact slot between i < j with the force on j at `point`.
  void contact(std::uint32_t i, std::uint32_t j, Vec2 point, Vec2 forceOnSecond) {
    stepWorkspace(system).candidates.first.push_back(i);
    stepWorkspace(system).candidates.second.push_back(j);
    ContactSlot slot;
    slot.active = true;
    slot.point = point;
    slot.force = forceOnSecond;
    stepWorkspace(system).contacts.particlePairs.push_back(slot);
  }
};

TEST(RveStress, BoundarySumOverOutsideForcesWithSymmetrisationOnAHandBuiltScene) {
  // Forces on the set S (V = 9 cm^2 * 0.1 m = 9e-5 m^3), relative to the centre c = 0:
  //  - contact of S's particle (1, 0) with the outside particle (2, 0) at x = (1.5, 0.2) cm, force
  //    on (1, 0) f = (-300, 40) N   -> T += x (x) f;
  //  - contact between two members of S, (0, 0) and (1, 0), 1e6 N: no contribution;
  //  - bar between (0, 1) in S and (0, 2) outside, force on (0, 1) (0, -500) N, cut where it
  //    leaves (0, 1)'s square: x = (0, 1.5) cm;
  //  - platen contact of (-1, -1) at x = (-1, -1.5) cm with force (0, 200) N.
  // T_xx = 1.5e-2 * -300 = -4.5, T_xy = 1.5e-2 * 40 + -1e-2 * 200 = -1.4,
  // T_yx = 0.2e-2 * -300 = -0.6, T_yy = 0.2e-2 * 40 + 1.5e-2 * -500 + -1.5e-2 * 200 = -10.42.
  // sigma = T / V with sigma_xy = (T_xy + T_yx) / (2 V): the antisymmetric part of T drops.
  BlockScene scene;
  System& s = scene.system;
  const double cell = BlockScene::kCell;
  // Second of the pair gets the slot's force: (1, 0) is index 13, (2, 0) index 14.
  scene.contact(BlockScene::at(1, 0), BlockScene::at(2, 0), {1.5 * cell, 0.2 * cell}, {300.0, -40.0});
  scene.contact(BlockScene::at(0, 0), BlockScene::at(1, 0), {0.5 * cell, 0.0}, {1.0e6, 0.0});
  addBond(s, BlockScene::at(0, 1), BlockScene::at(0, 2), cell, 3.0e10);
  s.bonds.forceOnFirst.back() = {0.0, -500.0};
  s.bodies.push_back(testing::wall(testing::rectangle({0.0, -0.1}, 0.2, 0.1), 0.0));
  stepWorkspace(s).contacts.bodyCandidates.body.push_back(0);
  stepWorkspace(s).contacts.bodyCandidates.particle.push_back(BlockScene::at(-1, -1));
  ContactSlot platen;
  platen.active = true;
  platen.point = {-1.0 * cell, -1.5 * cell};
  platen.force = {0.0, 200.0};
  stepWorkspace(s).contacts.bodyPairs.push_back(platen);

  RveAnalysis rve(s, scene.outline, BlockScene::kRadius);
  RveFields fields;
  rve.evaluate(s, &fields);
  const std::uint32_t p = BlockScene::at(0, 0);
  ASSERT_TRUE(fields.hasValue(p));
  const double volume = 9.0 * cell * cell * BlockScene::kThickness;
  EXPECT_NEAR(fields.setArea[p], 9.0 * cell * cell, 1e-18);
  const double txx = -4.5, txy = -1.4, tyx = -0.6, tyy = -10.42;
  EXPECT_NEAR(fields.stressXx[p], txx / volume, 1e-9 * std::abs(txx / volume));
  EXPECT_NEAR(fields.stressYy[p], tyy / volume, 1e-9 * std::abs(tyy / volume));
  EXPECT_NEAR(fields.stressXy[p], 0.5 * (txy + tyx) / volume, 1e-9 * std::abs(txy / volume));
  // Nothing moved: no strain.
  EXPECT_EQ(fields.strainXx[p], 0.0);
  EXPECT_EQ(fields.strainYy[p], 0.0);
  EXPECT_EQ(fields.strainXy[p], 0.0);
}

TEST(RveStress, BrokenBarsAndInactiveContactsCarryNothing) {
  BlockScene scene;
  System& s = scene.system;
  const double cell = BlockScene::kCell;
  scene.contact(BlockScene::at(1, 0), BlockScene::at(2, 0), {1.5 * cell, 0.0}, {300.0, 0.0});
  stepWorkspace(s).contacts.particlePairs.back().active = false;
  addBond(s, BlockScene::at(0, 1), BlockScene::at(0, 2), cell, 3.0e10);
  s.bonds.forceOnFirst.back() = {0.0, -500.0};
  s.bonds.broken.back() = 1;
  RveAnalysis rve(s, scene.outline, BlockScene::kRadius);
  RveFields fields;
  rve.evaluate(s, &fields);
  const std::uint32_t p = BlockScene::at(0, 0);
  ASSERT_TRUE(fields.hasValue(p));
  EXPECT_EQ(fields.stressXx[p], 0.0);
  EXPECT_EQ(fields.stressYy[p], 0.0);
  EXPECT_EQ(fields.stressXy[p], 0.0);
}

TEST(RveFields, OpenBoundaryGetsNoValue) {
  // The block with four ring particles, (-1, 1), (0, 1), (1, 1) and (1, 0), moved far away: the
  // remaining boundary particles (angles -135 to 180 degrees) leave a gap of 225 degrees.
  BlockScene scene;
  System& s = scene.system;
  const int moved[4][2] = {{-1, 1}, {0, 1}, {1, 1}, {1, 0}};
  for (const auto& m : moved) {
    const std::uint32_t q = BlockScene::at(m[0], m[1]);
    s.position[q] = {m[0] * 0.5, 10.0 + m[1]};
    placeShape(s.shape[q], s.position[q], Rotation{}, &s.worldPolygon[q]);
  }
  RveAnalysis rve(s, scene.outline, BlockScene::kRadius);
  RveFields fields;
  rve.evaluate(s, &fields);
  const std::uint32_t p = BlockScene::at(0, 0);
  EXPECT_EQ(fields.status[p], static_cast<std::uint8_t>(RveStatus::OpenBoundary));
  EXPECT_TRUE(std::isnan(fields.stressYy[p]));
  EXPECT_TRUE(std::isnan(fields.strainXx[p]));
}

TEST(RveStrainRatio, RatioOfTheRegionsMeanStrains) {
  RveFields fields;
  fields.resize(3);
  fields.status = {0, 0, static_cast<std::uint8_t>(RveStatus::OutsideSpecimen)};
  fields.strainXx = {1.0e-4, 3.0e-4, 1.0};
  fields.strainYy = {-1.0e-3, -1.0e-3, 1.0};
  const std::vector<std::uint32_t> all{0, 1, 2};
  EXPECT_NEAR(rveStrainRatio(fields, all), 0.2, 1e-15);  // particle 2 has no value
  const std::vector<std::uint32_t> none{2};
  EXPECT_TRUE(std::isnan(rveStrainRatio(fields, none)));
}

TEST(RveRadius, DefaultIsFourParticleSizes) {
  SimulationParameters parameters;
  parameters.specimen.particleSize = 1.4e-3;
  EXPECT_DOUBLE_EQ(rveRadius(parameters), 5.6e-3);
  parameters.analysis.rveRadius = 7e-3;
  EXPECT_EQ(rveRadius(parameters), 7e-3);
}

}  // namespace
}  // namespace polycrack
