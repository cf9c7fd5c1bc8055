#pragma once
// The cohesive bond lattice, docs/model.md section 3: bars (axial only) or beams (Timoshenko or
// Euler-Bernoulli frame elements) between the centroids of particles that share a tessellation
// edge. A bond breaks for the rest of the run at its break rule and is flagged, never erased.
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/bond_failure_parameters.hpp"
#include "polycrack/model/parameters.hpp"

namespace polycrack {

// The break rule and damping the step applies (sim/system_builder copies them from the
// parameters). Its defaults are the config's defaults, taken from BondParameters so that they
// stand in one place.
struct BondLaw {
  BondModel model = BondParameters{}.model;
  double maxStrain = BondParameters{}.maxStrain;      // eps_max [-]
  double maxRotation = BondParameters{}.maxRotation;  // th_max [rad] (beams)
  double damping = BondParameters{}.damping;          // axial damping rate c [1/s]: F_d = m_red c dL/dt
  BeamTheory beamTheory = BondParameters{}.beamTheory;  // beams: Timoshenko or Euler-Bernoulli
  BondFailure failure = BondParameters{}.failure;  // beams: the paper's rule or the failure surface
  BondFailureConstants surface{};     // the surface's constants (force/bond_failure_surface
                                      // bondFailureConstants), set where failure = Surface
};

// Flat arrays, one entry per bond (docs/style.md). Index k is stable for the whole run.
struct BondArrays {
  std::vector<std::uint32_t> first;        // particle i
  std::vector<std::uint32_t> second;       // particle j (i < j)
  std::vector<double> restLength;          // L0 = initial centroid distance [m]
  std::vector<double> sharedEdgeLength;    // h [m]
  std::vector<double> axialStiffness;      // E_b A_b / L0, A_b = h d [N/m]
  std::vector<double> bendingStiffness;    // E_b I_b / (L0 (1 + Phi)), I_b = d h^3 / 12 [N m]
  std::vector<double> shearParameter;      // Phi = 12 E_b I_b / (kappa G_b A_b L0^2) [-], 0 for
                                           // Euler-Bernoulli beams and for bars
  std::vector<Vec2> restChordDirection;    // (x_j - x_i) / L0 at the start [-]
  std::vector<double> reducedMass;         // m_i m_j / (m_i + m_j) [kg]
  std::vector<double> strengthFactor;      // s_k [-] (0, inf): the bond breaks at s_k eps_max and
                                           // s_k th_max (its phase pair's strength scale times
                                           // its random multiplier, [mesostructure]); 1 by default
  std::vector<std::uint8_t> phasePair;     // PhasePair of its particles (specimen.hpp), cold; empty
                                           // without aggregates
  std::vector<std::uint8_t> broken;        // 1 once broken
  std::vector<std::uint8_t> justBroken;    // scratch: broken in the current evaluation
  std::vector<double> breakEnergy;         // scratch, set with justBroken: stored elastic energy at
                                           // the break [J] (BondBreak::energy)
  std::vector<Vec2> breakForce;            // scratch, set with justBroken: the force slot of the
                                           // last evaluation before the break [N] (BondBreak::force)
  std::vector<double> strain;              // (L - L0) / L0 of the last evaluation [-]
  std::vector<double> lawState;            // the bond kind's own state, kStateColumns per bond
                                           // (force/bond_kind.hpp); empty for bars and beams
  std::vector<double> lawConstants;        // the bond kind's own per-bond constants,
                                           // kConstantColumns per bond, set by addBond and
                                           // setBondStrengthFactor; empty for bars and beams
  // Force slots of the last evaluation (gathered in bond order).
  std::vector<Vec2> forceOnFirst;          // [N]; the second particle gets the opposite
  std::vector<double> torqueFirst;         // [N m] (beams)
  std::vector<double> torqueSecond;        // [N m]

  std::size_t size() const { return first.size(); }
  std::size_t brokenCount() const;
};

// One break, recorded when it happens (these records make the crack pattern).
struct BondBreak {
  std::uint32_t bond = 0;
  std::int64_t step = 0;
  double time = 0.0;        // [s]
  Vec2 midpoint{};          // bar midpoint at the break [m]
  double angle = 0.0;       // orientation of the bar, atan2 of x_j - x_i, in (-pi, pi] [rad]
  double strain = 0.0;      // strain at the break [-]
  double load = 0.0;        // load of the test at that moment [N] (set by the test driver)
  // What the break releases (the acoustic emission's source, analysis/emission, docs/emission.md):
  double energy = 0.0;      // stored elastic energy at the break, 1/2 k_a (L - L0)^2 plus the
                            // beam's bending energy [J]
  Vec2 force{};             // force on the first particle in the bond's last evaluation before
                            // the break (the second carried the opposite) [N]
  Vec2 chord{};             // x_j - x_i at the break [m]
};

}  // namespace polycrack
