#pragma once
// Stable time step from a bound on the highest frequency that holds by construction
// (docs/model.md section 6).
//
// The linearised equations of motion are M q'' + C q' + K q = 0 over every particle's x, y and
// rotation. In the coordinates (x, y, s = rho phi), rho = sqrt(theta / m) the radius of
// gyration, every degree of freedom of particle i has the mass m_i, and (Gershgorin)
//   omega_max^2 = lambda_max(M^-1 K) <= max over the rows r of omega_r^2,
//   omega_r^2   = (K_rr + sum_{c != r} |K_rc|) / m_i   for the rows r (x, y, s) of particle i,
// K summing every term a particle feels: bonds (bar axial E A / L0; beam axial, shear and
// bending with the end rotations against the polar inertia, Timoshenko or Euler-Bernoulli),
// contacts (k d w / l along every edge of the particle, w the edge's length, the force at the
// edge's midpoint with its lever arm: the compressed lattice, every edge pressed against the
// neighbour across it, l = r_i + r_j; an edge with no neighbour against a platen, l = 2 r_i)
// and the platens' tangential springs k_s d. The damping rates gamma_r bound lambda_max(M^-1 C)
// the same way (bond axial damping, contact normal and tangential damping at the same points).
//
// Verlet with the damping force evaluated from the half-step velocity (sim/step) is the central
// difference with a lagged damping term,
//   M (q_{n+1} - 2 q_n + q_{n-1}) = -dt^2 K q_n - dt C (q_n - q_{n-1}).
// With v = (q_n - q_{n-1}) / dt and q_mid = (q_n + q_{n-1}) / 2 the quantity
//   W_n = 1/2 v^T (M - dt^2 K / 4 - dt C / 2) v + 1/2 q_mid^T K q_mid
// falls by dt/4 (v_{n+1} + v_n)^T C (v_{n+1} + v_n) >= 0 per step (multiply the update by
// (v_{n+1} + v_n) / 2), so the scheme is stable when M - dt^2 K / 4 - dt C / 2 is positive
// definite. Gershgorin on M^-1 (dt^2 K / 4 + dt C / 2), row by row, makes that
//   dt^2 omega_r^2 / 4 + dt gamma_r / 2 < 1  for every row r, i.e.
//   dt < 2 / (gamma_r / 2 + sqrt(omega_r^2 + gamma_r^2 / 4)) = 2 / omega_r (sqrt(1 + zeta^2) - zeta)
// (omega_r^2, gamma_r: row r's Gershgorin sums of M^-1 K and M^-1 C; zeta = gamma / (2 omega)),
// for one oscillator Jury's exact limit, 2 / omega undamped and 2 / gamma for a pure damper.
// The step is the smallest row limit times the safety factor c in (0, 1]: c = 1 is the bound's
// own limit.
#include <cstdint>
#include <vector>

namespace polycrack {
struct System;

// The bound of one particle: omega_r^2 and gamma_r of its row with the smallest limit.
struct ParticleFrequencyBound {
  double omegaSquared = 0.0;  // omega_r^2 [1/s^2]: Gershgorin sum of the row of M^-1 K
  double dampingRate = 0.0;   // gamma_r [1/s]: the same of M^-1 C
};

// The bound of every particle (0 for a kinematic one, inverseMass 0). Reads the current
// positions as the reference configuration; allocates (once per run, not in the step).
std::vector<ParticleFrequencyBound> particleFrequencyBounds(const System& system);

// Verlet's stability limit 2 / (gamma / 2 + sqrt(omega^2 + gamma^2 / 4)) [s] of an oscillator
// with omega^2 [1/s^2] and damping rate gamma [1/s]; infinite when both are 0.
double dampedVerletLimit(double omegaSquared, double dampingRate);

// The stability limit of the whole system: the smallest dampedVerletLimit of the particles [s].
double stabilityLimit(const std::vector<ParticleFrequencyBound>& bounds);

// dt = safetyFactor * stabilityLimit(particleFrequencyBounds(system)) [s], safetyFactor c in (0, 1].
double stableTimeStep(const System& system, double safetyFactor);

}  // namespace polycrack
