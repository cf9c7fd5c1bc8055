#pragma once
// A laboratory test on the rig (docs/architecture.md section 5): the specimen, the bodies and
// channels of its Experiment (experiments/experiment.hpp: compression, Brazilian splitting,
// notched bending, direct tension, biaxial compression; makeExperiment picks it by test.kind), run
// in output intervals until the collapse (load below run.end_load_fraction of the peak after the
// peak, with damage), the separation of a tension test's grips, the strain limit of a run that
// has not peaked (run.max_strain), max_displacement or max_steps. With loading.displacement_path
// the moving body travels to the path's targets in turn before it loads as without one.
// The run is the same for every test: steps, stability guards, the series row, the peak (the row
// of the largest load_N), snapshots for the pictures, checkpoints. No I/O: the run layer writes
// what this records.
#include <memory>
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/experiments/channels.hpp"
#include "polycrack/experiments/experiment.hpp"
#include "polycrack/experiments/test_run.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/model/series.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

class BinaryWriter;
class BinaryReader;

// Positions and damage at one moment, enough to draw the crack pattern.
struct StateSnapshot {
  std::string label;
  std::int64_t step = 0;
  double time = 0.0;
  double load = 0.0;
  std::vector<Vec2> position;
  std::vector<double> angle;
  std::vector<Vec2> velocity;
  std::vector<double> angularVelocity;
  std::vector<std::uint8_t> broken;
  std::vector<ConvexPolygon> bodies;  // the rig's bodies (model/body.hpp), world polygons [m]
  RveFields fields;  // RVE stress and strain of this state (analysis/rve_fields)
  bool valid() const { return !position.empty(); }
};

// The plane test on the rig as the run layer drives it (experiments/test_run.hpp).
class LabTest final : public TestRun {
 public:
  static constexpr double kMaxOverlapFraction = 0.25;  // of the smaller particle's area
  static constexpr double kSliverReferenceArea = 0.1;  // [a^2]: the least area the fraction is taken of

  // The experiment of the parameters (makeExperiment), assembled on the specimen.
  LabTest(const SimulationParameters& parameters, const Specimen& specimen);
  LabTest(const SimulationParameters& parameters, const Specimen& specimen, std::unique_ptr<Experiment> experiment);

  // Runs output.every steps (fewer at max_steps), then records a series row and checks the
  // end criteria and the stability guards. Returns false once the run has ended.
  bool advance() override;

  const SimulationParameters& parameters() const override { return parameters_; }
  const char* kind() const override { return experiment_->kind(); }
  int dimensions() const override { return 2; }
  TestCounts counts() const override;
  const Experiment& experiment() const { return *experiment_; }
  const System& system() const { return system_; }
  System& system() { return system_; }
  EndReason endReason() const override { return endReason_; }
  // The measurements, one row per output interval (the experiment's channels).
  const Series& series() const override { return series_; }
  std::size_t peakRow() const override { return watch_.peakRow; }
  double progress() const override;  // 0..1 of the nearest end criterion (for the progress bar)

  // Whether the load has peaked: some row's load fell below kPostPeakFraction of the largest load
  // of the rows before it, with a bond broken (a maximum the load has fallen 30 % below; a dip of
  // the loading wave before any damage is none; a run stays peaked when its load climbs again).
  // A run that has not peaked ends at the strain limit.
  bool peaked() const override { return watch_.peaked; }
  // The strain limit [-]: run.max_strain, or the experiment's defaultMaxStrain() where that is 0;
  // 0 = none. The nominal strain is the moving body's travel over the specimen's height (its
  // extent along y, the loading direction of every test).
  double maxStrain() const;
  double specimenHeight() const { return specimenHeight_; }

  // The segment of loading.displacement_path the moving body is on: k < n travels to target k,
  // n (the path's length) loads as without a path (experiments/loading_path.hpp).
  std::size_t pathSegment() const { return pathSegment_; }
  const InstabilityReport& instability() const override { return instability_; }
  // The acoustic-emission events of the breaks so far (analysis/emission), updated at every row
  // and rebuilt from the breaks by loadState; the series' ae_events and b_value read it.
  const EventCatalogue& emission() const { return emission_; }

  // RVE stress and strain (analysis/rve_fields), evaluated at every series row (and at the
  // start) from the state of that row; the strain ratio of the row averages the central gauge
  // region: the particles whose initial centroid lies in the middle half of the specimen in x
  // and in y. Post-processing only: the run does not read them.
  const RveAnalysis& rveAnalysis() const { return rve_; }
  const RveFields& fields() const { return fields_; }
  const std::vector<std::uint32_t>& rveGaugeParticles() const { return rveGauge_; }

  // Snapshots for the pictures: at the peak and in the post-peak branch (first row below
  // kPostPeakFraction of the peak); the end state is the current one. (The last good state
  // before an instability is kept by the app as a checkpoint payload.)
  // A snapshot carries the RVE fields of the last series row (of the current state whenever no
  // step has run since; the System is not to be changed by hand in between).
  static constexpr double kPostPeakFraction = PeakWatch::kPostPeakFraction;
  const StateSnapshot& peakSnapshot() const { return peakSnapshot_; }
  const StateSnapshot& postPeakSnapshot() const { return postPeakSnapshot_; }
  StateSnapshot snapshot(const std::string& label) const;

  // Checkpoints (experiments/lab_test_state.cpp): every member that changes during a run, the
  // System included (sim/system_state). loadState expects a test constructed from the same
  // parameters and specimen; it throws BinaryFormatError on malformed or mismatching bytes (the
  // test is then partly overwritten and must be discarded). A new member that changes during a
  // run must be added to both.
  void saveState(BinaryWriter& out) const override;
  void loadState(BinaryReader& in) override;
  std::uint64_t modelFingerprint() const override;  // sim/system_state systemFingerprint

  // Kinetic-energy guard: the run is unstable when the kinetic energy exceeds this multiple of
  // the energy put in (work of the bodies and of gravity and point loads, plus the kinetic
  // energy 1/2 M v^2 of the whole specimen at loading.velocity, a floor for the start). Energy
  // conservation gives KE <= work put in, up to the integrator's small error.
  static constexpr double kMaxKineticEnergyRatio = 10.0;
  // Work done by the bodies on the particles since the start [J] (trapezoidal in the reaction).
  double bodyWork() const { return bodyWork_; }

  // Index of the body of that name (model/body.hpp); throws std::out_of_range when there is none.
  std::size_t bodyIndex(std::string_view name) const;

 private:
  bool checkStability();
  void steerAlongPath();
  EndLimits endLimits() const;

  SimulationParameters parameters_;
  std::unique_ptr<Experiment> experiment_;
  System system_;
  RveAnalysis rve_;
  RveFields fields_;                      // of the last series row
  std::vector<std::uint32_t> rveGauge_;   // central gauge region of strainRatioRve
  Series series_;
  EventCatalogue emission_;
  PeakWatch watch_;  // state: the peak row and whether the run has peaked
  EndReason endReason_ = EndReason::Running;
  InstabilityReport instability_;
  StateSnapshot peakSnapshot_, postPeakSnapshot_;
  double bodyWork_ = 0.0;  // [J]
  double specimenHeight_ = 0.0;  // [m]: the outline's extent along y
  MovingBody moving_;            // the experiment's moving body (the path steers it)
  std::size_t pathSegment_ = 0;  // state: the segment of loading.displacement_path
  // Scratch of advance(), sized once: per body, and the experiment's interval quantities.
  std::vector<Vec2> reactionBefore_, displacementBefore_;
  std::vector<double> intervalSample_, intervalSum_, row_;
};

}  // namespace polycrack
