#pragma once
// Biaxial compression (Kupfer, Hilsdorf & Ruesch 1969; docs/tests.md): a rectangle between four
// platens. The lower one is fixed, the upper one moves down at loading.velocity; the two lateral
// ones are servos on their axial force (model/body.hpp) that hold the lateral compressive stress
// at loading.stress_ratio times the axial one (proportional loading; 0 = uniaxial, the lateral
// platens then follow the specimen without pushing) or at a constant loading.lateral_pressure,
// reached before the axial loading starts. The strength is the peak axial stress.
#include <vector>

#include "polycrack/analysis/gauges.hpp"
#include "polycrack/experiments/experiment.hpp"

namespace polycrack {

// time_s, displacement_m (the upper platen's travel), load_N (the axial platens' mean,
// compression positive), stress_Pa (load / (w d)), stress_lat_Pa (the lateral platens' mean load
// / (h d)), strain_long, strain_lat (band gauges, tension positive), broken_bars,
// kinetic_energy_J, contacts, step, load_upper_N, load_lower_N, load_left_N, load_right_N.
std::vector<Channel> biaxialChannels();

// The settings of a confining platen's servo (model/body.hpp), shared by the plane biaxial test and
// the 3D rig (experiments3d/multiaxial3d): against a specimen of axial stiffness `stiffness` k
// [N/m] across the platen (E A / L), the force relaxes with tau = a quarter of the time an elastic
// wave of speed sqrt(E / rho) needs to cross the specimen's extent `crossing` L [m] along the
// platen's axis, G = 1 / (k tau) (servoGain); the filter takes tau / 20, the speed cap is a hundred
// times the loading speed `loadingVelocity` [m/s]. `modulus` E [Pa], `density` rho [kg/m^3]. Why
// it is stable: the platen, the specimen's spring and the filter make the second-order loop
// tau_f tau s^2 + tau s + 1 = 0 (F' = k v, v = G (target - F_f), F_f' = (F - F_f) / tau_f), of
// damping ratio zeta = sqrt(tau / tau_f) / 2 = 2.2: overdamped, it reaches its target without
// overshoot; a specimen softer than E (the lattice's modulus is below its bonds', cracks) lowers
// k G and raises zeta further. Its update once per step stays stable as long as the filter's blend
// min(dt / tau_f, 1) <= 1 and the loop's gain per step dt k G = dt / tau is far below 1 (tau is some
// forty steps of the plane rig at a = 4 mm). Target, follow and ratio are left to the caller.
ServoControl confiningServo(double stiffness, double crossing, double modulus, double density, double loadingVelocity);

class BiaxialExperiment : public Experiment {
 public:
  static constexpr const char* kLowerPlaten = "lower_platen";
  static constexpr const char* kUpperPlaten = "upper_platen";
  static constexpr const char* kLeftPlaten = "left_platen";
  static constexpr const char* kRightPlaten = "right_platen";
  // The confinement counts as reached when the lateral stress of a row is within this fraction
  // of loading.lateral_pressure.
  static constexpr double kConfinementTolerance = 0.005;
  // The strain limit of a confined run (LabTest::maxStrain): a run that has not peaked by 1 %
  // axial strain ends there. Kupfer et al. 1969 measured the axial strain at the biaxial peak at
  // 2.5-3.5 per mille (alpha = 0.5 to 1); 1 % is three times the most, and the 2D lattice, which
  // cannot split out of its plane, has not peaked by then (docs/validation.md, "The 2D biaxial
  // envelope").
  static constexpr double kConfinedMaxStrain = 0.01;

  explicit BiaxialExperiment(const SimulationParameters& parameters) : parameters_(parameters) {}

  const char* kind() const override { return "biaxial"; }
  MovingBody movingBody() const override { return {kUpper, {0.0, -1.0}}; }
  // kConfinedMaxStrain under a confinement (loading.stress_ratio or loading.lateral_pressure > 0),
  // none without (the uniaxial case peaks as the compression test does).
  double defaultMaxStrain() const override;
  void assemble(System& system, const Specimen& specimen) override;
  std::vector<Channel> channels() const override { return biaxialChannels(); }
  std::size_t intervalQuantities() const override { return 4; }
  void sampleInterval(const System& system, std::span<double> values) const override;
  double instantaneousLoad(const System& system) const override;
  void measure(const System& system, const MeasurementContext& context, std::span<const double> intervalMeans,
               std::span<double> row) const override;
  void afterRow(SystemState& state, const Series& series) override;

 private:
  static constexpr std::size_t kLower = 0, kUpper = 1, kLeft = 2, kRight = 3;  // body indices
  SimulationParameters parameters_;
  GaugeBands gauges_;
  double width_ = 0.0, height_ = 0.0;  // of the specimen [m]
};

}  // namespace polycrack
