#pragma once
// The laboratory compression test (docs/model.md section 8; paper section 3): the specimen between
// a fixed lower platen and an upper platen moving down at loading.velocity, lateral faces free,
// run until the collapse (load below end_load_fraction of the peak after the peak, with damage),
// max_displacement or max_steps. No I/O: the app writes what this records.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/analysis/gauges.hpp"
#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/sim/parameters.hpp"
#include "polycrack/sim/series.hpp"
#include "polycrack/sim/system.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

class BinaryWriter;
class BinaryReader;

enum class EndReason { Running, Collapse, MaxDisplacement, MaxSteps, Unstable };
const char* endReasonName(EndReason reason);

// The channels of the compression test (sim/series.hpp; the columns of series.csv, in this
// order), recorded at the end of each output interval (output.every steps). Signs: loads and the
// nominal stress are positive in compression (what a testing machine reports); strains, like
// the RVE stresses and strains, are positive in tension (mechanics). The load of a row is the
// mean over the steps of its interval of the mean of the two platens' loads (docs/model.md
// section 7, "The measured load"); kinematic quantities (displacement, strains) are the state at
// the end of the interval.
namespace channel {
inline constexpr const char* kTime = "time_s";
inline constexpr const char* kDisplacement = "displacement_m";
inline constexpr const char* kLoad = "load_N";
inline constexpr const char* kStress = "stress_Pa";
inline constexpr const char* kStrainLong = "strain_long";
inline constexpr const char* kStrainLat = "strain_lat";
inline constexpr const char* kStrainRatio = "strain_ratio";
inline constexpr const char* kBrokenBars = "broken_bars";
inline constexpr const char* kKineticEnergy = "kinetic_energy_J";
inline constexpr const char* kContacts = "contacts";
inline constexpr const char* kStep = "step";
inline constexpr const char* kLoadLower = "load_lower_N";
inline constexpr const char* kStrainLongPlaten = "strain_long_platen";
inline constexpr const char* kStrainRatioRve = "strain_ratio_rve";
inline constexpr const char* kLoadUpper = "load_upper_N";
}  // namespace channel

std::vector<Channel> compressionChannels();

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
  std::vector<ConvexPolygon> platens;
  RveFields fields;  // RVE stress and strain of this state (analysis/rve_fields)
  bool valid() const { return !position.empty(); }
};

// Why a run became unstable, with the hint printed to the user.
struct InstabilityReport {
  std::int64_t step = 0;
  std::uint32_t particle = 0;
  std::string message;
};

class CompressionTest {
 public:
  static constexpr double kMaxOverlapFraction = 0.25;  // of the smaller particle's area

  CompressionTest(const SimulationParameters& parameters, const Specimen& specimen);

  // Runs output.every steps (fewer at max_steps), then records a series row and checks the
  // end criteria and the stability guards. Returns false once the run has ended.
  bool advance();

  const SimulationParameters& parameters() const { return parameters_; }
  const System& system() const { return system_; }
  System& system() { return system_; }
  EndReason endReason() const { return endReason_; }
  // The measurements, one row per output interval (compressionChannels()).
  const Series& series() const { return series_; }
  std::size_t peakRow() const { return peakRow_; }
  bool hasPeak() const { return !series_.empty(); }
  // A channel's value at the peak row (the row of the largest load_N; hasPeak() must hold).
  double atPeak(std::string_view channelName) const { return series_.at(peakRow_, channelName); }
  double initialHeight() const { return initialHeight_; }
  double specimenWidth() const { return width_; }
  double progress() const;  // 0..1 of the nearest end criterion (for the progress bar)
  const InstabilityReport& instability() const { return instability_; }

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
  static constexpr double kPostPeakFraction = 0.7;
  const StateSnapshot& peakSnapshot() const { return peakSnapshot_; }
  const StateSnapshot& postPeakSnapshot() const { return postPeakSnapshot_; }
  StateSnapshot snapshot(const std::string& label) const;

  // Checkpoints (sim/compression_test_state.cpp): every member that changes during a run, the
  // System included (sim/system_state). loadState expects a test constructed from the same
  // parameters and specimen; it throws BinaryFormatError on malformed or mismatching bytes (the
  // test is then partly overwritten and must be discarded). A new member that changes during a
  // run must be added to both.
  void saveState(BinaryWriter& out) const;
  void loadState(BinaryReader& in);

  // Kinetic-energy guard: the run is unstable when the kinetic energy exceeds this multiple of
  // the energy put in (work of the platens and of gravity and point loads, plus the kinetic
  // energy 1/2 M v^2 of the whole specimen at the platen speed, a floor for the start). Energy
  // conservation gives KE <= work put in, up to the integrator's small error.
  static constexpr double kMaxKineticEnergyRatio = 10.0;
  // Work done by the bodies on the particles since the start [J] (trapezoidal in the reaction).
  double platenWork() const { return platenWork_; }

  std::size_t wallUpper() const { return 1; }
  std::size_t wallLower() const { return 0; }

 private:
  // Appends the row of the current state; loadUpper and loadLower are the interval means of the
  // two platens' loads [N] (advance() sums them over the steps of the interval).
  void measure(double loadUpper, double loadLower);
  // The test's load at this step (the mean of the two platens' loads) [N]: what a break records.
  double instantaneousLoad() const;
  bool checkStability();

  SimulationParameters parameters_;
  System system_;
  GaugeBands gauges_;
  RveAnalysis rve_;
  RveFields fields_;                      // of the last series row
  std::vector<std::uint32_t> rveGauge_;   // central gauge region of strainRatioRve
  double initialHeight_ = 0.0;
  double width_ = 0.0;
  Series series_;
  std::size_t peakRow_ = 0;
  EndReason endReason_ = EndReason::Running;
  InstabilityReport instability_;
  StateSnapshot peakSnapshot_, postPeakSnapshot_;
  double platenWork_ = 0.0;  // [J]
  std::vector<Vec2> reactionBefore_, displacementBefore_;  // per body, scratch of advance()
};

}  // namespace polycrack
