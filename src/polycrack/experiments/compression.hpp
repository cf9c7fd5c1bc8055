#pragma once
// The laboratory compression test (docs/model.md section 8; paper section 3) as a configuration
// of the rig: the specimen between a fixed lower platen and an upper platen moving down at
// loading.velocity, lateral faces free. Channels: compressionChannels().
#include <vector>

#include "polycrack/analysis/gauges.hpp"
#include "polycrack/experiments/experiment.hpp"

namespace polycrack {

// The channels of the compression test, in the column order of series.csv. The load of a row is
// the mean over the steps of its interval of the mean of the two platens' loads (docs/model.md
// section 7, "The measured load"); kinematic quantities (displacement, strains) are the state at
// the end of the interval.
std::vector<Channel> compressionChannels();

class CompressionExperiment : public Experiment {
 public:
  static constexpr const char* kLowerPlaten = "lower_platen";
  static constexpr const char* kUpperPlaten = "upper_platen";

  explicit CompressionExperiment(const SimulationParameters& parameters) : parameters_(parameters) {}

  const char* kind() const override { return "compression"; }
  MovingBody movingBody() const override { return {kUpper, {0.0, -1.0}}; }
  void assemble(System& system, const Specimen& specimen) override;
  std::vector<Channel> channels() const override { return compressionChannels(); }
  std::size_t intervalQuantities() const override { return 2; }
  void sampleInterval(const System& system, std::span<double> values) const override;
  double instantaneousLoad(const System& system) const override;
  void measure(const System& system, const MeasurementContext& context, std::span<const double> intervalMeans,
               std::span<double> row) const override;

 private:
  static constexpr std::size_t kLower = 0, kUpper = 1;  // body indices
  SimulationParameters parameters_;
  GaugeBands gauges_;
  double width_ = 0.0;          // of the specimen's bounding box [m]
  double initialHeight_ = 0.0;  // [m]
};

}  // namespace polycrack
