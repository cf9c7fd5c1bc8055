#pragma once
// The rig of the three-point bending test of a notched 3D prism (docs/tests.md, "Bending in 3D";
// docs/model.md section 12, "The bending test in 3D"): the box of length L (specimen.width, x),
// depth h (specimen.height, y, the loading direction) and width b (specimen.depth, z), its notch
// at mid-span from the bottom face (specimen3d/notch3d.hpp), on two supports loading.span S apart
// (experiments/bending supportSpan: 0.8 L when 0), loaded by a nose at mid-span on the top face
// that moves down at loading.velocity. The plane test's half-cylinders (loading.roller_radius)
// become flat strips along z, the rig bodies of sim3d/ being boxes: each one particle size a wide
// in x (the narrowest strip that bears on a full row of cells of the flat face), h / 4 deep, as
// long as the prism is wide, with the platens' contact law and friction (compressionPlatens3D).
// The crack mouth gauge: the plane test's knife edges at the notch's lower corners, here two lines
// along z, each the mean of a group of material points.
#include <cstdint>
#include <vector>

#include "polycrack/experiments3d/multiaxial3d.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/sim3d/system3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {

// The rig's bodies in the System: the left support and the nose in the platens' places
// (kLowerPlaten3D, kUpperPlaten3D: the nose's travel is the moving platen's), the right support after.
inline constexpr std::size_t kLeftSupport3D = kLowerPlaten3D, kNose3D = kUpperPlaten3D, kRightSupport3D = 2;

// The strip width of the supports and the nose [m]: the particle size a.
double bendingStripWidth3D(const SimulationParameters& parameters);

// The supports, named left_support and right_support (fixed, axes +y), their top faces on the
// bottom face y = lo.y, centred at x = L/2 -+ S/2; the nose, named loading_nose (axis -y), its
// bottom face on the top face y = hi.y at x = L/2, moving at -loading.velocity e_y.
std::vector<RigBody3DSpec> bendingRig3D(const SimulationParameters& parameters, const Specimen3D& specimen);

// The crack mouth gauge (EN 14651, RILEM TC 162-TDF: a clip gauge across the notch mouth on the
// soffit): its two knife edges are the lines along z at the notch's lower corners, x = L/2 -+ w/2,
// y = 0 (without a notch, one particle size apart about mid-span). Each is read as the mean of a
// group's material points: the particles whose initial centroid lies within a of the edge on its
// side, outside the slot and below y = a, each carrying the edge's point at mid-width (z = b/2),
// moved rigidly with it (the group's rigid motion at that point). CMOD = |p_R - p_L| -
// |p_R0 - p_L0| of the two means: a rigid motion of the prism opens nothing, and a sliding mouth
// opens by the distance.
struct CrackMouthGauge3D {
  std::vector<std::uint32_t> particles[2];  // left, right
  std::vector<Vec3> offset[2];  // each point less the centroid, in the particle's principal frame [m]
  double initialLength = 0.0;   // |p_R0 - p_L0| [m]
};
// Throws SpecimenError when a group holds no particle.
CrackMouthGauge3D crackMouthGauge3D(const SimulationParameters& parameters, const Specimen3D& specimen,
                                    const System3D& system);
// A knife edge's point, side 0 the left, 1 the right [m]; the opening [m].
Vec3 crackMouthPoint3D(const System3D& system, const CrackMouthGauge3D& gauge, int side);
double crackMouthOpening3D(const System3D& system, const CrackMouthGauge3D& gauge);

// A notched bending prism for a base config (a calibration's G_F in 3D): `base` with the box of
// h = depthParticles a deep, L = 4 h long, b = h wide, a0 = h / 5, w = a, S = 0.8 L (the plane
// calibration's beam, studies/calibration bendingTestParameters), the nose at `velocity`, the end
// at endLoadFraction of the peak or a deflection of maxDeflection h; the rest of `base` (the
// parameters of a 3D config: its dampers are the reader's 3D defaults) is kept, a among them.
struct BendingPrism3D {
  double depthParticles = 5.0;    // h / a [-], >= 4 (a ligament of 4 cells)
  double velocity = 0.05;         // the nose's [m/s]
  double endLoadFraction = 0.05;  // [-]
  double maxDeflection = 0.05;    // nose travel / h [-]
};
SimulationParameters bendingPrism3DParameters(const SimulationParameters& base, const BendingPrism3D& prism);

}  // namespace polycrack
