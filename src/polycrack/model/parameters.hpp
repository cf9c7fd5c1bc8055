#pragma once
// The physical and numerical parameters of a simulation, as plain values in SI units.
// config/config reads them from TOML (docs/config.md) and validates them; below that boundary they
// are trusted (asserts only). Defaults are the documented defaults of the config keys.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/bond_failure_parameters.hpp"

namespace polycrack {

// [test]: which laboratory test runs on the rig (experiments/, docs/tests.md).
enum class TestKind { Compression, Brazilian, Tension, Biaxial, Bending, Triaxial };

struct TestParameters {
  TestKind kind = TestKind::Compression;
};

// [mesostructure]: concrete's aggregates in a mortar, the interface between them, and a random
// bond strength (docs/model.md section "Mesostructure"). The defaults (no aggregates, no spread)
// are the homogeneous lattice, bit for bit. A member of SpecimenParameters because it shapes the
// specimen (the cells are cut along the aggregates); the phase scales are read by the System
// builder.
enum class StrengthDistribution { Weibull, Gaussian };

// Bond parameters of one phase pair, as factors of the [bonds] values.
struct PhaseBondScales {
  double stiffness = 1.0;         // [-] (0, inf): E_b of the pair = this * bonds.stiffness
  double strength = 1.0;          // [-] (0, inf): eps_max and th_max = this * bonds.max_strain, max_rotation
  double shearFlexibility = 1.0;  // [-] (0, inf): E_b / (kappa G_b) = this * 2 (1 + nu_b) / kappa (Timoshenko)
};

struct MesostructureParameters {
  double areaFraction = 0.0;      // [-] [0, 0.6]: aggregate area / specimen area; 0 = no aggregates
  double minSize = 4.0e-3;        // D_min [m] (0, inf): smallest sieve size, >= specimen.particle_size
  double maxSize = 16.0e-3;       // D_max [m] (0, inf): largest sieve size, >= min_size
  double fullerExponent = 0.5;    // n [-] (0, 1]: area passing P(D) = (D / D_max)^n (Fuller & Thompson 1907)
  double elongation = 1.5;        // [-] [1, 4]: largest length / width; each aggregate's is uniform in [1, this]
  double angularity = 0.5;        // [-] [0, 1]: 0 rounded (16 vertices, regular), 1 angular (5, irregular)
  double minGap = 1.0e-3;         // g [m] (0, inf): least distance aggregate-aggregate and
                                  // aggregate-outline (the packing limit falls with g / D_min)
  std::uint64_t seed = 1;         // [-] random stream of the aggregates' shapes and places
  double sliverArea = 0.1;        // [-] [0, 0.5]: pieces of the cut below this x a^2 join a neighbouring
                                  // piece of their cell (specimen/phase_cut.hpp); 0 = every piece kept
  PhaseBondScales aggregate;      // bonds inside one aggregate
  PhaseBondScales mortar;         // bonds inside the mortar
  PhaseBondScales interface;      // bonds that cross an aggregate's boundary (the ITZ)
  double strengthSpread = 0.0;    // [-] [0, 1]: coefficient of variation of the per-bond strength
                                  // multiplier (mean 1); 0 = none. Applies without aggregates too
  StrengthDistribution strengthDistribution = StrengthDistribution::Weibull;
  std::uint64_t strengthSeed = 1; // [-] random stream of the strength multipliers, in bond order
};

// The outline of a 3D specimen (specimen.shape): a box width x height x depth, or a cylinder of
// `diameter` and `height` with its axis along y.
enum class SpecimenShape { Box, Cylinder };

// [specimen]
struct SpecimenParameters {
  int dimensions = 2;              // [-] 2: the plane model; 3: polyhedral particles (specimen3d/)
  double width = 0.1;              // [m] (0, inf), used when `outline` is empty
  double height = 0.1;             // [m] (0, inf)
  double thickness = 0.1;          // d [m] (0, inf): constant thickness of the 2D body
  std::vector<Vec2> outline;       // [m] simple polygon, CCW or CW; empty = width x height box
  double particleSize = 1.4e-3;    // a [m] (0, min(width, height)]: VRL cell size
  double disorder = 1.0;           // xi [-] (0, 1]: side of the point sub-square / a
  std::uint64_t seed = 1;          // random stream of the VRL points
  double diameter = 0.1;           // D [m] (0, inf): the Brazilian test's disc; 3D: the cylinder's
  double notchDepth = 0.0;         // a0 [m] [0, height - 2 a]: the bending beam's notch at mid-span
                                   // from the bottom face; 0 = unnotched
  double notchWidth = 0.0;         // [m] [0, inf): the notch's width; 0 = one particle size a
  double depth = 0.1;              // [m] (0, inf): 3D box, extent along z
  SpecimenShape shape = SpecimenShape::Box;  // 3D outline; a cylinder uses diameter and height
  // Not a config key: the outline is the disc of `diameter` (discOutline), set by the config
  // reader for test.kind = "brazilian"; width and height are then D. 3D: the cylinder lies with
  // its axis along z (specimen3d/outline CylinderAxis::Z), `height` its length.
  bool disc = false;
  // The [mesostructure] section (above).
  MesostructureParameters mesostructure;
};

// [material]: contact law, docs/model.md section 4.
struct MaterialParameters {
  double density = 2400.0;            // rho [kg/m^3] (0, inf)
  double contactStiffness = 4.375e9;  // k [Pa] (0, inf): F_n = k d A / l (docs/model.md: calibration)
  double normalDamping = 1.0e5;       // gamma_n [1/s] [0, inf)
  double tangentialDamping = 1.0e5;   // gamma_t [1/s] [0, inf)
  double friction = 0.3;              // mu [-] [0, inf): particle-particle Coulomb coefficient
};

enum class BondModel { None, Bar, Beam };

// The beam element (docs/model.md section 3): shear-flexible (Timoshenko) or shear-rigid
// (Euler-Bernoulli, which is the Timoshenko element with Phi = 0).
enum class BeamTheory { Timoshenko, EulerBernoulli };

// The bond on a shared face of the 3D specimen (docs/model.md section 12, force3d/bond_laws3d):
// the rigid-body-spring facet or the 12-dof Timoshenko beam with the face as its section.
enum class BondModel3D { RigidBodySpring, Timoshenko };
// How a beam fails (docs/model.md section 3): the paper's rule, a critical strain or end rotation
// (Herrmann, Hansen & Roux 1989, breaking at once), or the bond failure surface with its softening
// (force/bond_failure_surface, the bond kind force/surface_bond.hpp).
enum class BondFailure { Paper, Surface };

// [bonds]: docs/model.md section 3.
struct BondParameters {
  BondModel model = BondModel::Beam;  // calibrated default (docs/model.md: calibration)
  double stiffness = 17.5e9;          // E_b [Pa] (0, inf): axial E_b A_b / L0, bending E_b I_b / L0
  double maxStrain = 0.003;           // eps_max [-] (0, inf): tensile break strain
  double maxRotation = 0.003;         // th_max [rad] (0, inf): beam break rotation
  double damping = 1.0e5;             // axial damping rate [1/s] [0, inf): F = m_red * c * dL/dt
  BeamTheory beamTheory = BeamTheory::Timoshenko;  // beams: shear-flexible (calibrated default) or rigid
  double poissonRatio = -0.9;         // nu_b [-] (-1, 0.5]: G_b = E_b / (2 (1 + nu_b)) (Timoshenko);
                                      // calibrated: G_b = 5 E_b (docs/model.md: calibration)
  double shearFactor = 5.0 / 6.0;     // kappa [-] (0, 1]: shear area kappa A_b, 5/6 for the
                                      // rectangular section h x d (Timoshenko)
  BondModel3D model3d = BondModel3D::RigidBodySpring;  // 3D: the bond on a shared face
  BondFailure failure = BondFailure::Paper;  // beams: the paper's rule (max_strain, max_rotation) or
                                             // the surface ([bonds.surface])
  BondFailureParameters surface;      // [bonds.surface]: the surface's strengths and fracture energy
};

// [loading]
struct LoadingParameters {
  double velocity = 0.1;              // [m/s] (0, inf): upper platen, downwards
  double platenFriction = 0.1;        // [-] [0, inf): platen-particle Coulomb coefficient
  double platenShearStiffness = 0.0;  // k_s [Pa] [0, inf): tangential spring F_t = -k_s d xi at the
                                      // platens (static friction); 0 = the paper's viscous law
  double stripWidth = 0.0;            // b [m] [0, inf): Brazilian loading strips; 0 = D / 15
                                      // (EN 12390-6: 10 mm strips on a 150 mm cylinder)
  double gripLength = 0.0;            // [m] [0, inf): tension grips hold the end zones this deep;
                                      // 0 = 2 particle sizes
  double stressRatio = 0.0;           // alpha [-] [0, 1]: biaxial, lateral / axial compressive stress;
                                      // triaxial (3D): sigma_x / sigma_y
  double stressRatioZ = 0.0;          // alpha_z [-] [0, 1]: triaxial (3D), sigma_z / sigma_y; the
                                      // config reader sets it to stressRatio when not given
  double lateralPressure = 0.0;       // p [Pa] [0, inf): biaxial (on x), triaxial (on x and z), a
                                      // constant lateral stress reached before the axial loading
                                      // (exclusive with stressRatio)
  double span = 0.0;                  // S [m] [0, width]: bending, the supports' distance; 0 = 0.8 width
  double rollerRadius = 0.0;          // [m] [0, inf): bending, the supports' and the nose's radius;
                                      // 0 = 2 particle sizes
  std::vector<double> displacementPath;  // [m] each in [0, run.max_displacement]: travel targets of the
                                      // moving body, reached in turn at `velocity`; empty = none
};

// [world]
struct WorldParameters {
  Vec2 gravity{0.0, 0.0};             // [m/s^2]
};

// [run]
struct RunParameters {
  double timeStepSafety = 0.25;       // c [-] (0, 1]: dt = c * the bound's stability limit (sim/time_step)
  double massScaling = 0.5;           // [-] [0, 1): particles whose stability limit is below this
                                      // fraction of the median get the mass that lifts them to it
                                      // (sim/time_step scaleLightParticles); 0 = off
  double endLoadFraction = 0.2;       // [-] (0, 1): stop after the peak below this * peak load
  double maxDisplacement = 0.005;     // [m] (0, inf): stop at this platen travel
  double maxStrain = 0.0;             // [-] [0, 1]: a run that has not peaked stops at this travel /
                                      // specimen height; 0 = the test's own (Experiment::defaultMaxStrain)
  std::int64_t maxSteps = 10'000'000; // [-] (0, inf)
  int threads = 0;                    // [threads] [0, 1024]: the run's own team (System::threadCount);
                                      // 0 = OpenMP's default; 1 without OpenMP
};

// [output]
struct OutputParameters {
  std::int64_t every = 500;           // [time steps] (0, inf): one series row per interval
  std::int64_t vtkEvery = 20;         // [output rows] [0, inf): a VTK frame every n rows, 0 = off
  std::int64_t checkpointEvery = 100; // [output rows] [0, inf): a checkpoint every n rows, 0 = off
};

// [analysis]
struct AnalysisParameters {
  double rveRadius = 0.0;             // [m] [0, inf): 0 = 4 x particle_size
};

// [emission]: the acoustic-emission events clustered from the breaks (analysis/emission,
// docs/emission.md).
struct EmissionParameters {
  double clusterDistance = 2.0;       // [particle sizes] (0, inf): r_c, a break joins the event of an
                                      // earlier break at most r_c * particle_size away ...
  double crackSpeedFraction = 0.5;    // [-] (0, 1]: ... and at most r_c particle_size / (f v_s) earlier
  double shearWaveSpeed = 0.0;        // [m/s] [0, inf): v_s; 0 = sqrt(E_b / (2 (1 + 0.2) rho))
  std::int64_t bWindow = 30;          // [events] [10, inf): the b-value's sliding window
};

struct SimulationParameters {
  TestParameters test;
  SpecimenParameters specimen;
  MaterialParameters material;
  BondParameters bonds;
  LoadingParameters loading;
  WorldParameters world;
  RunParameters run;
  OutputParameters output;
  AnalysisParameters analysis;
  EmissionParameters emission;
};

}  // namespace polycrack
