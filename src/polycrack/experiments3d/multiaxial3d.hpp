#pragma once
// The multiaxial rig of the 3D box (docs/tests.md, "Biaxial and triaxial compression in 3D"): the
// compression test's two platens on y (experiments3d/compression3d: the lower one fixed, the upper
// one moving down at loading.velocity) and servo platens (sim3d/ RigBody3DSpec, RigControl3D::Servo)
// on the box's x faces (test.kind = "biaxial": the z faces free, plane stress) or on its x and z
// faces (test.kind = "triaxial"): each holds a compressive stress, either proportional to the axial
// one (loading.stress_ratio on x, loading.stress_ratio_z on z: the path sigma_y : sigma_x : sigma_z
// = 1 : alpha : alpha_z of Kupfer et al. 1969) or the constant loading.lateral_pressure, reached
// before the axial loading starts (the upper platen waits: Compression3DTest). The lateral platens
// are as high as the box (y) and as wide as its face; the x platens reach a platen thickness past
// the z faces, so that the specimen's bulge along z stays on them.
#include <vector>

#include "polycrack/model/parameters.hpp"
#include "polycrack/sim3d/system3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {

// The bodies' indices: the axial pair of compressionPlatens3D, then the x pair (-x face, +x face),
// then the z pair (triaxial).
inline constexpr std::size_t kLowerPlaten3D = 0, kUpperPlaten3D = 1, kLateralXLow = 2, kLateralXHigh = 3,
                             kLateralZLow = 4, kLateralZHigh = 5;

// Whether the test is the 3D biaxial or triaxial one (its lateral platens are servos).
bool multiaxialKind3D(TestKind kind);
// Whether its lateral platens confine: a stress ratio or a lateral pressure above 0.
bool confined3D(const SimulationParameters& parameters);

// The rig of a multiaxial kind: the axial platens of compressionPlatens3D (the upper one at rest
// under loading.lateral_pressure > 0, until the test starts it), the servo platens named
// lateral_x_low, lateral_x_high (and lateral_z_low, lateral_z_high), each a box half the smallest
// extent thick with the axial platens' contact law and friction. Their servos
// (experiments/biaxial confiningServo): k = E A / L with E = bonds.stiffness, A the face they press
// and L the extent across it; the target p A (loading.lateral_pressure), or the upper platen's
// filtered force times alpha A / A_y (A_y = width x depth, the axial section). The lattice's
// modulus differs from bonds.stiffness (the facets' E_b (2 + 3 alpha) / (4 + alpha) with the
// pressed faces' contacts in parallel: from 0.65 E_b without contact stiffness to 1.15 E_b with
// material.contact_stiffness = bonds.stiffness); the servo's loop then relaxes with tau E_b / E,
// its damping ratio stays above 2 (confiningServo).
std::vector<RigBody3DSpec> multiaxialPlatens3D(const SimulationParameters& parameters, const Specimen3D& specimen);

}  // namespace polycrack
