#pragma once
// The laboratory compression test (MODEL.md section 8; paper section 3): the specimen between
// a fixed lower platen and an upper platen moving down at loading.velocity, lateral faces free,
// run until the collapse (load below end_load_fraction of the peak after the peak, with damage),
// max_displacement or max_steps. No I/O: the app writes what this records.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/analysis/gauges.hpp"
#include "polycrack/sim/parameters.hpp"
#include "polycrack/sim/system.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

enum class EndReason { Running, Collapse, MaxDisplacement, MaxSteps, Unstable };
const char* endReasonName(EndReason reason);

// One row of series.csv.
struct SeriesRow {
  std::int64_t step = 0;
  double time = 0.0;              // [s]
  double displacement = 0.0;      // upper platen travel, downwards positive [m]
  double load = 0.0;              // force of the particles on the upper platen, upwards [N]
  double loadLower = 0.0;         // force of the particles on the lower platen, downwards [N]
  double stress = 0.0;            // load / (specimen width * thickness) [Pa]
  double strainLong = 0.0;        // band gauge, negative in compression [-]
  double strainLongPlaten = 0.0;  // -displacement / initial height [-]
  double strainLat = 0.0;         // band gauge [-]
  double strainRatio = 0.0;       // -strain_lat / strain_long [-]
  std::size_t brokenBars = 0;
  double kineticEnergy = 0.0;     // [J]
  std::size_t contacts = 0;       // active particle-particle and particle-platen contacts
};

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

  const System& system() const { return system_; }
  System& system() { return system_; }
  EndReason endReason() const { return endReason_; }
  const std::vector<SeriesRow>& series() const { return series_; }
  std::size_t peakRow() const { return peakRow_; }
  const SeriesRow& peak() const { return series_[peakRow_]; }
  bool hasPeak() const { return !series_.empty(); }
  double initialHeight() const { return initialHeight_; }
  double specimenWidth() const { return width_; }
  double progress() const;  // 0..1 of the nearest end criterion (for the progress bar)
  const InstabilityReport& instability() const { return instability_; }

  // Snapshots for the pictures: at the peak, in the post-peak branch (first row below
  // kPostPeakFraction of the peak), and the last good state (at the end, or before instability).
  static constexpr double kPostPeakFraction = 0.7;
  const StateSnapshot& peakSnapshot() const { return peakSnapshot_; }
  const StateSnapshot& postPeakSnapshot() const { return postPeakSnapshot_; }
  const StateSnapshot& lastGoodSnapshot() const { return lastGood_; }
  StateSnapshot snapshot(const std::string& label) const;
  // Restores the state of a snapshot into the System (after instability: the last good state).
  void restore(const StateSnapshot& snapshot);

  std::size_t wallUpper() const { return 1; }
  std::size_t wallLower() const { return 0; }

 private:
  SeriesRow measure() const;
  bool checkStability();

  SimulationParameters parameters_;
  System system_;
  GaugeBands gauges_;
  double initialHeight_ = 0.0;
  double width_ = 0.0;
  std::vector<SeriesRow> series_;
  std::size_t peakRow_ = 0;
  EndReason endReason_ = EndReason::Running;
  InstabilityReport instability_;
  StateSnapshot peakSnapshot_, postPeakSnapshot_, lastGood_;
};

}  // namespace polycrack
