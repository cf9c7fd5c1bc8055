#include "polycrack/config/config_keys.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>

#include "polycrack/formats/number_format.hpp"

namespace polycrack {
namespace {

using P = SimulationParameters;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Interval shorthands: (0, upper], [0, upper], (0, 1), ...
constexpr ConfigRange positive(double upper = kInf) { return {0.0, false, upper, true}; }
constexpr ConfigRange nonNegative(double upper = kInf) { return {0.0, true, upper, true}; }
constexpr ConfigRange atLeast(double lower) { return {lower, true, kInf, true}; }
constexpr ConfigRange between(double lower, double upper) { return {lower, true, upper, true}; }

// Generous limits that only reject values no concrete test can mean (typing slips such as
// 1e99); sizes in m, moduli in Pa, rates in 1/s.
constexpr double kMaxLength = 1.0e3;        // [m]
constexpr double kMaxModulus = 1.0e15;      // [Pa]
constexpr double kMaxRate = 1.0e12;         // [1/s]
constexpr double kMaxFriction = 100.0;      // [-]
constexpr double kMaxGravity = 1.0e4;       // [m/s^2] per component
constexpr double kMaxDensity = 1.0e5;       // [kg/m^3]
constexpr double kMaxVelocity = 1.0e3;      // [m/s]
constexpr double kMaxScale = 1.0e3;         // [-] a phase's factor of a [bonds] value
constexpr double kMaxAggregateFraction = 0.7;  // [-] above any random packing of convex polygons

// The kinds a key applies to.
constexpr TestKindSet kCompression = kindBit(TestKind::Compression), kBrazilian = kindBit(TestKind::Brazilian),
                      kTension = kindBit(TestKind::Tension), kBiaxial = kindBit(TestKind::Biaxial),
                      kBending = kindBit(TestKind::Bending), kTriaxial = kindBit(TestKind::Triaxial);

const ConfigKey kKeys[] = {
    // [test]
    {"test.kind", "-", {}, "",
     "the laboratory test on the rig: uniaxial compression, Brazilian splitting of a disc, three-point bending "
     "of a notched beam, direct tension, biaxial compression, triaxial compression (3D only; docs/tests.md)",
     [](P& p) -> ConfigField { return &p.test.kind; }},
    // [specimen]
    {"specimen.dimensions", "-", between(2.0, 3.0),
     "3: test.kind = \"compression\", \"biaxial\", \"triaxial\", \"brazilian\", \"tension\" or \"bending\"",
     "2: the plane model (polygons of thickness d); 3: polyhedral particles in a box or a cylinder "
     "(docs/model.md section 11; `polycrack generate` writes the specimen)",
     [](P& p) -> ConfigField { return &p.specimen.dimensions; }},
    {"specimen.shape", "-", {}, "",
     "3D outline: the box width x height x depth, or the cylinder of diameter and height (axis along y; along z, "
     "across the load, for test.kind = \"brazilian\")",
     [](P& p) -> ConfigField { return &p.specimen.shape; }, kEveryKind, kSpace},
    {"specimen.width", "m", positive(kMaxLength), "",
     "width (x) of the rectangular specimen [0, width] x [0, height]; bending: the beam's length; 3D: the box's",
     [](P& p) -> ConfigField { return &p.specimen.width; }, kCompression | kBending | kTension | kBiaxial | kTriaxial},
    {"specimen.height", "m", positive(kMaxLength), "",
     "height (y, the loading direction) of the rectangular specimen; bending: the beam's depth h; 3D: of the box or "
     "the cylinder (its length along the axis: y, or z for test.kind = \"brazilian\")",
     [](P& p) -> ConfigField { return &p.specimen.height; }, kCompression | kBending | kTension | kBiaxial | kTriaxial},
    {"specimen.diameter", "m", positive(kMaxLength), "",
     "diameter D of the Brazilian test's disc (the lattice cut to a polygon of the circle, vertices a / 4 apart); 3D: "
     "of the cylinder (a prism over a regular polygon of about pi D / a facets, at least 64)",
     [](P& p) -> ConfigField { return &p.specimen.diameter; }, kBrazilian},
    {"specimen.depth", "m", positive(kMaxLength), "", "3D box: its depth (z)",
     [](P& p) -> ConfigField { return &p.specimen.depth; }, kEveryKind, kSpace},
    {"specimen.notch_depth", "m", nonNegative(kMaxLength), "<= height - 2 x particle_size",
     "depth a0 of the bending beam's notch, cut at mid-span from the bottom face (the lattice trimmed to the "
     "notched outline; 3D: the cells of the slot removed, no bond across the mid-span plane below a0); 0 = "
     "unnotched",
     [](P& p) -> ConfigField { return &p.specimen.notchDepth; }, kBending},
    {"specimen.notch_width", "m", nonNegative(kMaxLength), "< loading.span; 3D: >= particle_size",
     "width of the bending beam's notch; 0 = one particle size",
     [](P& p) -> ConfigField { return &p.specimen.notchWidth; }, kBending},
    {"specimen.thickness", "m", positive(kMaxLength), "", "thickness d of the 2D body (out of plane)",
     [](P& p) -> ConfigField { return &p.specimen.thickness; }, kEveryKind, kPlane},
    {"specimen.outline", "m", between(-kMaxLength, kMaxLength),
     "a simple polygon of 3 to 10000 vertices; width and height, if given, must equal its bounding box",
     "outline [[x, y], ...] of any simple polygon (convex or concave); replaces width x height",
     [](P& p) -> ConfigField { return &p.specimen.outline; }, kCompression | kTension, kPlane},
    {"specimen.particle_size", "m", positive(kMaxLength),
     "<= the smaller side of the specimen (3D: the smallest extent); at most 1e7 lattice cells (3D: 4e6)",
     "nominal particle size a: cell size of the random lattice (square in 2D, cubic in 3D)",
     [](P& p) -> ConfigField { return &p.specimen.particleSize; }},
    {"specimen.disorder", "-", positive(1.0), "",
     "lattice disorder xi: side of the point sub-square (sub-cube in 3D) / a (towards 0 regular, 1 full random "
     "lattice)",
     [](P& p) -> ConfigField { return &p.specimen.disorder; }},
    {"specimen.seed", "-", atLeast(0.0), "", "seed of the random stream of the lattice points",
     [](P& p) -> ConfigField { return &p.specimen.seed; }},
    // [material]
    {"material.density", "kg/m^3", positive(kMaxDensity), "", "particle density rho",
     [](P& p) -> ConfigField { return &p.material.density; }},
    {"material.contact_stiffness", "Pa", positive(kMaxModulus), "",
     "contact stiffness k of the overlap law F_n = k d A / l",
     [](P& p) -> ConfigField { return &p.material.contactStiffness; }},
    {"material.normal_damping", "1/s", nonNegative(kMaxRate), "",
     "normal damping rate gamma_n: F = -m_red gamma_n v_n (3D default 1e4)",
     [](P& p) -> ConfigField { return &p.material.normalDamping; }},
    {"material.tangential_damping", "1/s", nonNegative(kMaxRate), "",
     "tangential damping rate gamma_t: F_t = -m_red gamma_t v_t, capped by friction (3D default 1e4)",
     [](P& p) -> ConfigField { return &p.material.tangentialDamping; }},
    {"material.friction", "-", nonNegative(kMaxFriction), "", "particle-particle Coulomb friction coefficient mu",
     [](P& p) -> ConfigField { return &p.material.friction; }},
    // [bonds]
    {"bonds.model", "-", {}, "", "cohesion between neighbours: bar lattice, beams, or none",
     [](P& p) -> ConfigField { return &p.bonds.model; }, kEveryKind, kPlane},
    {"bonds.model_3d", "-", {}, "",
     "3D: the bond on a shared face, the rigid-body-spring facet (E = E_b (2 + 3 alpha) / (4 + alpha), alpha = 0.25) "
     "or the 12-dof Timoshenko beam with the face as its section",
     [](P& p) -> ConfigField { return &p.bonds.model3d; }, kEveryKind, kSpace},
    {"bonds.stiffness", "Pa", positive(kMaxModulus), "",
     "bond modulus E_b: axial stiffness E_b A_b / L0, beams also bending E_b I_b / L0",
     [](P& p) -> ConfigField { return &p.bonds.stiffness; }},
    {"bonds.max_strain", "-", positive(1.0), "", "tensile strain eps_max at which a bond breaks",
     [](P& p) -> ConfigField { return &p.bonds.maxStrain; }},
    {"bonds.max_rotation", "rad", positive(std::numbers::pi), "", "end rotation th_max in the beam break rule",
     [](P& p) -> ConfigField { return &p.bonds.maxRotation; }},
    {"bonds.damping", "1/s", nonNegative(kMaxRate), "", "bond axial damping rate c: F = m_red c dL/dt",
     [](P& p) -> ConfigField { return &p.bonds.damping; }},
    {"bonds.beam_theory", "-", {}, "",
     "beam element: shear-flexible Timoshenko, or Euler-Bernoulli (Timoshenko with Phi = 0)",
     [](P& p) -> ConfigField { return &p.bonds.beamTheory; }},
    {"bonds.poisson_ratio", "-", {-1.0, false, 0.5, true}, "",
     "Poisson's ratio nu_b of the bond material: shear modulus G_b = E_b / (2 (1 + nu_b)) of Timoshenko beams",
     [](P& p) -> ConfigField { return &p.bonds.poissonRatio; }},
    {"bonds.shear_factor", "-", positive(1.0), "",
     "shear correction kappa of Timoshenko beams, shear area kappa A_b (5/6: rectangular section); "
     "Phi = 12 E_b I_b / (kappa G_b A_b L0^2)",
     [](P& p) -> ConfigField { return &p.bonds.shearFactor; }},
    {"bonds.failure", "-", {}, "\"surface\": in 2D bonds.model = \"beam\"",
     "how a bond fails: the paper's rule (breaks at once at max_strain, max_rotation; in 3D extended by torsion), "
     "or the failure surface (the keys below; softens with its fracture energy, docs/model.md sections 3 and 12)",
     [](P& p) -> ConfigField { return &p.bonds.failure; }},
    {"bonds.tensile_strength", "Pa", positive(kMaxModulus), "",
     "surface: the bonds' tensile strength f_t, normal traction at failure in pure tension",
     [](P& p) -> ConfigField { return &p.bonds.surface.tensileStrength; }},
    {"bonds.shear_strength", "Pa", positive(kMaxModulus), "",
     "surface: cohesion s, the shear traction at failure without normal traction",
     [](P& p) -> ConfigField { return &p.bonds.surface.shearStrength; }},
    {"bonds.friction_slope", "-", nonNegative(kMaxFriction), "",
     "surface: Mohr-Coulomb slope mu, the rise of the shear strength per unit compression (tan of the friction "
     "angle)",
     [](P& p) -> ConfigField { return &p.bonds.surface.frictionSlope; }},
    {"bonds.compressive_strength", "Pa", positive(kMaxModulus), "",
     "surface: the cap sigma_c on the normal compression across a bond",
     [](P& p) -> ConfigField { return &p.bonds.surface.compressiveStrength; }},
    {"bonds.fracture_energy", "N/m", positive(kMaxModulus), "",
     "surface: fracture energy G_F, energy per face area of full separation in pure tension (crack band by L0)",
     [](P& p) -> ConfigField { return &p.bonds.surface.fractureEnergy; }},
    {"bonds.stiffness_ratio", "-", positive(kMaxScale), "",
     "surface: shear-to-normal stiffness ratio alpha of the tractions, t_T = alpha E_b eps_T",
     [](P& p) -> ConfigField { return &p.bonds.surface.stiffnessRatio; }, kEveryKind, kPlane},
    {"bonds.broken_residual", "-", {0.0, false, 1.0, false}, "",
     "surface: a softening bond breaks (and counts as broken) once it carries at most this fraction of its "
     "peak, (1 - d) lambda_max",
     [](P& p) -> ConfigField { return &p.bonds.surface.brokenResidual; }},
    // [mesostructure] (docs/model.md, "Mesostructure"); area_fraction = 0 is the homogeneous lattice
    {"mesostructure.area_fraction", "-", between(0.0, kMaxAggregateFraction),
     "the take-and-place must place it (about 0.6 at min_gap = 0.1 min_size, 0.35 at 0.5; docs/model.md)",
     "area of the aggregates / area of the specimen (concrete: 0.3-0.45); 0 = no aggregates, a homogeneous lattice",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.areaFraction; }, kEveryKind, kPlane},
    {"mesostructure.min_size", "m", positive(kMaxLength), ">= specimen.particle_size and <= max_size",
     "smallest sieve size D_min of the aggregates (their least width); the finer fraction is part of the mortar",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.minSize; }, kEveryKind, kPlane},
    {"mesostructure.max_size", "m", positive(kMaxLength), ">= min_size",
     "largest sieve size D_max of the aggregates",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.maxSize; }, kEveryKind, kPlane},
    {"mesostructure.fuller_exponent", "-", positive(1.0), "",
     "exponent n of the Fuller curve: the aggregate area with sieve size below D is (D^n - D_min^n) / (D_max^n - "
     "D_min^n)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.fullerExponent; }, kEveryKind, kPlane},
    {"mesostructure.elongation", "-", between(1.0, 4.0), "",
     "largest axis ratio of an aggregate; each draws its ratio uniformly in [1, elongation]",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.elongation; }, kEveryKind, kPlane},
    {"mesostructure.angularity", "-", between(0.0, 1.0), "",
     "0: rounded aggregates (16 regular vertices), 1: angular ones (5 vertices, random angles and radii)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.angularity; }, kEveryKind, kPlane},
    {"mesostructure.min_gap", "m", positive(kMaxLength), "",
     "least distance between two aggregates and between an aggregate and the outline (the packing limit falls with "
     "min_gap / min_size)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.minGap; }, kEveryKind, kPlane},
    {"mesostructure.seed", "-", atLeast(0.0), "", "seed of the random stream of the aggregates' shapes and places",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.seed; }, kEveryKind, kPlane},
    {"mesostructure.sliver_area", "-", between(0.0, 0.5), "",
     "pieces of the cut along the aggregates smaller than this x specimen.particle_size^2 join a neighbouring piece "
     "of their cell where the union is convex, taking its phase; 0 = keep every piece",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.sliverArea; }, kEveryKind, kPlane},
    {"mesostructure.aggregate_stiffness", "-", positive(kMaxScale), "",
     "bonds inside an aggregate: E_b = this x bonds.stiffness",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.aggregate.stiffness; }, kEveryKind, kPlane},
    {"mesostructure.aggregate_strength", "-", positive(kMaxScale), "",
     "bonds inside an aggregate: break strain and rotation = this x bonds.max_strain, bonds.max_rotation",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.aggregate.strength; }, kEveryKind, kPlane},
    {"mesostructure.aggregate_shear_flexibility", "-", positive(kMaxScale), "",
     "bonds inside an aggregate: E_b / (kappa G_b) = this x 2 (1 + bonds.poisson_ratio) / bonds.shear_factor "
     "(Timoshenko beams)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.aggregate.shearFlexibility; }, kEveryKind, kPlane},
    {"mesostructure.mortar_stiffness", "-", positive(kMaxScale), "",
     "bonds in the mortar: E_b = this x bonds.stiffness (also without aggregates)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.mortar.stiffness; }, kEveryKind, kPlane},
    {"mesostructure.mortar_strength", "-", positive(kMaxScale), "",
     "bonds in the mortar: break strain and rotation = this x bonds.max_strain, bonds.max_rotation",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.mortar.strength; }, kEveryKind, kPlane},
    {"mesostructure.mortar_shear_flexibility", "-", positive(kMaxScale), "",
     "bonds in the mortar: E_b / (kappa G_b) = this x 2 (1 + bonds.poisson_ratio) / bonds.shear_factor",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.mortar.shearFlexibility; }, kEveryKind, kPlane},
    {"mesostructure.interface_stiffness", "-", positive(kMaxScale), "",
     "bonds across an aggregate's boundary (the interfacial transition zone): E_b = this x bonds.stiffness",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.interface.stiffness; }, kEveryKind, kPlane},
    {"mesostructure.interface_strength", "-", positive(kMaxScale), "",
     "interface bonds: break strain and rotation = this x bonds.max_strain, bonds.max_rotation",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.interface.strength; }, kEveryKind, kPlane},
    {"mesostructure.interface_shear_flexibility", "-", positive(kMaxScale), "",
     "interface bonds: E_b / (kappa G_b) = this x 2 (1 + bonds.poisson_ratio) / bonds.shear_factor",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.interface.shearFlexibility; }, kEveryKind, kPlane},
    {"mesostructure.strength_spread", "-", between(0.0, 1.0), "",
     "coefficient of variation of a random multiplier (mean 1) of every bond's break strain and rotation, or of "
     "its failure surface (bonds.failure = \"surface\"; in 3D under the surface only); 0 = none (also without "
     "aggregates)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.strengthSpread; }, kEveryKind, kBothDimensions},
    {"mesostructure.strength_distribution", "-", {}, "",
     "law of the strength multiplier: Weibull of mean 1, or Gaussian 1 + spread Z truncated to > 0",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.strengthDistribution; }, kEveryKind, kBothDimensions},
    {"mesostructure.strength_seed", "-", atLeast(0.0), "", "seed of the strength multipliers' stream (bond order)",
     [](P& p) -> ConfigField { return &p.specimen.mesostructure.strengthSeed; }, kEveryKind, kBothDimensions},
    // [loading]
    {"loading.velocity", "m/s", positive(kMaxVelocity), "",
     "speed of the moving body: the upper platen or strip (down), the loading nose (down), the upper grip (up)",
     [](P& p) -> ConfigField { return &p.loading.velocity; }},
    {"loading.platen_friction", "-", nonNegative(kMaxFriction), "",
     "platen-particle Coulomb friction coefficient (and of the strips, the supports and the nose)",
     [](P& p) -> ConfigField { return &p.loading.platenFriction; },
     kCompression | kBrazilian | kBending | kBiaxial | kTriaxial},
    {"loading.platen_shear_stiffness", "Pa", nonNegative(kMaxModulus), "",
     "tangential spring k_s of a particle-platen contact, F_t = -k_s d xi capped by mu F_n (static friction); "
     "0 = the paper's viscous, Coulomb-capped law",
     [](P& p) -> ConfigField { return &p.loading.platenShearStiffness; },
     kCompression | kBrazilian | kBending | kBiaxial | kTriaxial},
    {"loading.strip_width", "m", nonNegative(kMaxLength), "< the disc's diameter",
     "width b of the Brazilian test's flat loading strips; 0 = D / 15 (EN 12390-6: 10 mm on a 150 mm cylinder)",
     [](P& p) -> ConfigField { return &p.loading.stripWidth; }, kBrazilian},
    {"loading.grip_length", "m", nonNegative(kMaxLength), "< half the specimen height",
     "depth of the end zones that the tension test's grips hold (glued); 0 = 2 x particle_size",
     [](P& p) -> ConfigField { return &p.loading.gripLength; }, kTension},
    {"loading.stress_ratio", "-", between(0.0, 1.0), "not together with loading.lateral_pressure",
     "biaxial: the lateral platens hold the lateral compressive stress at this fraction of the axial one "
     "(proportional loading, Kupfer et al. 1969); 0 = uniaxial; triaxial: sigma_x / sigma_y (and sigma_z / sigma_y "
     "unless loading.stress_ratio_z is given)",
     [](P& p) -> ConfigField { return &p.loading.stressRatio; }, kBiaxial | kTriaxial},
    {"loading.stress_ratio_z", "-", between(0.0, 1.0), "not together with loading.lateral_pressure; not given: = loading.stress_ratio",
     "triaxial: the z platens hold sigma_z at this fraction of the axial stress sigma_y (the path sigma_y : sigma_x "
     ": sigma_z = 1 : stress_ratio : stress_ratio_z)",
     [](P& p) -> ConfigField { return &p.loading.stressRatioZ; }, kTriaxial, kSpace},
    {"loading.lateral_pressure", "Pa", nonNegative(kMaxModulus), "not together with loading.stress_ratio",
     "biaxial: a constant lateral compressive stress on x; triaxial: on x and z; reached before the axial loading "
     "starts",
     [](P& p) -> ConfigField { return &p.loading.lateralPressure; }, kBiaxial | kTriaxial},
    {"loading.span", "m", nonNegative(kMaxLength), "<= specimen.width",
     "bending: the distance S of the two supports, centred on the notch; 0 = 0.8 x specimen.width",
     [](P& p) -> ConfigField { return &p.loading.span; }, kBending},
    {"loading.roller_radius", "m", nonNegative(kMaxLength), "",
     "bending: the radius of the supports and of the loading nose (rigid half-cylinders); 0 = 2 x particle_size "
     "(3D: flat strips one particle size wide)",
     [](P& p) -> ConfigField { return &p.loading.rollerRadius; }, kBending, kPlane},
    {"loading.displacement_path", "m", nonNegative(kMaxLength), "each target <= run.max_displacement",
     "travel targets [d1, d2, ...] of the moving body, reached in turn at loading.velocity (a target below the "
     "travel unloads); after the last the test loads on to its end; the biaxial test's servos keep their law",
     [](P& p) -> ConfigField { return &p.loading.displacementPath; }, kEveryKind, kPlane},
    // [world]
    {"world.gravity", "m/s^2", between(-kMaxGravity, kMaxGravity), "[0, 0] for test.kind = \"tension\"",
     "gravitational acceleration [gx, gy]",
     [](P& p) -> ConfigField { return &p.world.gravity; }, kEveryKind, kPlane},
    // [run]
    {"run.time_step_safety", "-", positive(1.0), "",
     "safety factor c of the time step: dt = c times the stability limit of the bound on the highest frequency",
     [](P& p) -> ConfigField { return &p.run.timeStepSafety; }},
    {"run.mass_scaling", "-", {0.0, true, 1.0, false}, "",
     "particles whose stability limit is below this fraction of the median limit get the mass (and polar inertia) "
     "that lifts them to it; 0 = off",
     [](P& p) -> ConfigField { return &p.run.massScaling; }},
    {"run.end_load_fraction", "-", {0.0, false, 1.0, false}, "",
     "after the peak, stop when the load falls below this fraction of the peak load",
     [](P& p) -> ConfigField { return &p.run.endLoadFraction; }},
    {"run.max_displacement", "m", positive(kMaxLength), "", "stop when the moving body has travelled this far",
     [](P& p) -> ConfigField { return &p.run.maxDisplacement; }},
    {"run.max_strain", "-", between(0.0, 1.0), "",
     "a run that has not peaked (no row's load below 0.7 of the largest before it) stops when the moving body's travel "
     "reaches this x specimen height (end_reason \"no_peak_by_max_strain\"); 0 = the test's own: 0.01 for a "
     "confined biaxial or triaxial test, none for the others",
     [](P& p) -> ConfigField { return &p.run.maxStrain; }},
    {"run.max_steps", "-", atLeast(1.0), "", "stop after this many time steps",
     [](P& p) -> ConfigField { return &p.run.maxSteps; }},
    {"run.threads", "-", between(0.0, 1024.0), "", "worker threads, 0 = OpenMP default (--threads overrides)",
     [](P& p) -> ConfigField { return &p.run.threads; }},
    // [output]
    {"output.every", "time steps", atLeast(1.0), "", "one row of series.csv every this many time steps",
     [](P& p) -> ConfigField { return &p.output.every; }},
    {"output.vtk_every", "output rows", atLeast(0.0), "", "a VTK frame every this many series rows, 0 = none",
     [](P& p) -> ConfigField { return &p.output.vtkEvery; }},
    {"output.checkpoint_every", "output rows", atLeast(0.0), "",
     "a checkpoint every this many series rows, 0 = none",
     [](P& p) -> ConfigField { return &p.output.checkpointEvery; }},
    // [analysis]
    {"analysis.rve_radius", "m", nonNegative(kMaxLength), "< half the smaller side of the specimen",
     "radius r of the representative volume element of the stress/strain fields, 0 = 4 x particle_size",
     [](P& p) -> ConfigField { return &p.analysis.rveRadius; }, kEveryKind, kPlane},
    // [emission]
    {"emission.cluster_distance", "particle sizes", positive(1.0e3), "",
     "r_c: a break joins the acoustic-emission event of an earlier break at most r_c particle sizes away and "
     "at most r_c particle_size / (crack_speed_fraction v_s) earlier (docs/emission.md)",
     [](P& p) -> ConfigField { return &p.emission.clusterDistance; }, kEveryKind, kPlane},
    {"emission.crack_speed_fraction", "-", {0.0, false, 1.0, true}, "",
     "the speed of a crack across r_c as a fraction of the shear wave speed v_s (docs/emission.md)",
     [](P& p) -> ConfigField { return &p.emission.crackSpeedFraction; }, kEveryKind, kPlane},
    {"emission.shear_wave_speed", "m/s", nonNegative(1.0e5), "",
     "v_s of the clustering's time window, 0 = sqrt(E_b / (2 (1 + 0.2) rho)) from bonds.stiffness and "
     "material.density",
     [](P& p) -> ConfigField { return &p.emission.shearWaveSpeed; }, kEveryKind, kPlane},
    {"emission.b_window", "events", atLeast(10.0), "",
     "the b-value's sliding window: the last this many closed events (docs/emission.md)",
     [](P& p) -> ConfigField { return &p.emission.bWindow; }, kEveryKind, kPlane},
};

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::string intervalText(const ConfigRange& r) {
  const bool lowerBounded = r.lower > -kInf, upperBounded = r.upper < kInf;
  const std::string lower = formatBound(r.lower), upper = formatBound(r.upper);
  if (lowerBounded && upperBounded) {
    return std::string(r.lowerIncluded ? "[" : "(") + lower + ", " + upper + (r.upperIncluded ? "]" : ")");
  }
  if (lowerBounded) return std::string(r.lowerIncluded ? ">= " : "> ") + lower;
  if (upperBounded) return std::string(r.upperIncluded ? "<= " : "< ") + upper;
  return "any finite number";
}

// The names of an enum key's values, quoted, joined by `separator`: "\"bar\" | \"beam\" | \"none\"".
template <class Enum>
std::string enumNames(const Enum* field, const char* separator) {
  std::string names;
  for (const NamedValue<Enum>& named : namedValues(field)) {
    names.append(names.empty() ? "\"" : std::string(separator) + "\"").append(named.name).append("\"");
  }
  return names;
}

std::string formatPoint(Vec2 v) {
  std::string text = "[";
  text.append(formatTomlFloat(v.x)).append(", ").append(formatTomlFloat(v.y)).append("]");
  return text;
}

}  // namespace

std::string formatBound(double bound) {
  if (std::abs(bound) < 1.0e7 && bound == std::floor(bound)) return std::to_string(static_cast<long long>(bound));
  return formatRoundTrip(bound);
}

std::span<const ConfigKey> configKeys() { return kKeys; }

bool ConfigKey::appliesTo(const SimulationParameters& p) const {
  if (!appliesToDimensions(p.specimen.dimensions)) return false;
  if (p.specimen.dimensions == 3 && section() == "specimen") {
    return appliesToShape(p.specimen.shape) && (!bendingOnly() || appliesTo(p.test.kind));
  }
  return appliesTo(p.test.kind);
}

bool ConfigKey::appliesToShape(SpecimenShape shape) const {
  const bool cylinder = shape == SpecimenShape::Cylinder;
  if (name == "specimen.diameter") return cylinder;
  if (name == "specimen.width" || name == "specimen.depth") return !cylinder;
  return true;
}

const ConfigKey* findConfigKey(std::string_view name) {
  for (const ConfigKey& key : kKeys) {
    if (key.name == name) return &key;
  }
  return nullptr;
}

std::vector<std::string_view> configSections() {
  std::vector<std::string_view> sections;
  for (const ConfigKey& key : kKeys) {
    if (sections.empty() || sections.back() != key.section()) sections.push_back(key.section());
  }
  return sections;
}

ConfigField readField(const ConfigKey& key, const SimulationParameters& parameters) {
  // The accessor only forms a pointer; callers of readField read through it and never write.
  return key.field(const_cast<SimulationParameters&>(parameters));
}

std::string rangeText(const ConfigKey& key) {
  SimulationParameters probe;
  std::string text = std::visit(
      Overloaded{
          [&](double*) { return intervalText(key.range); },
          [&](std::int64_t*) { return intervalText(key.range) + " (integer)"; },
          [&](std::uint64_t*) { return intervalText(key.range) + " (integer)"; },
          [&](int*) { return intervalText(key.range) + " (integer)"; },
          [&]<class Enum>(Enum* field) requires std::is_enum_v<Enum> { return enumNames(field, " | "); },
          [&](Vec2*) { return "each component " + intervalText(key.range); },
          [&](std::vector<Vec2>*) { return "coordinates " + intervalText(key.range); },
          [&](std::vector<double>*) { return "each " + intervalText(key.range); },
      },
      key.field(probe));
  if (!key.rule.empty()) text += "; " + std::string(key.rule);
  return text;
}

std::string expectedText(const ConfigKey& key) {
  SimulationParameters probe;
  const std::string unit = std::string("(").append(key.unit).append(")");
  return std::visit(Overloaded{
                        [&](double*) { return "a number " + unit; },
                        [&](std::int64_t*) { return "an integer " + unit; },
                        [&](std::uint64_t*) { return "an integer " + unit; },
                        [&](int*) { return "an integer " + unit; },
                        [&]<class Enum>(Enum* field) requires std::is_enum_v<Enum> {
                          return "a string, one of " + enumNames(field, ", ");
                        },
                        [&](Vec2*) { return "an array [x, y] of two numbers " + unit; },
                        [&](std::vector<Vec2>*) { return "an array of points [[x, y], ...] " + unit; },
                        [&](std::vector<double>*) { return "an array of numbers [a, b, ...] " + unit; },
                    },
                    key.field(probe));
}

std::string formatKeyValue(const ConfigKey& key, const SimulationParameters& parameters) {
  return std::visit(Overloaded{
                        [](const double* v) { return formatTomlFloat(*v); },
                        [](const std::int64_t* v) { return std::to_string(*v); },
                        [](const std::uint64_t* v) { return std::to_string(*v); },
                        [](const int* v) { return std::to_string(*v); },
                        []<class Enum>(const Enum* v) requires std::is_enum_v<Enum> {
                          return std::string("\"").append(valueName(*v)).append("\"");
                        },
                        [](const Vec2* v) { return formatPoint(*v); },
                        [](const std::vector<Vec2>* v) {
                          std::string text = "[";
                          for (std::size_t i = 0; i < v->size(); ++i) text += (i ? ", " : "") + formatPoint((*v)[i]);
                          return text + "]";
                        },
                        [](const std::vector<double>* v) {
                          std::string text = "[";
                          for (std::size_t i = 0; i < v->size(); ++i) text += (i ? ", " : "") + formatTomlFloat((*v)[i]);
                          return text + "]";
                        },
                    },
                    readField(key, parameters));
}

std::string defaultText(const ConfigKey& key) {
  const SimulationParameters defaults;
  const ConfigField field = readField(key, defaults);
  if (std::holds_alternative<std::vector<Vec2>*>(field) || std::holds_alternative<std::vector<double>*>(field)) {
    return "none";
  }
  return formatKeyValue(key, defaults);
}

std::string formatTomlFloat(double value) {
  std::string text = formatRoundTrip(value);
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

}  // namespace polycrack
