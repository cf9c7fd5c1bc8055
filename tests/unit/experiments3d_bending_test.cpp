// The 3D bending prism's notch and rig (specimen3d/notch3d, experiments3d/bending3d) on the
// examples' prism, 10 x 2.5 x 2.5 cm of 5 mm cells, a 5 mm deep and 5 mm wide notch:
//  - the notch: no kept cell's centroid lies in the slot, the removed cells are exactly the
//    unnotched box's cells whose centroid lies in it (the kept ones bit for bit), no bond crosses
//    the mid-span plane below the tip, and the ligament is intact: every bond of the unnotched box
//    between two cells outside the slot that crosses it above the tip is kept with its face, and their area
//    vectors' x components sum to b h over the whole plane (the divergence theorem on the left cells' union:
//    exact to rounding) and to b (h - a0) within one row of cells (b a) above the tip;
//  - the welded complex: a face towards a removed cell is free (the notch's face), every other
//    shared face has its twin in the neighbour;
//  - the rig: the supports' top faces on the bottom face at L/2 -+ S/2, the nose's bottom face on
//    the top face at L/2, each a wide and as long as the prism, the nose alone moving;
//  - the crack mouth gauge: its groups lie within a of the notch's lower corners outside the slot;
//    the knife edges' points at mid-width; a rigid rotation of the whole prism opens nothing (1e-12 m), a
//    rigid shift of the right half by dx along x opens it by dx (1e-12 m);
//  - the prism of a base config (bendingPrism3DParameters, a calibration's entry): a valid config
//    (its TOML read back), the plane calibration beam's proportions, the test built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "polycrack/config/config.hpp"
#include "polycrack/experiments3d/bending3d.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/specimen3d/notch3d.hpp"
#include "support/bonded_specimen3d.hpp"

namespace polycrack {
namespace {

constexpr double kLength = 0.1, kDepth = 0.025, kWidth = 0.025, kParticle = 0.005, kNotch = 0.005;  // [m]

SimulationParameters prismParameters(double notchDepth) {
  SimulationParameters p;
  p.test.kind = TestKind::Bending;
  p.specimen = testing::boxSpecimen3D(kLength, kDepth, kWidth, kParticle, 1);
  p.specimen.notchDepth = notchDepth;
  p.specimen.notchWidth = kNotch;
  p.loading.span = 0.08;
  p.loading.velocity = 0.25;
  return p;
}

using FaceKey = std::tuple<double, double, double, double>;  // face centroid and area
FaceKey faceKey(const FaceBonds& b, std::size_t k) {
  return {b.centroid[k].x, b.centroid[k].y, b.centroid[k].z, b.area[k]};
}

TEST(experiments3dBending, TheNotchCutsTheSlotAndTheSeamAndKeepsTheLigament) {
  const Specimen3D box = generateSpecimen3D(prismParameters(0.0).specimen);
  const Specimen3D notched = generateSpecimen3D(prismParameters(kNotch).specimen);
  const Notch3D notch = notch3D(prismParameters(kNotch).specimen);
  ASSERT_EQ(notch.midSpan, 0.5 * kLength);
  ASSERT_EQ(notch.halfWidth, 0.5 * kNotch);
  ASSERT_EQ(notch.tip, kNotch);
  // the slot: the removed cells are the box's cells whose centroid lies in it
  std::size_t inSlot = 0, kept = 0;
  double removedVolume = 0.0, keptVolume = 0.0;
  for (std::size_t c = 0; c < box.centroid.size(); ++c) {
    if (notch.inSlot(box.centroid[c])) {
      ++inSlot, removedVolume += box.volume[c];
      continue;
    }
    ASSERT_LT(kept, notched.centroid.size());
    EXPECT_TRUE(box.centroid[c].x == notched.centroid[kept].x &&
                box.centroid[c].y == notched.centroid[kept].y &&
                box.centroid[c].z == notched.centroid[kept].z)
        << "cell " << c << " is kept bit for bit";
    keptVolume += notched.volume[kept];
    ++kept;
  }
  EXPECT_GT(inSlot, 0u);
  EXPECT_EQ(kept, notched.centroid.size());
  EXPECT_EQ(notched.cellCount(), static_cast<int>(kept));
  EXPECT_NEAR((keptVolume + removedVolume) / (kLength * kDepth * kWidth), 1.0, 1e-12);
  for (const Vec3& c : notched.centroid) EXPECT_FALSE(notch.inSlot(c));
  // the complex: free faces towards the slot, twins elsewhere
  const CellComplex& cells = notched.cells;
  std::size_t notchFaces = 0;
  for (int c = 0; c < cells.cellCount(); ++c) {
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)];
         f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const int j = cells.faceNeighbour[static_cast<std::size_t>(f)],
                twin = cells.faceTwin[static_cast<std::size_t>(f)];
      if (j == -1 - kNotchOutlineFace) ++notchFaces;
      if (j < 0) {
        EXPECT_EQ(twin, -1);
        continue;
      }
      ASSERT_GE(twin, 0);
      EXPECT_EQ(cells.faceNeighbour[static_cast<std::size_t>(twin)], c);
      EXPECT_EQ(cells.faceTwin[static_cast<std::size_t>(twin)], f);
      EXPECT_EQ(cells.faceCornerCount(f), cells.faceCornerCount(twin));
    }
  }
  EXPECT_GT(notchFaces, 0u);
  // the seam: no bond crosses x = L/2 below the tip; the box has such bonds
  const auto crossingHeight = [](Vec3 a, Vec3 b, double x, double* y) {
    if (!((a.x - x) * (b.x - x) < 0.0)) return false;
    *y = a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
    return true;
  };
  std::map<FaceKey, double> ligament;  // the box's bonds across the plane above the tip: signed A n_x
  double wholePlane = 0.0, boxBelowTip = 0.0;
  for (std::size_t k = 0; k < box.bonds.size(); ++k) {
    const Vec3 a = box.centroid[static_cast<std::size_t>(box.bonds.cellA[k])];
    const Vec3 b = box.centroid[static_cast<std::size_t>(box.bonds.cellB[k])];
    // the faces between the cells left and right of the plane, oriented from left to right
    const double sign = a.x < notch.midSpan ? 1.0 : -1.0;
    if ((a.x < notch.midSpan) != (b.x < notch.midSpan))
      wholePlane += sign * box.bonds.area[k] * box.bonds.normal[k].x;
    double y = 0.0;
    if (!crossingHeight(a, b, notch.midSpan, &y)) continue;
    if (y < kNotch)
      ++boxBelowTip;
    else if (!notch.inSlot(a) && !notch.inSlot(b))
      ligament[faceKey(box.bonds, k)] = sign * box.bonds.area[k] * box.bonds.normal[k].x;
  }
  EXPECT_NEAR(wholePlane / (kWidth * kDepth), 1.0, 1e-12) << "the plane's section, b h";
  EXPECT_GT(boxBelowTip, 0.0);
  std::size_t ligamentKept = 0;
  double ligamentSection = 0.0;
  for (std::size_t k = 0; k < notched.bonds.size(); ++k) {
    const Vec3 a = notched.centroid[static_cast<std::size_t>(notched.bonds.cellA[k])];
    const Vec3 b = notched.centroid[static_cast<std::size_t>(notched.bonds.cellB[k])];
    double y = 0.0;
    if (!crossingHeight(a, b, notch.midSpan, &y)) continue;
    EXPECT_GE(y, kNotch) << "bond " << k << " crosses the notch";
    const auto it = ligament.find(faceKey(notched.bonds, k));
    ASSERT_NE(it, ligament.end()) << "bond " << k << " is a face of the box";
    ++ligamentKept;
    ligamentSection += it->second;
  }
  EXPECT_EQ(ligamentKept, ligament.size()) << "every bond of the ligament kept";
  EXPECT_NEAR(ligamentSection, kWidth * (kDepth - kNotch), kWidth * kParticle) << "b (h - a0) within b a";
}

TEST(experiments3dBending, TheStripsTouchTheBeamAtTheSpanAndTheMidSpan) {
  const SimulationParameters p = prismParameters(kNotch);
  const Specimen3D s = generateSpecimen3D(p.specimen);
  const std::vector<RigBody3DSpec> rig = rigBodies3D(p, s);
  ASSERT_EQ(rig.size(), 3u);
  EXPECT_EQ(rig[kLeftSupport3D].name, "left_support");
  EXPECT_EQ(rig[kNose3D].name, "loading_nose");
  EXPECT_EQ(rig[kRightSupport3D].name, "right_support");
  const double centre[] = {0.5 * kLength - 0.04, 0.5 * kLength, 0.5 * kLength + 0.04};
  for (std::size_t b = 0; b < 3; ++b) {
    const RigBody3DSpec& strip = rig[b];
    const Vec3 lo = strip.position + strip.lo, hi = strip.position + strip.hi;
    EXPECT_NEAR(0.5 * (lo.x + hi.x), centre[b], 1e-15) << strip.name;
    EXPECT_NEAR(hi.x - lo.x, kParticle, 1e-15) << strip.name;
    EXPECT_EQ(lo.z, 0.0);
    EXPECT_EQ(hi.z, kWidth);
    if (b == kNose3D) {
      EXPECT_EQ(lo.y, kDepth) << "on the top face";
      EXPECT_EQ(strip.velocity.y, -0.25);
      EXPECT_EQ(strip.axis.y, -1.0);
    } else {
      EXPECT_EQ(hi.y, 0.0) << "under the bottom face";
      EXPECT_EQ(strip.velocity.y, 0.0);
      EXPECT_EQ(strip.axis.y, 1.0);
    }
  }
}

TEST(experiments3dBending, TheCrackMouthGaugeReadsTheDistanceOfItsKnifeEdges) {
  const SimulationParameters p = prismParameters(kNotch);
  const Specimen3D s = generateSpecimen3D(p.specimen);
  System3D system = buildSystem3D(s, system3DParameters(p), rigBodies3D(p, s));
  const CrackMouthGauge3D gauge = crackMouthGauge3D(p, s, system);
  const double edges[] = {0.5 * (kLength - kNotch), 0.5 * (kLength + kNotch)};
  for (int side = 0; side < 2; ++side) {
    ASSERT_FALSE(gauge.particles[side].empty());
    for (std::uint32_t i : gauge.particles[side]) {
      const Vec3 c = s.centroid[i];
      EXPECT_LT(std::abs(c.x - edges[side]), kParticle);
      EXPECT_TRUE(side == 0 ? c.x <= edges[side] : c.x >= edges[side]) << "outside the slot";
      EXPECT_LT(c.y, kParticle);
    }
    const Vec3 point = crackMouthPoint3D(system, gauge, side);
    EXPECT_NEAR(point.x, edges[side], 1e-15);
    EXPECT_NEAR(point.y, 0.0, 1e-15);
    EXPECT_NEAR(point.z, 0.5 * kWidth, 1e-15);
  }
  EXPECT_NEAR(gauge.initialLength, kNotch, 1e-15);
  EXPECT_EQ(crackMouthOpening3D(system, gauge), 0.0);
  // a rigid rotation of every particle by 0.1 rad about an axis through the prism's centre
  const Quaternion turn = quaternionFromAxisAngle(normalized(Vec3{0.3, -0.5, 0.8}), 0.1);
  const Vec3 centre{0.5 * kLength, 0.5 * kDepth, 0.5 * kWidth};
  System3D turned = system;
  for (std::size_t i = 0; i < turned.particleCount(); ++i) {
    turned.state.position[i] = centre + rotate(turn, system.state.position[i] - centre);
    turned.state.orientation[i] = turn * system.state.orientation[i];
  }
  EXPECT_NEAR(crackMouthOpening3D(turned, gauge), 0.0, 1e-12);
  // the right half shifted by dx along x
  const double dx = 3e-5;
  System3D opened = system;
  for (std::size_t i = 0; i < opened.particleCount(); ++i) {
    if (opened.state.position[i].x > 0.5 * kLength) opened.state.position[i].x += dx;
  }
  EXPECT_NEAR(crackMouthOpening3D(opened, gauge), dx, 1e-12);
}

TEST(experiments3dBending, ThePrismOfABaseConfigIsAValidConfig) {
  const SimulationParameters base = parseConfig(
      "[specimen]\ndimensions = 3\nwidth = 0.04\nheight = 0.04\ndepth = 0.04\nparticle_size = 0.004\nseed = "
      "3\n"
      "[material]\nfriction = 0.4\n",
      "base3d.toml", {});
  BendingPrism3D prism;
  prism.velocity = 0.2;
  const SimulationParameters p = bendingPrism3DParameters(base, prism);
  const SimulationParameters q = parseConfig(parametersToToml(p), "prism3d.toml", {});
  EXPECT_EQ(q.test.kind, TestKind::Bending);
  EXPECT_EQ(q.specimen.dimensions, 3);
  const double h = 5.0 * 0.004;
  EXPECT_NEAR(q.specimen.height, h, 1e-15);
  EXPECT_NEAR(q.specimen.width, 4.0 * h, 1e-15);
  EXPECT_NEAR(q.specimen.depth, h, 1e-15);
  EXPECT_NEAR(q.specimen.notchDepth, 0.2 * h, 1e-15);
  EXPECT_EQ(q.specimen.notchWidth, 0.004);
  EXPECT_NEAR(q.loading.span, 3.2 * h, 1e-15);
  EXPECT_EQ(q.loading.velocity, 0.2);
  EXPECT_NEAR(q.run.maxDisplacement, 0.05 * h, 1e-15);
  EXPECT_EQ(q.run.endLoadFraction, 0.05);
  EXPECT_EQ(q.material.friction, 0.4) << "the base's material kept";
  EXPECT_EQ(q.specimen.seed, 3u);
  EXPECT_EQ(q.material.normalDamping, base.material.normalDamping) << "the 3D dampers";
  const Specimen3D s = generateSpecimen3D(q.specimen);
  const Compression3DTest test(q, s);
  EXPECT_STREQ(test.kind(), "bending");
  EXPECT_NEAR(test.ligament(), 0.8 * h, 1e-15);
  EXPECT_NEAR(test.beamWidth(), h, 1e-15);
  EXPECT_NEAR(test.span(), 3.2 * h, 1e-15);
}

}  // namespace
}  // namespace polycrack
