#pragma once
// The virtual tests of a 3D config (specimen.dimensions = 3; docs/calibration.md "In 3D"): the 3D
// tests of experiments3d/compression3d on specimens of their own, with the config's material,
// bond law (bonds.model_3d, bonds.failure), particle size a, disorder, seed, platen friction,
// damping and time step safety, at the config's strain rate (loading.velocity / specimen.height;
// over specimen.diameter for a Brazilian config's cylinder):
//   1. compression of a cube of side N a (N = CalibrationOptions::compressionSide) between the
//      platens: E and the strain ratio from the band gauges (fitElastic over the elastic window,
//      as the plane's square), f_c = peak load / section, eps_c1 from the band gauge at the peak;
//   2. Brazilian splitting of a cylinder of diameter D = discDiameter a and length L = D / 3 lying
//      along z between two strips flatWidth * D wide: f_ct,sp = 2 P_max / (pi D L) (EN 12390-6);
//   3. direct tension of a prism of square section s = kTensionSection N a and height
//      kTensionHeight N a whose end zones (2 a deep) are glued to two grips: f_t = P_max / s^2,
//      the direct tensile strength that MC2010's f_ctm stands for; the grips move at
//      kTensionRateFactor times the config's strain rate (below).
// One series row per strainPerRow of travel over each specimen's height, as the plane tests. G_F
// is not measured in 3D yet (kFractureEnergy3DMissing). No I/O.
#include <cstdint>
#include <functional>
#include <vector>

#include "polycrack/core/vec3.hpp"
#include "polycrack/studies/calibration.hpp"

namespace polycrack {

inline constexpr double kTensionSection = 0.75;  // the tension prism's side / N [-]
inline constexpr double kTensionHeight = 2.0;    // its height / N [-]
inline constexpr double kCylinderLength = 1.0 / 3.0;  // the Brazilian cylinder's length / D [-]
// The tension test's strain rate over the config's [-]. The laboratory loads so that each test
// fails in about the same time: EN 12390-3 compresses at 0.6 MPa/s, EN 12390-6 splits at 0.05
// MPa/s, a twelfth; the tensile strain at the peak is about a tenth of the compressive one. At the
// compression's rate the grips' start (a wave of stress rho c v over the prism's section, v the
// grip speed) alone reaches f_t: the cube3d material at 10 / s peaks in the first wave (0.05
// transit times), at 1 / s after about 6.
inline constexpr double kTensionRateFactor = 0.1;

// The one place where the 3D notched bending beam will plug in: while this is non-empty, a G_F
// target on a 3D config is refused with it (calibration_search planCalibrationSearch) and a
// class's G_F is left out of the targets with it (run/calibration_search_run). The seam of the 3D
// bending test (experiments3d/bending3d bendingPrism3DParameters): a measureFractureEnergy3D
// beside calibrate3D takes its place, and measureSearchPoint calls it as it calls the plane's
// measureFractureEnergy.
inline constexpr const char* kFractureEnergy3DMissing =
    "the 3D calibration does not run the notched bending test that measures G_F yet (`polycrack run` "
    "runs it: examples/bending3d.toml); the other targets run";

// The config of each 3D virtual test: `base` with its specimen, test.kind, platen (strip, grip)
// speed, end criteria; gravity off. output.every is left for runVirtualTest3D to set.
SimulationParameters compression3DTestParameters(const SimulationParameters& base, const CalibrationOptions& options);
SimulationParameters brazilian3DTestParameters(const SimulationParameters& base, const CalibrationOptions& options);
SimulationParameters tension3DTestParameters(const SimulationParameters& base, const CalibrationOptions& options);

// Generates the 3D specimen of `parameters`, runs its Compression3DTest to its end, one row per
// strainPerRow of travel over the specimen's height; `onRow` (may be empty) after every row. The
// breaks' face centroids (as generated) in *breakFaces with the step of each, when not null.
// Throws SpecimenError.
struct FaceBreak {
  Vec3 face;               // the broken face's centroid [m]
  std::int64_t step = 0;
};
VirtualTestRun runVirtualTest3D(SimulationParameters parameters, const CalibrationOptions& options,
                                const std::function<void(const TestRun&)>& onRow, std::vector<FaceBreak>* breakFaces);

// The three tests and their evaluation (calibrate() of a 3D config): compression, Brazilian,
// tension, each skipped when one before it became unstable.
CalibrationResult calibrate3D(const SimulationParameters& parameters, const CalibrationOptions& options,
                              const CalibrationObserver& observer);

}  // namespace polycrack
