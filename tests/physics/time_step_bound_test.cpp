// The time step's bound on the highest frequency (sim/time_step.hpp, docs/model.md section 6)
// against the largest eigenvalue of the assembled system.
//
// The stiffness K is the tangent of the step's own force routine (computeForces) by central
// differences, over x, y and the rotation of every particle, on a lattice compressed by 1e-3
// (positions drawn towards the centre; the bonds shortened, every shared edge a contact with
// an overlap) and held in a box of four fixed bodies; M = diag(m, m, theta). The largest
// eigenvalue of M^-1 K is that of the symmetric M^-1/2 K_sym M^-1/2 (K_sym the symmetric part of
// the tangent), found by cyclic Jacobi rotations. The bound must lie above it and not more than
// 4x above it, on a regular lattice, a random one and one with slivers (a notched outline whose
// trim leaves pieces of 1e-3 of a particle; with their own masses, and mass-scaled), for
// Euler-Bernoulli and Timoshenko beams and bars.
// Then runs at the bound's limit (safety factor 1) stay stable, and a run 5 % past the true limit
// does not, so that the stability check can tell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kCompression = 1.0e-3;  // [-]

// Slivers: the particles' own masses; SliversScaled: the few lightest raised (run.mass_scaling).
enum class Lattice { Regular, Random, Slivers, SliversScaled };

SimulationParameters latticeParameters(Lattice lattice, BondModel model, BeamTheory theory) {
  SimulationParameters p;
  p.specimen.particleSize = 0.004;
  p.specimen.width = p.specimen.height = 0.024;
  if (lattice == Lattice::Regular) p.specimen.disorder = 1e-9;
  p.run.massScaling = lattice == Lattice::SliversScaled ? 0.5 : 0.0;
  if (lattice == Lattice::Slivers || lattice == Lattice::SliversScaled) {
    // seed 3 leaves a piece of 7e-4 of the median particle in a corner of the notch
    p.specimen.height = 0.02;
    p.specimen.seed = 3;
    p.specimen.outline = {{0, 0}, {0.024, 0}, {0.024, 0.02}, {0.0144, 0.02}, {0.0144, 0.012}, {0.0096, 0.012},
                          {0.0096, 0.02}, {0, 0.02}};
  }
  p.bonds.model = model;
  p.bonds.beamTheory = theory;
  p.bonds.maxStrain = p.bonds.maxRotation = 1.0;  // no breaks while the tangent is measured
  return p;
}

// The lattice, the bound (from the unloaded lattice, as a run takes it), then compressed in its
// box; velocities zero.
struct CompressedLattice {
  System system;
  double boundLimit = 0.0;  // stabilityLimit of the unloaded lattice [s]
};

CompressedLattice compressedLattice(const SimulationParameters& p, double compression = kCompression) {
  const Specimen specimen = generateSpecimen(p.specimen);
  CompressedLattice c{buildSystem(specimen, p), 0.0};
  System& s = c.system;
  Vec2 lo = specimen.outline[0], hi = lo;
  for (Vec2 v : specimen.outline) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  // four bodies along the bounding box, a wall's thickness outside it
  const Vec2 size = hi - lo, centre = 0.5 * (lo + hi);
  const double t = size.x;
  s.bodies.push_back(testing::wall(testing::rectangle({centre.x, lo.y - 0.5 * t}, 3.0 * t, t), 0.1));
  s.bodies.push_back(testing::wall(testing::rectangle({centre.x, hi.y + 0.5 * t}, 3.0 * t, t), 0.1));
  s.bodies.push_back(testing::wall(testing::rectangle({lo.x - 0.5 * t, centre.y}, t, 3.0 * t), 0.1));
  s.bodies.push_back(testing::wall(testing::rectangle({hi.x + 0.5 * t, centre.y}, t, 3.0 * t), 0.1));
  c.boundLimit = stabilityLimit(particleFrequencyBounds(s));
  // compression: the particles towards the centre (the outline by kCompression / 2 of the size),
  // the bodies inwards by kCompression of the size
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) s.position[i] = centre + (1.0 - compression) * (s.position[i] - centre);
  const Vec2 inwards[4] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}};
  for (int w = 0; w < 4; ++w) {
    for (int v = 0; v < s.bodies[w].polygon.count; ++v) s.bodies[w].polygon[v] += compression * size.x * inwards[w];
  }
  return c;
}

// Dense symmetric matrix, row-major.
struct Matrix {
  int n = 0;
  std::vector<double> a;
  explicit Matrix(int size) : n(size), a(static_cast<std::size_t>(size) * size, 0.0) {}
  double& operator()(int r, int c) { return a[static_cast<std::size_t>(r) * n + c]; }
  double operator()(int r, int c) const { return a[static_cast<std::size_t>(r) * n + c]; }
};

// Largest eigenvalue of a symmetric matrix by cyclic Jacobi rotations (Golub & Van Loan 2013,
// algorithm 8.5.3): sweeps until the off-diagonal mass is below 1e-24 of the total.
double largestEigenvalue(Matrix a) {
  const int n = a.n;
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0, total = 0.0;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        total += a(r, c) * a(r, c);
        if (r != c) off += a(r, c) * a(r, c);
      }
    }
    if (off <= 1e-24 * total) break;
    for (int p = 0; p < n - 1; ++p) {
      for (int q = p + 1; q < n; ++q) {
        if (a(p, q) == 0.0) continue;
        // the rotation that zeroes a(p, q): tan t = sign(theta) / (|theta| + sqrt(theta^2 + 1))
        const double theta = (a(q, q) - a(p, p)) / (2.0 * a(p, q));
        const double tangent = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double cosine = 1.0 / std::sqrt(tangent * tangent + 1.0), sine = tangent * cosine;
        for (int k = 0; k < n; ++k) {  // columns p, q
          const double akp = a(k, p), akq = a(k, q);
          a(k, p) = cosine * akp - sine * akq;
          a(k, q) = sine * akp + cosine * akq;
        }
        for (int k = 0; k < n; ++k) {  // rows p, q
          const double apk = a(p, k), aqk = a(q, k);
          a(p, k) = cosine * apk - sine * aqk;
          a(q, k) = sine * apk + cosine * aqk;
        }
      }
    }
  }
  double largest = -INFINITY;
  for (int r = 0; r < n; ++r) largest = std::max(largest, a(r, r));
  return largest;
}

// Generalised force on the degrees of freedom (F_x, F_y, tau per particle) after computeForces.
std::vector<double> generalisedForces(System& s) {
  computeForces(s);
  std::vector<double> f;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    f.push_back(s.force[i].x);
    f.push_back(s.force[i].y);
    f.push_back(s.torque[i]);
  }
  return f;
}

// omega_max^2 = lambda_max(M^-1 K): K = -dF/dq by central differences (steps 1e-4 of the
// overlap depth in translation, the same arc at the radius of gyration in rotation), made
// symmetric, scaled by M^-1/2 on both sides.
double largestSquaredFrequency(System s) {
  const std::uint32_t n = s.particleCount();
  std::vector<double> mass;
  for (std::uint32_t i = 0; i < n; ++i) {
    mass.push_back(s.mass[i]);
    mass.push_back(s.mass[i]);
    mass.push_back(1.0 / s.inverseInertia[i]);
  }
  Matrix k(static_cast<int>(3 * n));
  for (std::uint32_t i = 0; i < n; ++i) {
    const double rho = std::sqrt(1.0 / (s.mass[i] * s.inverseInertia[i]));
    const double h = 1e-4 * kCompression * s.equivalentRadius[i];
    for (int d = 0; d < 3; ++d) {
      const double step = d == 2 ? h / rho : h;
      auto shift = [&](double by) {
        if (d == 0) s.position[i].x += by;
        if (d == 1) s.position[i].y += by;
        if (d == 2) s.angle[i] += by;
      };
      shift(step);
      const std::vector<double> plus = generalisedForces(s);
      shift(-2.0 * step);
      const std::vector<double> minus = generalisedForces(s);
      shift(step);
      const int column = static_cast<int>(3 * i) + d;
      for (int r = 0; r < k.n; ++r) k(r, column) = -(plus[static_cast<std::size_t>(r)] - minus[static_cast<std::size_t>(r)]) / (2.0 * step);
    }
  }
  Matrix scaled(k.n);
  for (int r = 0; r < k.n; ++r) {
    for (int c = 0; c < k.n; ++c) {
      scaled(r, c) = 0.5 * (k(r, c) + k(c, r)) / std::sqrt(mass[static_cast<std::size_t>(r)] * mass[static_cast<std::size_t>(c)]);
    }
  }
  return largestEigenvalue(scaled);
}

struct Case {
  const char* name;
  Lattice lattice;
  BondModel model;
  BeamTheory theory;
};

class TimeStepBound : public ::testing::TestWithParam<Case> {};

TEST_P(TimeStepBound, LiesAboveTheLargestEigenvalueAndWithinFourTimesIt) {
  const Case c = GetParam();
  SimulationParameters p = latticeParameters(c.lattice, c.model, c.theory);
  p.material.normalDamping = p.material.tangentialDamping = p.bonds.damping = 0.0;  // K alone
  const CompressedLattice lattice = compressedLattice(p);
  const double omegaSquared = largestSquaredFrequency(lattice.system);
  // the undamped bound's limit is 2 / omega_b, so omega_b^2 = 4 / limit^2
  const double boundSquared = 4.0 / (lattice.boundLimit * lattice.boundLimit);
  std::printf("%s: %u particles, omega_max^2 %.4g 1/s^2, bound %.4g (%.2fx)\n", c.name, lattice.system.particleCount(),
              omegaSquared, boundSquared, boundSquared / omegaSquared);
  EXPECT_GE(boundSquared, omegaSquared);
  EXPECT_LE(boundSquared, 4.0 * omegaSquared);
}

INSTANTIATE_TEST_SUITE_P(
    Lattices, TimeStepBound,
    ::testing::Values(Case{"RegularEulerBernoulli", Lattice::Regular, BondModel::Beam, BeamTheory::EulerBernoulli},
                      Case{"RegularTimoshenko", Lattice::Regular, BondModel::Beam, BeamTheory::Timoshenko},
                      Case{"RegularBars", Lattice::Regular, BondModel::Bar, BeamTheory::EulerBernoulli},
                      Case{"RandomEulerBernoulli", Lattice::Random, BondModel::Beam, BeamTheory::EulerBernoulli},
                      Case{"RandomTimoshenko", Lattice::Random, BondModel::Beam, BeamTheory::Timoshenko},
                      Case{"RandomBars", Lattice::Random, BondModel::Bar, BeamTheory::EulerBernoulli},
                      Case{"SliversEulerBernoulli", Lattice::Slivers, BondModel::Beam, BeamTheory::EulerBernoulli},
                      Case{"SliversTimoshenko", Lattice::Slivers, BondModel::Beam, BeamTheory::Timoshenko},
                      Case{"SliversScaledTimoshenko", Lattice::SliversScaled, BondModel::Beam, BeamTheory::Timoshenko}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// Largest kinetic energy over `steps` steps after the first `warmUp`, relative to the largest
// over the warm-up: about 1 or below for a stable run. An unstable one is stopped once the ratio
// passes 1e6 (the particles would fly apart), and gives at least that.
double kineticEnergyGrowth(System& s, int warmUp, int steps) {
  computeForces(s);
  double early = 0.0, late = 0.0;
  for (int n = 0; n < warmUp + steps; ++n) {
    step(s);
    const double e = kineticEnergy(s);
    if (!std::isfinite(e)) return INFINITY;
    if (n < warmUp) {
      early = std::max(early, e);
    } else {
      late = std::max(late, e);
      if (late > 1e6 * early) break;
    }
  }
  return late / early;
}

// Random velocities up to `speed` [m/s] and spins to match.
void shake(System& s, std::uint64_t seed, double speed) {
  Rng rng(seed);
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    s.velocity[i] = speed * Vec2{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    s.angularVelocity[i] = speed * rng.uniform(-1.0, 1.0) / s.equivalentRadius[i];
  }
}

TEST_P(TimeStepBound, RunsAtTheBoundsLimitStayStable) {
  // 20,000 steps at dt = the bound's limit (safety factor 1) of the shaken lattice:
  //   - the compressed lattice in its box with the default damping: its kinetic energy must not
  //     grow (it decays);
  //   - undamped with the contacts off, the lattice of bonds alone: the co-rotational element is
  //     the gradient of 1/2 k_a (L - L0)^2 + 1/2 th^T C th (its shear pair has the current lever
  //     arm), so Verlet keeps its energy and the kinetic energy stays bounded; 1.05 times its
  //     true limit 2 / omega_max must blow up. (Undamped with contacts the kinetic energy grows
  //     at any step, a quarter of the limit included: the overlap law with its force at the
  //     contact line's midpoint is not conservative, and nothing here takes energy out.)
  const Case c = GetParam();
  {
    CompressedLattice lattice = compressedLattice(latticeParameters(c.lattice, c.model, c.theory));
    lattice.system.timeStep = lattice.boundLimit;
    shake(lattice.system, 7, 1.0);
    EXPECT_LT(kineticEnergyGrowth(lattice.system, 1000, 20000), 1.0) << "damped, with contacts";
  }
  SimulationParameters p = latticeParameters(c.lattice, c.model, c.theory);
  p.material.normalDamping = p.material.tangentialDamping = p.bonds.damping = 0.0;
  p.material.contactStiffness = 0.0;
  for (const double factor : {1.0, 1.05}) {
    CompressedLattice lattice = compressedLattice(p, 0.0);  // unloaded: bonds alone have no overlaps to keep
    System& s = lattice.system;
    const double trueLimit = 2.0 / std::sqrt(largestSquaredFrequency(s));
    ASSERT_LE(lattice.boundLimit, trueLimit);
    s.timeStep = factor == 1.0 ? lattice.boundLimit : factor * trueLimit;
    if (factor == 1.0) {
      // strains of about 1e-7: small also in a mechanism (the square lattice of bars shears
      // freely), where large motion would add the bars' geometric stiffness N / L
      shake(s, 7, 1.0e-3);
      EXPECT_LT(kineticEnergyGrowth(s, 1000, 20000), 2.0) << "undamped bonds at the bound's limit";
      EXPECT_EQ(s.bonds.brokenCount(), 0u);
    } else {
      shake(s, 7, 1.0e-6);  // small enough to grow a millionfold before the bonds break
      EXPECT_GT(kineticEnergyGrowth(s, 1, 5000), 1e6) << "undamped bonds past the true limit must blow up";
    }
  }
}

TEST(DampedVerletLimit, IsTheStepsOwnLimitForAnOscillatorWithDamping) {
  // Two squares joined by a bar with axial damping (contacts off): the elongation x obeys
  // m_red x'' = -k x - m_red c x', omega^2 = k / m_red, gamma = c. The step evaluates the damper
  // from the half-step velocity, for which dampedVerletLimit is the exact limit: 1 % below it the
  // elongation stays bounded, 1 % above it it grows, for zeta = 0, 0.5 and 2.
  for (const double zeta : {0.0, 0.5, 2.0}) {
    for (const double factor : {0.99, 1.01}) {
      System s;
      s.thickness = 0.1;
      s.contactLaw = {0.0, 0.1, 0.0, 0.0, 0.0};
      s.bondLaw.model = BondModel::Bar;
      s.bondLaw.maxStrain = 1.0;
      addParticle(s, testing::rectangle({0.0, 0.0}, 0.01, 0.01), 2400.0);
      addParticle(s, testing::rectangle({0.0105, 0.0}, 0.01, 0.01), 2400.0);  // apart: no contact
      addBond(s, 0, 1, 0.01, 3.0e10);
      const double omega = std::sqrt(s.bonds.axialStiffness[0] / s.bonds.reducedMass[0]);
      s.bondLaw.damping = 2.0 * zeta * omega;
      const double limit = dampedVerletLimit(omega * omega, s.bondLaw.damping);
      EXPECT_NEAR(limit * omega, 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta), 1e-12);
      s.timeStep = factor * limit;
      s.position[1].x += 1e-6;  // elongation 1e-6 m
      computeForces(s);
      double largest = 0.0;
      for (int n = 0; n < 5000; ++n) {
        step(s);
        largest = std::max(largest, std::abs(length(s.position[1] - s.position[0]) - s.bonds.restLength[0]));
      }
      if (factor < 1.0) {
        EXPECT_LE(largest, 1.0e-6 * 1.0001) << "zeta " << zeta;
      } else {
        EXPECT_GT(largest, 1.0e-3) << "zeta " << zeta;
      }
    }
  }
}

}  // namespace
}  // namespace polycrack
