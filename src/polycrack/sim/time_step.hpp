#pragma once
// Stable time step, docs/model.md section 6:  dt = c * min_i sqrt(m_i / K_i)
// with K_i the stiffness that particle i can feel at once:
//   K_i = sum over its bonds of (E_b A_b / L0 [+ 12 E_b I_b / L0^3 for beams])
//       + k d P_i / (2 r_i)          (contacts all around its perimeter P_i, l = 2 r_i)
// and, with viscous damping, also dt <= c / max(gamma_n, gamma_t) (explicit viscous stability).
// For a linear chain the Verlet limit is dt < 2 / omega_max with omega_max^2 <= 4 K / m, i.e.
// c < 1; the default c = 0.5 leaves room for rotations and several simultaneous contacts (the quick
// example still runs stably, with the same peak within 0.7 %, at c = 0.8).
namespace polycrack {
struct System;

double stableTimeStep(const System& system, double safetyFactor);

}  // namespace polycrack
