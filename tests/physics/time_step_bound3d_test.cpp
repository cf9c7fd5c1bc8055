// The 3D time step's Gershgorin bound (force3d/stiffness_rows3d) against the largest eigenvalue of
// M^-1/2 K M^-1/2 of small assembled specimens (generateSpecimen3D), K the tangent of the laws' own
// forces by central differences, Eigen's SelfAdjointEigenSolver the oracle: the bound must lie at
// or above the eigenvalue and within a stated factor of it.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "polycrack/force3d/stiffness_rows3d.hpp"
#include "polycrack/geometry3d/face_section.hpp"
#include "support/bonded_specimen3d.hpp"

namespace polycrack {
namespace {

using testing::BondedSpecimen3D;

constexpr double kDensity = 2400.0;

BondMaterial3D material() {
  BondMaterial3D m;
  m.modulus = 30e9;
  m.shearRatio = 0.25;
  m.rotationRatio = 1.0;
  m.poissonRatio = 0.2;
  m.shearFactor = 5.0 / 6.0;
  return m;
}

// The compressed lattice's contacts, as the plane bound counts them: every face of a cell pressed
// over its whole area against the neighbour across it, k_n = k A_f / l at the face's centroid
// (l = r_i + r_j, equivalent-sphere radii), and an outline face against a rig body (l = 2 r_i);
// a tangential spring k_t = k_n / 2 beside it.
std::vector<ContactSite3D> pressedFaces(const Specimen3D& s, double k) {
  std::vector<ContactSite3D> sites;
  const CellComplex& c = s.cells;
  std::vector<Vec3> loop;
  for (int cell = 0; cell < c.cellCount(); ++cell) {
    const double ri = std::cbrt(3.0 * s.volume[static_cast<std::size_t>(cell)] / (4.0 * M_PI));
    for (int f = c.cellFaceBegin[static_cast<std::size_t>(cell)];
         f < c.cellFaceBegin[static_cast<std::size_t>(cell) + 1]; ++f) {
      const int other = c.faceNeighbour[static_cast<std::size_t>(f)];
      if (other >= 0 && other < cell) continue;  // each shared face once
      loop.clear();
      for (int k = 0; k < c.faceCornerCount(f); ++k) loop.push_back(c.corner(f, k));
      const FaceSection section = faceSection(loop.data(), static_cast<int>(loop.size()));
      ContactSite3D site;
      site.i = static_cast<std::uint32_t>(cell);
      site.point = section.centroid;
      site.normal = section.normal;
      double l = 2.0 * ri;
      if (other >= 0) {
        site.j = static_cast<std::uint32_t>(other);
        l = ri + std::cbrt(3.0 * s.volume[static_cast<std::size_t>(other)] / (4.0 * M_PI));
      }
      site.normalStiffness = k * section.area / l;
      site.tangentialStiffness = 0.5 * site.normalStiffness;
      sites.push_back(site);
    }
  }
  return sites;
}

// The generalised forces (world force; torque on the principal axes) of every particle: the
// bonds by evaluateBond3D and the contact sites as linear springs at their points, the gap
// of the two material points g = (x_j + R_j s_j) - (x_i + R_i s_i) resisted by k_n along n and
// k_t across.
std::vector<double> generalisedForces(const BondedSpecimen3D& b, const std::vector<ContactSite3D>& sites,
                                      const std::vector<Vec3>& restPosition,
                                      const std::vector<Quaternion>& restOrientation) {
  std::vector<Vec3> force(b.size()), torque(b.size());
  for (std::size_t k = 0; k < b.bonds.size(); ++k) {
    const std::size_t i = b.first[k], j = b.second[k];
    BondForces3D f;
    BondDeformation3D g;
    evaluateBond3D(b.bonds[k], 0.0, b.end(i), b.end(j), &f, &g);
    force[i] -= f.forceOnJ;
    force[j] += f.forceOnJ;
    torque[i] += f.torqueOnI;
    torque[j] += f.torqueOnJ;
  }
  for (const ContactSite3D& s : sites) {
    auto material = [&](std::uint32_t p) {  // the site's material point of body p now, and its lever
      if (p == kRigBody) return std::pair<Vec3, Vec3>{s.point, {}};
      const Vec3 lever = rotate(b.orientation[p] * conjugate(restOrientation[p]), s.point - restPosition[p]);
      return std::pair<Vec3, Vec3>{b.position[p] + lever, lever};
    };
    const auto [pi, li] = material(s.i);
    const auto [pj, lj] = material(s.j);
    const Vec3 gap = pj - pi;
    const double gn = dot(gap, s.normal);
    const Vec3 onJ = -(s.normalStiffness * gn) * s.normal - s.tangentialStiffness * (gap - gn * s.normal);
    force[s.i] -= onJ;
    torque[s.i] += cross(li, -onJ);
    if (s.j != kRigBody) {
      force[s.j] += onJ;
      torque[s.j] += cross(lj, onJ);
    }
  }
  std::vector<double> out(6 * b.size());
  for (std::size_t p = 0; p < b.size(); ++p) {
    const Vec3 tb = rotateInverse(b.orientation[p], torque[p]);
    const double v[6] = {force[p].x, force[p].y, force[p].z, tb.x, tb.y, tb.z};
    for (int r = 0; r < 6; ++r) out[6 * p + static_cast<std::size_t>(r)] = v[r];
  }
  return out;
}

struct Comparison {
  double bound = 0.0, eigenvalue = 0.0;
};

// K~ = M^-1/2 K M^-1/2 by central differences in the scaled coordinates (translation sqrt(m) u
// along the world axes, rotation sqrt(I_k) phi about the principal axes), its largest eigenvalue,
// and the bound's largest row.
Comparison compare(const Specimen3D& s, BondLaw3DKind kind, bool contacts) {
  BondedSpecimen3D b = testing::bondedSpecimen3D(s, kDensity, kind, material());
  const std::vector<ContactSite3D> sites = contacts ? pressedFaces(s, 4.4e9) : std::vector<ContactSite3D>{};
  const std::vector<Vec3> restPosition = b.position;
  const std::vector<Quaternion> restOrientation = b.orientation;
  const RigidInertia3D inertia{b.position.data(), b.orientation.data(), b.inverseMass.data(),
                               b.inversePrincipalInertia.data()};
  FrequencyRows3D rows(b.size());
  for (std::size_t k = 0; k < b.bonds.size(); ++k)
    addBondRows3D(b.bonds[k], 0.0, b.first[k], b.second[k], inertia, &rows);
  for (const ContactSite3D& site : sites) addContactRows3D(site, inertia, &rows);
  Comparison out;
  for (const FrequencyBound3D& f : frequencyBounds3D(rows)) out.bound = std::max(out.bound, f.omegaSquared);

  const std::size_t n = 6 * b.size();
  Eigen::MatrixXd k(n, n);
  const double a = s.particleSize;
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t p = c / 6;
    const int d = static_cast<int>(c % 6);
    // a step of 1e-7 a (translation) or 1e-7 rad, in the scaled coordinate
    const double physical = d < 3 ? 1e-7 * a : 1e-7;
    const double scale =
        d < 3 ? std::sqrt(b.mass[p]) : 1.0 / std::sqrt((&b.inversePrincipalInertia[p].x)[d - 3]);
    std::vector<double> f[2];
    for (int side = 0; side < 2; ++side) {
      BondedSpecimen3D moved = b;
      const double h = (side == 0 ? 1.0 : -1.0) * physical;
      if (d < 3) {
        (&moved.position[p].x)[d] += h;
      } else {
        Vec3 axis{};
        (&axis.x)[d - 3] = 1.0;
        const Quaternion turn = quaternionFromAxisAngle(rotate(b.orientation[p], axis), h);
        moved.orientation[p] = turn * b.orientation[p];
      }
      f[side] = generalisedForces(moved, sites, restPosition, restOrientation);
    }
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t pr = r / 6;
      const int dr = static_cast<int>(r % 6);
      const double scaleR =
          dr < 3 ? std::sqrt(b.mass[pr]) : 1.0 / std::sqrt((&b.inversePrincipalInertia[pr].x)[dr - 3]);
      k(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          -(f[0][r] - f[1][r]) / (2.0 * physical) / (scale * scaleR);
    }
  }
  const double asymmetry = (k - k.transpose()).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
  EXPECT_LT(asymmetry, 1e-5);
  const Eigen::MatrixXd symmetric = 0.5 * (k + k.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric, Eigen::EigenvaluesOnly);
  out.eigenvalue = solver.eigenvalues().maxCoeff();
  EXPECT_GT(solver.eigenvalues().minCoeff(), -1e-6 * out.eigenvalue);  // stable at rest
  return out;
}

// Bonds alone (both kinds) and bonds with the pressed faces' contacts, on two specimens:
// 1 <= bound / lambda_max <= 3 (measured 1.95-2.28, printed; docs/model.md section 12).
TEST(TimeStepBound3D, BoundsTheLargestEigenvalue) {
  const Specimen3D small = generateSpecimen3D(testing::boxSpecimen3D(0.015, 0.015, 0.015, 0.005, 1));
  const Specimen3D larger = generateSpecimen3D(testing::boxSpecimen3D(0.02, 0.015, 0.02, 0.005, 2));
  for (const Specimen3D* s : {&small, &larger}) {
    for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
      for (bool contacts : {false, true}) {
        const Comparison c = compare(*s, kind, contacts);
        const double ratio = c.bound / c.eigenvalue;
        std::printf("%d cells, %zu bonds, %s%s: lambda_max %.4g 1/s^2, bound %.4g, ratio %.3f\n",
                    s->cellCount(), s->bonds.size(), std::string(bondLaw3DKindName(kind)).c_str(),
                    contacts ? " + contacts" : "", c.eigenvalue, c.bound, ratio);
        EXPECT_GE(ratio, 1.0 - 1e-6);  // the central differences' error, 1e-7 of a step
        EXPECT_LE(ratio, 3.0);
      }
    }
  }
}

// A row's limit with damping: 2 / (gamma / 2 + sqrt(omega^2 + gamma^2 / 4)), 2 / omega undamped,
// 2 / gamma for a pure damper (sim/time_step.hpp's derivation).
TEST(TimeStepBound3D, DampedLimit) {
  EXPECT_DOUBLE_EQ(dampedVerletLimit3D(4.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(dampedVerletLimit3D(0.0, 4.0), 0.5);
  EXPECT_DOUBLE_EQ(dampedVerletLimit3D(16.0, 6.0), 2.0 / (3.0 + 5.0));
  EXPECT_TRUE(std::isinf(dampedVerletLimit3D(0.0, 0.0)));
}

}  // namespace
}  // namespace polycrack
