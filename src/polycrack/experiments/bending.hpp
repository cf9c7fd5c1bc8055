#pragma once
// Three-point bending of a notched beam (RILEM TC 50-FMC 1985, EN 14651; docs/tests.md): a beam
// of length L (specimen.width) and depth h (specimen.height) with a notch a0 deep at mid-span
// from the bottom face, on two supports S apart (loading.span) under the bottom face, loaded by a
// nose on the top face at mid-span that moves down at loading.velocity. Supports and nose are
// rigid half-cylinders of loading.roller_radius (polygons of 14 sides), with the platens'
// friction. Measured: the load P, the nose's travel (deflection_m) and the crack mouth opening
// (cmod_m). The nominal strength is the flexural stress 3 P S / (2 d (h - a0)^2) at the peak load
// (beam theory on the ligament); the fracture energy is the work of the load over the nose's
// travel to the end, over the ligament area d (h - a0) (RILEM 50-FMC). The run does not end when
// the bonds have parted (the halves still carry load through their contacts, as an arch between
// the nose and the supports): it ends by run.end_load_fraction after the peak, so that the
// missing tail is small (fractureEnergy).
#include <vector>

#include "polycrack/experiments/experiment.hpp"

namespace polycrack {

// time_s, displacement_m (the nose's travel, downwards positive), load_N ((nose + supports) / 2,
// compression positive), stress_Pa (3 P S / (2 d (h - a0)^2)), deflection_m (the nose's
// travel), cmod_m, broken_bars, kinetic_energy_J, contacts, step, load_nose_N, load_supports_N.
std::vector<Channel> bendingChannels();

// The span S [m] of the parameters: loading.span, or 0.8 L when it is 0.
double supportSpan(const SimulationParameters& parameters);
// The supports' and the nose's radius [m]: loading.roller_radius, or 2 a when it is 0.
double rollerRadius(const SimulationParameters& parameters);

// The fracture energy of a load-deflection curve (RILEM 50-FMC): W / A_lig, W the work of the
// load over the deflection from the origin to the last row (trapezoidal rule, the curve starting
// at (0, 0)), A_lig = thickness (h - a0) the ligament area [J/m^2]. `tail` receives the estimate
// of the work beyond the last row, over A_lig: the far tail of a bending test's curve falls as
// P = A / delta^2 (Elices, Guinea & Planas 1992), so the missing work is P_end delta_end; it is
// reported, not added.
double fractureEnergy(std::span<const double> deflection, std::span<const double> load, double ligamentArea,
                      double* tail);

class BendingExperiment : public Experiment {
 public:
  static constexpr const char* kLeftSupport = "left_support";
  static constexpr const char* kRightSupport = "right_support";
  static constexpr const char* kNose = "loading_nose";
  // Sides of the half-cylinders' polygons (an even number: a vertex at the contact point).
  static constexpr int kRollerSides = 14;

  explicit BendingExperiment(const SimulationParameters& parameters) : parameters_(parameters) {}

  const char* kind() const override { return "bending"; }
  MovingBody movingBody() const override { return {kNoseBody, {0.0, -1.0}}; }
  void assemble(System& system, const Specimen& specimen) override;
  std::vector<Channel> channels() const override { return bendingChannels(); }
  std::size_t intervalQuantities() const override { return 2; }
  void sampleInterval(const System& system, std::span<double> values) const override;
  double instantaneousLoad(const System& system) const override;
  void measure(const System& system, const MeasurementContext& context, std::span<const double> intervalMeans,
               std::span<double> row) const override;
  std::vector<SummaryFigure> summaryFigures(const Series& series) const override;

  // The crack mouth opening [m]: what the clip gauge of EN 14651:2005+A1:2007 and RILEM TC
  // 162-TDF (2002) measures across the notch mouth on the soffit, the change of the straight
  // distance between its two gauge points (knife edges),
  //   CMOD = |p_R - p_L| - |p_R0 - p_L0|,
  // p_L, p_R the notch's two lower corners (for an unnotched beam, two points one particle size
  // apart about mid-span on the bottom face), each a material point of the particle nearest to
  // it, p_L0, p_R0 where they start. The gauge points lie on the soffit (the standards' y = 0),
  // so the standards' reduction CMOD_y h / (h + y) of a gauge line y below it is 1.
  double crackMouthOpening(const System& system) const;
  double ligament() const { return ligament_; }  // h - a0 [m]
  double span() const { return span_; }          // S [m]

 private:
  static constexpr std::size_t kLeft = 0, kRight = 1, kNoseBody = 2;  // body indices

  // A material point of particle `particle` at `point` in the initial configuration.
  struct MaterialPoint {
    std::uint32_t particle = 0;
    Vec2 offset{};  // point - initial centroid [m], rotated with the particle
    Vec2 at(const System& system) const;
  };

  SimulationParameters parameters_;
  double span_ = 0.0, ligament_ = 0.0;
  double gaugeLength_ = 0.0;  // |p_R0 - p_L0| [m]
  MaterialPoint mouthLeft_, mouthRight_;
};

}  // namespace polycrack
