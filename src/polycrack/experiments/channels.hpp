#pragma once
// The names of the measurement channels (model/series.hpp) that the tests record and the writers,
// the summary and the pictures read. A name carries its unit. Signs: loads and nominal stresses
// are positive in compression for the compression test (what a testing machine reports);
// strains, like the RVE stresses and strains, are positive in tension (mechanics).
namespace polycrack::channel {

// Every test: the clock, the moving body's travel, the test's load (the peak is the row of the
// largest load_N), the damage and the state.
inline constexpr const char* kTime = "time_s";
inline constexpr const char* kDisplacement = "displacement_m";
inline constexpr const char* kLoad = "load_N";
inline constexpr const char* kStress = "stress_Pa";
inline constexpr const char* kBrokenBars = "broken_bars";
inline constexpr const char* kKineticEnergy = "kinetic_energy_J";
inline constexpr const char* kContacts = "contacts";
inline constexpr const char* kStep = "step";
// Every test, after the experiment's own channels (LabTest): the acoustic emission of the breaks
// (analysis/emission, docs/emission.md), the events so far and Aki's b of the last
// emission.b_window closed events (NaN while fewer are closed).
inline constexpr const char* kAeEvents = "ae_events";
inline constexpr const char* kBValue = "b_value";

// Compression (experiments/compression.hpp).
inline constexpr const char* kStrainLong = "strain_long";
inline constexpr const char* kStrainLat = "strain_lat";
inline constexpr const char* kStrainRatio = "strain_ratio";
inline constexpr const char* kLoadLower = "load_lower_N";
inline constexpr const char* kStrainLongPlaten = "strain_long_platen";
inline constexpr const char* kStrainRatioRve = "strain_ratio_rve";
inline constexpr const char* kLoadUpper = "load_upper_N";

// Brazilian splitting (experiments/brazilian.hpp): the mean RVE stress sigma_xx across the central
// half of the loaded diameter (tension positive; 2 P / (pi D d) in the elastic disc).
inline constexpr const char* kSigmaXxCentre = "sigma_xx_centre_Pa";

// Three-point bending (experiments/bending.hpp): the nose's travel (the load-point deflection),
// the crack mouth opening (positive when the notch opens), the loads of nose and supports.
inline constexpr const char* kDeflection = "deflection_m";
inline constexpr const char* kCmod = "cmod_m";
inline constexpr const char* kLoadNose = "load_nose_N";
inline constexpr const char* kLoadSupports = "load_supports_N";

// Direct tension (experiments/tension.hpp): the grips' travel over the free length between them.
inline constexpr const char* kStrainNominal = "strain_nominal";

// Biaxial compression (experiments/biaxial.hpp): the lateral platens' mean compressive stress and
// their loads.
inline constexpr const char* kStressLat = "stress_lat_Pa";
inline constexpr const char* kLoadLeft = "load_left_N";
inline constexpr const char* kLoadRight = "load_right_N";

// The 3D biaxial and triaxial tests (experiments3d/multiaxial3d.hpp): the mean compressive stress of
// the x platens and of the z platens (0 without them: the 3D biaxial test's free z faces).
inline constexpr const char* kStressX = "stress_x_Pa";
inline constexpr const char* kStressZ = "stress_z_Pa";

// A loading path (loading.displacement_path, experiments/loading_path.hpp), only with one: the
// segment of the row (k < n: towards target k; n: the loading after the last target) and its
// direction (+1 the travel grows, loading; -1 it shrinks, unloading).
inline constexpr const char* kPathSegment = "path_segment";
inline constexpr const char* kPathDirection = "path_direction";

}  // namespace polycrack::channel
