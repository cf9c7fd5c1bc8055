#pragma once
// The compression test of a 3D specimen (docs/tests.md, docs/model.md section 12, "The compression
// test in 3D"): the polyhedral box or cylinder (specimen3d/) between two platens, boxes of
// infinite mass three specimen widths wide and half a height thick (sim3d/ RigBody3DSpec), the
// lower one fixed, the upper one moving down at loading.velocity; with test.kind = "biaxial" or
// "triaxial" the same test of the box with servo platens on its x (and z) faces besides
// (experiments3d/multiaxial3d) and the channels stress_x_Pa, stress_z_Pa; with test.kind =
// "brazilian" the cylinder lying along z between two strips along its generatrix (docs/tests.md,
// "Brazilian splitting in 3D"), the plane Brazilian test's channels; with "tension" the box or
// cylinder whose end zones are glued to two grips (sim3d/ RigBody3DSpec::gripped), the lower one
// fixed, the upper one moving up, the plane tension test's channels; with "bending" the notched
// prism on two supports under a nose (experiments3d/bending3d, docs/tests.md "Bending in 3D"),
// the plane bending test's channels; run in output intervals by the run policy every test shares
// (experiments/test_run.hpp: the peak, the collapse, the tension test's separation of its grips,
// the strain limit, max_displacement, max_steps), with the stability guards of the plane rig
// (non-finite state, runaway kinetic energy, an overlap deeper than a quarter of the smaller
// particle). Its channels are the plane compression test's where they mean the same
// (experiments/channels.hpp),
// the lateral gauges along x and z beside their mean. No I/O: the run layer writes what this
// records.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/analysis/bond_connectivity.hpp"
#include "polycrack/experiments/test_run.hpp"
#include "polycrack/experiments3d/bending3d.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/model/series.hpp"
#include "polycrack/sim3d/system3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {

namespace channel {
// The 3D compression test: the lateral band gauges along x and z (strain_lat is their mean).
inline constexpr const char* kStrainLatX = "strain_lat_x";
inline constexpr const char* kStrainLatZ = "strain_lat_z";
// Under the failure surface: the bonds that have reached it (d > 0), broken or not.
inline constexpr const char* kDamagedBonds = "damaged_bonds";
}  // namespace channel

// The 3D model's parameters of a config (SI units): material.* for the contact law between
// particles and against the platens, bonds.model_3d with bonds.stiffness (E0), the break limits
// (bonds.max_strain; bonds.max_rotation for bending and twist), bonds.damping, the Timoshenko
// beam's bonds.poisson_ratio and bonds.shear_factor (0 for bonds.beam_theory =
// "euler_bernoulli"), run.time_step_safety, run.threads.
System3DParameters system3DParameters(const SimulationParameters& parameters);

// The two platens on the specimen's faces y = lo.y and y = hi.y, named lower_platen and
// upper_platen (axes +y and -y, into the specimen): the contact law of material.* with the tangential spring k_s = 
// loading.platen_shear_stiffness times the particle size a [N/m] (the plane law's k_s d with the
// contact's depth d taken as a), loading.platen_friction.
std::vector<RigBody3DSpec> compressionPlatens3D(const SimulationParameters& parameters, const Specimen3D& specimen);

// The channels of the 3D compression test, in column order.
std::vector<Channel> compression3DChannels();
// The channels of the 3D Brazilian test, the plane test's (experiments/brazilian brazilianChannels)
// in its order: time_s, displacement_m, load_N, stress_Pa = 2 P / (pi D L), broken_bars,
// kinetic_energy_J, contacts, step, load_upper_N, load_lower_N, sigma_xx_centre_Pa.
std::vector<Channel> brazilian3DChannels();
// The channels of the 3D tension test: the plane test's (experiments/tension tensionChannels) in
// its order: time_s, displacement_m, load_N, stress_Pa = P / A, strain_nominal, broken_bars,
// kinetic_energy_J, contacts, step, load_upper_N, load_lower_N; then strain_long, the band gauge
// between the free length's quarter points.
std::vector<Channel> tension3DChannels();
// The channels of the 3D test of `kind`: the compression's, then for biaxial and triaxial the
// lateral stresses stress_x_Pa and stress_z_Pa; the Brazilian and the tension test's own; the
// bending test's the plane one's (experiments/bending bendingChannels: time_s, displacement_m,
// load_N, stress_Pa = 3 P S / (2 b (h - a0)^2), deflection_m, cmod_m, broken_bars,
// kinetic_energy_J, contacts, step, load_nose_N, load_supports_N); then under the failure surface
// damaged_bonds.
std::vector<Channel> rig3DChannels(TestKind kind, BondFailure failure = BondFailure::Paper);
// The Brazilian test's strips on the cylinder lying along z (specimen3d/outline CylinderAxis::Z),
// named lower_strip and upper_strip (indices kLowerPlaten3D, kUpperPlaten3D; axes +y and -y):
// boxes loading.strip_width b wide (experiments/brazilian stripWidth: D / 15 when 0) about the
// loaded diameter x = D / 2, D / 4 deep, as long as the cylinder (z), their faces on its lowest
// and highest generatrix; the contact law, friction and upper velocity of compressionPlatens3D.
std::vector<RigBody3DSpec> brazilianStrips3D(const SimulationParameters& parameters, const Specimen3D& specimen);
// The tension test's grips, named lower_grip and upper_grip (indices kLowerPlaten3D,
// kUpperPlaten3D): each grips the particles whose initial centroid lies within
// loading.grip_length g (experiments/tension gripLength: 2 a when 0) of its end face; their jaws
// are boxes g deep outside the specimen, as wide and deep as it (they touch only the particles
// they hold), with the platens' contact law; the upper one moves up at loading.velocity. Throws
// SpecimenError when a grip holds no particle.
std::vector<RigBody3DSpec> tensionGrips3D(const SimulationParameters& parameters, const Specimen3D& specimen);
// The bodies of the 3D test of parameters.test.kind: compressionPlatens3D, the multiaxial rig
// (experiments3d/multiaxial3d multiaxialPlatens3D), brazilianStrips3D, tensionGrips3D or the
// bending rig (experiments3d/bending3d bendingRig3D).
std::vector<RigBody3DSpec> rigBodies3D(const SimulationParameters& parameters, const Specimen3D& specimen);

// A bond broken in the run, with the test's load at its step.
struct Break3DRecord {
  std::uint32_t bond = 0;
  std::int64_t step = 0;
  double time = 0.0;  // [s]
  double load = 0.0;  // [N], the mean of the platens' forces at the end of the step
};

class Compression3DTest final : public TestRun {
 public:
  static constexpr double kMaxKineticEnergyRatio = 10.0;  // as the plane rig's guard
  static constexpr double kMaxOverlapFraction = 0.25;     // of the smaller particle's volume, as the plane's area

  // The System of the specimen with its platens, dt from timeStep3D, the forces of the start and
  // the servos' first velocities.
  // `specimen` must outlive the test.
  Compression3DTest(const SimulationParameters& parameters, const Specimen3D& specimen);

  bool advance() override;
  const SimulationParameters& parameters() const override { return parameters_; }
  // test.kind: "compression", "biaxial", "triaxial", "brazilian", "tension", "bending"
  const char* kind() const override;
  int dimensions() const override { return 3; }
  TestCounts counts() const override;
  EndReason endReason() const override { return endReason_; }
  const InstabilityReport& instability() const override { return instability_; }
  const Series& series() const override { return series_; }
  std::size_t peakRow() const override { return watch_.peakRow; }
  bool peaked() const override { return watch_.peaked; }
  double progress() const override;

  const System3D& system() const { return system_; }
  const Specimen3D& specimen() const { return specimen_; }
  const std::vector<Break3DRecord>& breaks() const { return breaks_; }
  // Each particle's orientation at the start (principal frame to world), for the frames' rigid
  // placement of the specimen's cells.
  const std::vector<Quaternion>& initialOrientation() const { return initialOrientation_; }
  double specimenHeight() const { return height_; }
  double loadedArea() const { return area_; }  // the cross-section, outline volume / height [m^2]
  bool brazilian() const { return parameters_.test.kind == TestKind::Brazilian; }
  bool tension() const { return parameters_.test.kind == TestKind::Tension; }
  bool bending() const { return parameters_.test.kind == TestKind::Bending; }
  // The bending test (0 in the others): the span S, the ligament h - a0 and the prism's width b [m].
  double span() const { return span_; }
  double ligament() const { return ligament_; }
  double beamWidth() const { return beamWidth_; }
  const CrackMouthGauge3D& crackMouthGauge() const { return mouth_; }
  // The bending test's fracture energy of the rows so far (RILEM 50-FMC, experiments/bending
  // fractureEnergy): G_F = W / (b (h - a0)), W the work of load_N over deflection_m [J/m^2];
  // `tail` receives the estimate of the work beyond the last row over the same area.
  double fractureEnergy(double* tail) const;
  // The tension test: the length between the grips' zones, H - 2 g [m] (0 in the other tests).
  double freeLength() const { return freeLength_; }
  // The Brazilian test: the bonds whose face centroid lies in the central half of the loaded
  // diameter's height (|y - D/2| < D/4) and whose cells' centroids lie on either side of the plane
  // x = D/2, where sigma_xx_centre_Pa sums their force across it (none in the other tests).
  const std::vector<std::uint32_t>& centreBonds() const { return centreBonds_; }
  // The strain limit [-]: run.max_strain; 0 = the test's own: the plane biaxial test's
  // kConfinedMaxStrain under a confinement (experiments3d/multiaxial3d confined3D), none without.
  double maxStrain() const;

  // Checkpoints (TestRun): the System's state and the step's workspace that a resume needs
  // (sim3d/system3d saveSystem3DState), the series, the peak, the end, the instability, the
  // breaks and the bodies' work, in one section "TS3D".
  std::uint64_t modelFingerprint() const override;  // sim3d/system3d system3DFingerprint
  void saveState(BinaryWriter& out) const override;
  void loadState(BinaryReader& in) override;

 private:
  bool checkStability();
  // Appends the row in row_, then the servos' start, the peak and the end of the run policy:
  // whether the run goes on.
  bool endRow();
  // Under loading.lateral_pressure (biaxial, triaxial): once the last row's lateral stresses are
  // within BiaxialExperiment::kConfinementTolerance of it, the upper platen starts at
  // loading.velocity (its velocity is the state's: a resume continues where the run was).
  void startAxialLoading();
  // The tension test's end: no chain of intact bonds joins the particles of the two grips
  // (analysis/bond_connectivity, as the plane tension test's); false in the other tests.
  bool separated() const;
  EndLimits endLimits() const;
  double kineticEnergy() const;
  // The Brazilian test's sigma_xx_centre_Pa: the x force that the intact centreBonds transmit
  // across the plane x = D/2 (tension positive) over the band's section D/2 x L [Pa].
  double centreStress() const;

  SimulationParameters parameters_;
  const Specimen3D& specimen_;
  System3D system_;
  Series series_;
  double height_ = 0.0, area_ = 0.0;  // [m], [m^2]
  double upperStart_ = 0.0;           // the upper platen's initial y [m]
  // Band gauges (analysis/gauges in 3D): the particles whose initial centroid lies within `band`
  // of each face of the bounding box, and the initial distances between the opposite bands' means.
  std::vector<std::uint32_t> bands_[6];  // -x, +x, -y, +y, -z, +z
  Vec3 gaugeLength_;                      // [m]
  Vec3 lateralArea_;                      // the faces the x and z platens press [m^2] (y: unused)
  // The Brazilian test: the bonds across the loaded diameter's central half, +1 where the bond's
  // second cell lies on the +x side (the force on it is the pull across the plane) and -1 where
  // its first does; the band's section [m^2].
  std::vector<std::uint32_t> centreBonds_;
  std::vector<double> centreSide_;
  double centreArea_ = 0.0;
  // The tension test: the free length, and the gauge bands (particles within a of the free
  // length's quarter points) and their initial distance [m].
  double freeLength_ = 0.0;
  std::vector<std::uint32_t> tensionBands_[2];
  double tensionGaugeLength_ = 0.0;
  // The bending test: S, h - a0, b [m] and the crack mouth gauge.
  double span_ = 0.0, ligament_ = 0.0, beamWidth_ = 0.0;
  CrackMouthGauge3D mouth_;
  std::vector<Quaternion> initialOrientation_;
  // state
  PeakWatch watch_;
  EndReason endReason_ = EndReason::Running;
  InstabilityReport instability_;
  std::vector<Break3DRecord> breaks_;
  double bodyWork_ = 0.0;  // [J]
  static constexpr std::size_t kMaxBodies = 6;  // the triaxial rig's
  // scratch of advance() and separated()
  std::vector<double> row_;
  mutable BondConnectivity connectivity_;
};

}  // namespace polycrack
