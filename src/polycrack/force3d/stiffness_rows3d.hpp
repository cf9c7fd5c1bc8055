#pragma once
// The stable time step of rigid polyhedra in 3D from a bound on the highest frequency that holds by
// construction (docs/model.md section 12, "The time step in 3D"; the plane bound of section 6
// with six degrees of freedom a particle).
//
// Linearised about the current configuration (taken as the rest state), the motion is
// M q'' + C q' + K q = 0 over every particle's translation (world x, y, z) and rotation (about its
// principal axes, where its inertia is diagonal: M = diag(m, m, m, I_1, I_2, I_3) a particle).
// With K~ = M^-1/2 K M^-1/2 (similar to M^-1 K), Gershgorin bounds
//   omega_max^2 = lambda_max(K~) <= max over the rows r of omega_r^2 = sum_c |K~_rc|,
// and the same row sums of C~ give the damping rates gamma_r. K is the sum of the element matrices
// K_e = B^T D B of every bond and contact (B: the element's strain rows over the 12 degrees of
// freedom of its two particles, D its stiffness), and by the triangle inequality the sum over the
// elements of their own row sums bounds the assembled row sum, so each element adds its rows' sums
// to the rows of its two particles:
//   rigid-body spring  the facet's gap rows a . (u_j + th_j x s_j - u_i - th_i x s_i) for a = n, m_1,
//                      m_2 (s = c - x) and its rotation rows a . (th_j - th_i), D its six springs;
//   Timoshenko         axial e . (u_j - u_i), twist e . (th_j - th_i) and the end rotations against
//                      the chord k . th_i - (k x e) . (u_j - u_i) / L (k = y, z; the same for j),
//                      D = (E A / L, G J / L, b_k [[4 + Phi, 2 - Phi], [2 - Phi, 4 + Phi]]);
//   a contact site     a spring k_n along n and k_t in the contact plane at its point (the gap rows
//                      above), dampers c_n, c_t; a rig body on one side has no degrees of freedom.
// The bonds' damping is m_red c on their normal-gap (axial) row.
// Verlet is stable where dt^2 omega_r^2 / 4 + dt gamma_r / 2 < 1 for every row (sim/time_step.hpp
// gives the derivation): dt < 2 / (gamma_r / 2 + sqrt(omega_r^2 + gamma_r^2 / 4)).
// Once per run, not in the step (it allocates the rows).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "polycrack/core/quaternion.hpp"
#include "polycrack/core/vec3.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"

namespace polycrack {

// A 12 x 12 matrix over (u_i, th_i, u_j, th_j) in the world frame, row-major.
struct ElementMatrix3D {
  std::array<double, 144> entry{};
  double operator()(int row, int column) const { return entry[static_cast<std::size_t>(12 * row + column)]; }
};

// The tangent stiffness [N/m, N, N m] and damping [kg/s, ...] of evaluateBond3D at the ends' current
// configuration taken as the rest state (the force there zero): K_e = B^T D B, C_e alike.
void bondElementMatrices3D(const BondRest3D& bond, double damping, const BondEnd3D& i, const BondEnd3D& j,
                           ElementMatrix3D* stiffness, ElementMatrix3D* dampingMatrix);

// A contact as the bound counts it: springs and dampers at a point between particles i and j
// (j = kRigBody: a rig body of infinite mass).
inline constexpr std::uint32_t kRigBody = 0xffffffffu;
struct ContactSite3D {
  std::uint32_t i = 0;
  std::uint32_t j = kRigBody;
  Vec3 point;                        // [m]
  Vec3 normal{1.0, 0.0, 0.0};        // unit
  double normalStiffness = 0.0;      // k_n [N/m]: for the overlap law k dV/d(delta) / l = k A_f / l
  double tangentialStiffness = 0.0;  // k_t [N/m] (the tangential spring; 0 without)
  double normalDamping = 0.0;        // c_n [kg/s]: m_red gamma_n
  double tangentialDamping = 0.0;    // c_t [kg/s]: m_red gamma_t
};

// The particles' inertia as the bound sees it (views, none owned; an inverse of 0 is infinite).
struct RigidInertia3D {
  const Vec3* position = nullptr;                 // [m]
  const Quaternion* orientation = nullptr;        // principal frame -> world
  const double* inverseMass = nullptr;            // [1/kg]
  const Vec3* inversePrincipalInertia = nullptr;  // [1/(kg m^2)]
};

// The Gershgorin row sums of M^-1/2 K M^-1/2 and M^-1/2 C M^-1/2, six rows a particle
// (translation x, y, z; rotation about the principal axes 1, 2, 3).
struct FrequencyRows3D {
  std::vector<double> stiffness;  // [1/s^2], 6 per particle
  std::vector<double> damping;    // [1/s]
  explicit FrequencyRows3D(std::size_t particleCount)
      : stiffness(6 * particleCount, 0.0), damping(6 * particleCount, 0.0) {}
};

// Adds an intact bond between particles i and j (their current configuration the rest state).
void addBondRows3D(const BondRest3D& bond, double damping, std::uint32_t i, std::uint32_t j,
                   const RigidInertia3D& bodies, FrequencyRows3D* rows);
// Adds a contact site.
void addContactRows3D(const ContactSite3D& site, const RigidInertia3D& bodies, FrequencyRows3D* rows);

// The bound of one particle: omega_r^2 and gamma_r of its row with the smallest limit.
struct FrequencyBound3D {
  double omegaSquared = 0.0;  // [1/s^2]
  double dampingRate = 0.0;   // [1/s]
};
std::vector<FrequencyBound3D> frequencyBounds3D(const FrequencyRows3D& rows);

// Verlet's limit 2 / (gamma / 2 + sqrt(omega^2 + gamma^2 / 4)) [s]; infinite when both are 0.
double dampedVerletLimit3D(double omegaSquared, double dampingRate);
// The smallest limit over the particles [s].
double stabilityLimit3D(const std::vector<FrequencyBound3D>& bounds);

}  // namespace polycrack
