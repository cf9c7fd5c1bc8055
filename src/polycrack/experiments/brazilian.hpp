#pragma once
// The Brazilian splitting test (EN 12390-6, ASTM C496; docs/tests.md): a disc of diameter D
// between two flat loading strips of width b, the lower fixed, the upper moving down at
// loading.velocity. The splitting tensile strength is 2 P / (pi D d) at the peak load P (the
// elastic solution of Hertz 1883 / Timoshenko & Goodier: a uniform tension sigma_xx = 2 P /
// (pi D d) across the loaded diameter, away from the strips).
#include <vector>

#include "polycrack/experiments/experiment.hpp"

namespace polycrack {

// time_s, displacement_m (the upper strip's travel), load_N (the strips' mean, compression
// positive), stress_Pa (2 P / (pi D d)), broken_bars, kinetic_energy_J, contacts, step,
// load_upper_N, load_lower_N, sigma_xx_centre_Pa.
std::vector<Channel> brazilianChannels();

// The strip width of the parameters [m]: loading.strip_width, or D / 15 when it is 0.
double stripWidth(const SimulationParameters& parameters);

class BrazilianExperiment : public Experiment {
 public:
  static constexpr const char* kLowerStrip = "lower_strip";
  static constexpr const char* kUpperStrip = "upper_strip";

  explicit BrazilianExperiment(const SimulationParameters& parameters) : parameters_(parameters) {}

  const char* kind() const override { return "brazilian"; }
  MovingBody movingBody() const override { return {pair_.upper, {0.0, -1.0}}; }
  void assemble(System& system, const Specimen& specimen) override;
  std::vector<Channel> channels() const override { return brazilianChannels(); }
  std::size_t intervalQuantities() const override { return 2; }
  void sampleInterval(const System& system, std::span<double> values) const override { pair_.sample(system, values); }
  double instantaneousLoad(const System& system) const override { return pair_.load(system); }
  void measure(const System& system, const MeasurementContext& context, std::span<const double> intervalMeans,
               std::span<double> row) const override;

  // The particles whose initial centroid lies within a particle size of the loaded diameter and
  // in its central half (|y - D/2| < D/4): where sigma_xx_centre_Pa averages.
  const std::vector<std::uint32_t>& diameterParticles() const { return diameterParticles_; }

 private:
  SimulationParameters parameters_;
  AxialPair pair_{0, 1, 1.0};
  std::vector<std::uint32_t> diameterParticles_;
};

}  // namespace polycrack
