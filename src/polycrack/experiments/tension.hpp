#pragma once
// The direct tension test (docs/tests.md): a prism (or any outline) whose lower and upper end
// zones are glued to grips (model/body.hpp: the particles whose initial centroid lies within
// loading.grip_length of the lowest or highest point of the outline); the lower grip is fixed,
// the upper one moves up at loading.velocity. The tensile strength is P / (w d) at the peak load
// P, w the smallest cross-section of the outline between the grips. The run also ends when the
// specimen has separated: no chain of intact bonds joins the two grips.
#include <vector>

#include "polycrack/analysis/bond_connectivity.hpp"
#include "polycrack/experiments/experiment.hpp"

namespace polycrack {

// time_s, displacement_m (the upper grip's travel, upwards positive), load_N (the grips' mean,
// tension positive), stress_Pa (P / (w d)), strain_nominal, broken_bars, kinetic_energy_J,
// contacts, step, load_upper_N, load_lower_N.
std::vector<Channel> tensionChannels();

// The depth of the grips' end zones of the parameters [m]: loading.grip_length, or 2 a when it is 0.
double gripLength(const SimulationParameters& parameters);

// The smallest width of the outline between the heights y0 and y1 [m]: the length of the
// outline's intersection with a horizontal line (the sum of its chords), minimised over 1000
// heights evenly spaced in (y0, y1).
double smallestCrossSection(const std::vector<Vec2>& outline, double y0, double y1);

class TensionExperiment : public Experiment {
 public:
  static constexpr const char* kLowerGrip = "lower_grip";
  static constexpr const char* kUpperGrip = "upper_grip";

  explicit TensionExperiment(const SimulationParameters& parameters) : parameters_(parameters) {}

  const char* kind() const override { return "tension"; }
  MovingBody movingBody() const override { return {pair_.upper, {0.0, 1.0}}; }
  void assemble(System& system, const Specimen& specimen) override;
  std::vector<Channel> channels() const override { return tensionChannels(); }
  std::size_t intervalQuantities() const override { return 2; }
  void sampleInterval(const System& system, std::span<double> values) const override { pair_.sample(system, values); }
  double instantaneousLoad(const System& system) const override { return pair_.load(system); }
  void measure(const System& system, const MeasurementContext& context, std::span<const double> intervalMeans,
               std::span<double> row) const override;
  bool separated(const System& system) const override;

  double crossSection() const { return crossSection_; }  // w [m]
  double freeLength() const { return freeLength_; }      // between the grips [m]

 private:
  SimulationParameters parameters_;
  AxialPair pair_{0, 1, -1.0};
  double crossSection_ = 0.0;
  double freeLength_ = 0.0;
  mutable BondConnectivity connectivity_;  // scratch of separated()
};

}  // namespace polycrack
