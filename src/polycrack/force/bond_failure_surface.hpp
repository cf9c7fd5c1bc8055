#pragma once
// The bond failure surface and its softening (docs/model.md section 3, "The bond failure surface"):
// a strength surface in the (normal, shear) tractions of a bond's face and a regularised damage
// law behind it, for a bond between two rigid particles whose strains the step provides (the plane
// beams of force/bond_forces and the 3D face bonds alike). A pure law: no System, no arrays.
//
// Tractions from strains: t_N = E eps_N, t_T = alpha E eps_T (E the bond's normal modulus,
// alpha its shear-to-normal stiffness ratio); effective strain eps = sqrt(eps_N^2 + alpha eps_T^2),
// coupling angle tan(omega) = eps_N / (sqrt(alpha) eps_T) (Cusatis et al. 2011, LDPM facets).
// The surface bounds (t_N, t_T = |t_T|) by three convex pieces (strengths f_t, s, sigma_c, slope mu):
//   tension  t_N >= 0:  t_T^2 <= s^2 (1 - t_N / f_t)            (LDPM's tension-shear parabola)
//   shear    t_N <  0:  t_T   <= s + mu |t_N|                   (Mohr-Coulomb, friction slope mu)
//   cap      t_N <  0:  |t_N| <= sigma_c                        (compressive cap)
// and a point's loading ratio lambda is the surface's gauge: the factor by which the surface must
// grow to pass through the point (lambda = 1 on it, lambda(c t) = c lambda(t)):
//   tension  lambda = a + sqrt(a^2 + b^2),  a = t_N / (2 f_t),  b = t_T / s
//   t_N < 0  lambda = max((t_T - mu |t_N|) / s, |t_N| / sigma_c)
// Along a ray of angle omega the surface lies at the effective stress sigma_0(omega) = E eps /
// lambda; for tension sigma_0 = 2 f_t / (sin w + sqrt(sin^2 w + 4 alpha cos^2 w / r^2)), r = s / f_t
// (LDPM's boundary). At a fixed shear the ratio falls and then rises with t_N (for any mu >= 0),
// so over a face whose normal strain varies linearly (bending) the extreme fibres govern. With
// mu <= s / (2 f_t) the pieces also join convexly (the parabola's slope at t_N = 0 is s / (2 f_t));
// a larger mu leaves a re-entrant corner there, which a damage law tolerates.
//
// Softening (secant damage, crack band by the bond's length L0; Bazant & Oh 1983): one damage d
// in [0, 1] scales every traction of the bond by (1 - d). Its history variable is the largest
// loading ratio lambda_max >= 1 reached; along any ray the effective stress softens exponentially,
//   sigma = sigma_0 exp(-(lambda - 1) / m),  d(lambda) = 1 - exp(-(lambda - 1) / m) / lambda,
// with one ductility m = (l_ch / L0 - 1) / 2 for every direction, l_ch = 2 E G_F / f_t^2
// (Hillerborg's characteristic length). A bond driven to full separation in pure tension then
// dissipates sigma_0 eps_0 (1/2 + m) A L0 = G_F A, independent of L0; along a ray omega,
// G_F A (sigma_0(omega) / f_t)^2 (shear and compression dissipate more, as in concrete). A bond at
// or beyond the snap-back limit (L0 >= l_ch: m would be <= 0) has its strengths reduced by
// sqrt(l_ch / L0), so that its elastic energy at the peak is G_F A, and it drops at once to
// d = 1 past the peak (m = 0), as the crack band method does for elements longer than l_ch.
// Unloading and reloading are secant (toward the origin) below lambda_max; d never decreases.
#include <algorithm>
#include <cmath>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/bond_failure_parameters.hpp"

namespace polycrack {

// The constants of valid parameters (model/bond_failure_parameters.hpp).
BondFailureConstants bondFailureConstants(const BondFailureParameters& parameters);

// The strains of a bond's face that the step provides (all dimensionless).
struct BondFaceStrains {
  double normal = 0.0;   // eps_N: elongation / L0 at the face's centroid, positive in tension
  double shear = 0.0;    // eps_T >= 0: magnitude of the shear strain in the face plane (3D: plus
                         // the torsion's at the face's rim, faceShearMagnitude)
  double bending = 0.0;  // eps_B >= 0: the bending moment's strain at the face's extreme fibres,
                         // |kappa| c (0 for a bond without moments); the surface holds at the
                         // fibres eps_N + eps_B and eps_N - eps_B, each with the shear eps_T
};

// 3D face bonds: the shear's magnitude from its two components in the face plane [-] and the
// torsion's shear strain at the face's rim [-] (theta_t r_max / L0; 0 without torsion). Their sum
// bounds the shear at every point of the face.
inline double faceShearMagnitude(Vec2 shearInFacePlane, double torsionStrain = 0.0) {
  return length(shearInFacePlane) + std::abs(torsionStrain);
}

// Plane beams (force/bond_forces, Timoshenko element with shear parameter Phi, Phi = 0:
// Euler-Bernoulli): the face strains from the bond's strain (L - L0) / L0 and its end rotations
// th_i, th_j [rad] relative to the chord. The end moments M_i = b ((4 + Phi) th_i + (2 - Phi) th_j),
// M_j = b ((2 - Phi) th_i + (4 + Phi) th_j), b = E I / (L0 (1 + Phi)), are the largest along the
// element; their fibre strain at h / 2 is eps_B = (h / 2) max(|M_i|, |M_j|) / (E I). The shear force
// V = (M_i + M_j) / L0 over A = h d gives t_T = E h^2 |th_i + th_j| / (2 L0^2 (1 + Phi)), and
// eps_T = t_T / (alpha E). The mean shear traction is taken at the extreme fibre (conservative: a
// rectangle's is 0 there). The bond's factors are built once, so that a call only multiplies.
struct BeamFaceGeometry {
  double shearParameter = 0.0;  // Phi [-]
  double bendingFactor = 0.0;   // h / (2 L0 (1 + Phi)) [-]: eps_B per unit of (4 + Phi) th_i + (2 - Phi) th_j
  double shearFactor = 0.0;     // h^2 / (2 alpha L0^2 (1 + Phi)) [-]: eps_T per unit of |th_i + th_j|
};
// Phi [-] >= 0, section depth h [m] > 0, rest length L0 [m] > 0, the surface's alpha [-] > 0.
BeamFaceGeometry beamFaceGeometry(double shearParameter, double sectionDepth, double restLength, double stiffnessRatio);
inline BondFaceStrains beamFaceStrains(double strain, double thetaI, double thetaJ, const BeamFaceGeometry& g) {
  const double momentI = (4.0 + g.shearParameter) * thetaI + (2.0 - g.shearParameter) * thetaJ;
  const double momentJ = (2.0 - g.shearParameter) * thetaI + (4.0 + g.shearParameter) * thetaJ;
  BondFaceStrains e;
  e.normal = strain;
  e.bending = g.bendingFactor * std::max(std::abs(momentI), std::abs(momentJ));
  e.shear = g.shearFactor * std::abs(thetaI + thetaJ);
  return e;
}

// The surface's loading ratio lambda [-] of one fibre, for strengths scaled by S
// (strengthScale > 0, BondSoftening::strengthScale), normal modulus E [Pa]; eps_T >= 0.
double fibreLoadingRatio(const BondFailureConstants& constants, double modulus, double strengthScale,
                         double normalStrain, double shearStrain);
// The face's loading ratio: the larger of its two extreme fibres' (eps_N +- eps_B, eps_T).
double faceLoadingRatio(const BondFailureConstants& constants, double modulus, double strengthScale,
                        const BondFaceStrains& strains);

// A bond's own constants of the law, built once when the bond is made.
struct BondSoftening {
  double modulus = 0.0;          // E [Pa]: the bond's normal modulus
  double inverseModulus = 0.0;   // 1 / E [1/Pa]
  double strengthScale = 1.0;    // S [-] (0, inf): every strength of the surface times S, the bond's
                                 // strength factor s_k times the crack band's reduction
                                 // min(1, sqrt(l_ch / L0))
  double ductility = 0.0;        // m [-] [0, inf): softening strain / strain at the peak, (l_ch /
                                 // L0 - 1) / 2; 0 = brittle (at or beyond the snap-back limit)
};
// E [Pa] > 0, L0 [m] > 0, strengthFactor s_k [-] > 0 (the bond's strength scatter; 1 without it):
// l_ch = 2 E G_F / (s_k f_t)^2, and for L0 < l_ch S = s_k, m = (l_ch / L0 - 1) / 2, else
// S = s_k sqrt(l_ch / L0), m = 0.
BondSoftening bondSoftening(const BondFailureConstants& constants, double modulus, double restLength,
                            double strengthFactor = 1.0);
// l_ch = 2 E G_F / (s_k f_t)^2 [m]: the snap-back limit of L0.
double bondCharacteristicLength(const BondFailureConstants& constants, double modulus, double strengthFactor = 1.0);

// The state a bond carries from step to step (plain doubles; a new bond: {0, 1}).
struct BondFailureState {
  double damage = 0.0;            // d [-] [0, 1]: every traction of the bond times (1 - d)
  double maxLoadingRatio = 1.0;   // lambda_max [-] [1, inf): the largest loading ratio reached, or
                                  // 1 (the surface itself) while the bond has not reached it
};

// d(lambda) = 1 - exp(-(lambda - 1) / m) / lambda for lambda > 1 (m > 0); 1 for lambda > 1 when
// m = 0; 0 for lambda <= 1.
double softeningDamage(double loadingRatio, double ductility);

// Whether the face strains load the bond beyond its history (loading ratio > lambda_max), decided
// without a square root or a division: for a fibre in tension lambda <= L is
// (t_T / s)^2 + (t_N / f_t) L <= L^2 (the gauge's equation multiplied out, L >= 0), and in
// compression the two linear pieces; here t = (eps_N, alpha eps_T) and L = lambda_max S / E,
// so that the strengths stay in Pa. Equal to the exact ratio's comparison within rounding.
inline bool fibreLoadsBeyond(const BondFailureConstants& c, double normalStrain, double shearStrain, double limit) {
  const double shearTraction = c.stiffnessRatio * shearStrain * c.inverseShearStrength;  // t_T / (E s)
  if (normalStrain >= 0.0) {
    return shearTraction * shearTraction + normalStrain * c.inverseTensileStrength * limit > limit * limit;
  }
  const double compression = -normalStrain;
  return shearTraction - c.frictionSlope * compression * c.inverseShearStrength > limit ||
         compression * c.inverseCompressiveStrength > limit;
}
// The face's test takes lambda_max larger by kHistoryTolerance (relative), so that a bond whose
// history was just set at these strains is inside it despite the rounding of L (the exact path
// would otherwise run again at every call until the strains change); a history lags the exact
// ratio by at most that much.
inline constexpr double kHistoryTolerance = 1e-12;
inline bool faceLoadsBeyond(const BondFailureConstants& c, const BondSoftening& bond, const BondFaceStrains& e,
                            double maxLoadingRatio) {
  const double limit = maxLoadingRatio * (1.0 + kHistoryTolerance) * bond.strengthScale * bond.inverseModulus;
  if (e.bending == 0.0) return fibreLoadsBeyond(c, e.normal, e.shear, limit);
  return fibreLoadsBeyond(c, e.normal + e.bending, e.shear, limit) ||
         fibreLoadsBeyond(c, e.normal - e.bending, e.shear, limit);
}

// Out of line: the loading beyond the history (the exact ratio, then d = max(d, d(lambda_max))).
void advanceBondFailure(const BondFailureConstants& constants, const BondSoftening& bond,
                        const BondFaceStrains& strains, BondFailureState& state);

// The law's step for one bond: updates the state for the face strains and returns the damage d
// to scale the bond's elastic forces and moments by (1 - d). Most calls (inside the history) end
// after the test above; only a bond loaded beyond its history takes the exact ratio and the
// exponential.
inline double updateBondFailure(const BondFailureConstants& constants, const BondSoftening& bond,
                                const BondFaceStrains& strains, BondFailureState& state) {
  if (faceLoadsBeyond(constants, bond, strains, state.maxLoadingRatio)) {
    advanceBondFailure(constants, bond, strains, state);
  }
  return state.damage;
}

// A softening bond counts as broken for the crack analysis (and may be flagged broken and removed
// by the step) once the traction it can still carry along its last loading direction, (1 - d)
// lambda_max of its peak, is at most r_b (BondFailureParameters::brokenResidual): for m > 0 when
// lambda_max >= 1 + m ln(1 / r_b), for m = 0 as soon as d = 1. Such a bond has dissipated all
// but at most r_b m / (1/2 + m) < r_b of its energy to full separation. An intact bond never does.
inline bool bondCountsAsBroken(const BondFailureState& state, const BondFailureConstants& constants) {
  return (1.0 - state.damage) * state.maxLoadingRatio <= constants.brokenResidual;
}

}  // namespace polycrack
