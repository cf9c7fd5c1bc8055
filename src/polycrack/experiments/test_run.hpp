#pragma once
// What the run layer drives and the writers read of a test, whatever its dimension
// (docs/architecture.md section 6, "The seam between the dimensions"): a test advances one output
// row at a time and records its measurements as a Series of named channels; its peak and its end
// follow from those rows by one policy (PeakWatch below), the same for the plane tests on the rig
// (experiments/lab_test) and for the 3D compression (experiments3d/compression3d). The run policy
// (run/run_session), the series and summary writers (reports/run_directory) and the progress bar
// take a TestRun and read its series by channel name.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "polycrack/model/parameters.hpp"
#include "polycrack/model/series.hpp"

namespace polycrack {

class BinaryReader;
class BinaryWriter;

// NoPeakByMaxStrain: the travel reached the strain limit (TestRun::maxStrain) before the load
// had peaked (TestRun::peaked); the run ends with status 0 and its summary says that no peak was
// reached.
enum class EndReason { Running, Collapse, MaxDisplacement, MaxSteps, Unstable, Separated, NoPeakByMaxStrain };
const char* endReasonName(EndReason reason);

// Why a run became unstable, with the hint printed to the user.
struct InstabilityReport {
  std::int64_t step = 0;
  std::uint32_t particle = 0;
  std::string message;
};

// The sizes of a test's model, for the summary and the messages.
struct TestCounts {
  std::size_t particles = 0;
  std::size_t bonds = 0;
  std::size_t breaks = 0;      // bonds broken so far
  std::int64_t steps = 0;      // time steps so far
  double timeStep = 0.0;       // dt [s]
  double time = 0.0;           // [s]
};

// The end criteria every test shares (run.end_load_fraction, the strain limit, run.max_displacement,
// run.max_steps) and the specimen height the strain limit is taken of.
struct EndLimits {
  double endLoadFraction = 0.2;   // [-]
  double maxStrain = 0.0;         // [-], 0 = none
  double specimenHeight = 0.0;    // [m]
  double maxDisplacement = 0.0;   // [m]
  std::int64_t maxSteps = 0;      // [-]
};

// What a row adds to the end decision besides the series: whether a loading path is done (the
// test as without one), whether the specimen is damaged (a bond broken, or it has none), the step
// count.
struct RowFacts {
  bool pathDone = true;
  bool damaged = false;
  std::int64_t steps = 0;
};

// The verdict on the row just appended.
struct RowVerdict {
  EndReason end = EndReason::Running;
  bool pastPeak = false;  // the row lies past the peak row, with a positive peak load (and the path done)
  double load = 0.0;      // the row's load_N [N]
  double peakLoad = 0.0;  // the peak row's load_N [N]
};

// The peak and the end of a run from its series rows (docs/model.md section 9): the peak is the
// row of the largest load_N; the run has peaked once a row's load fell below kPostPeakFraction of
// the peak with damage (a maximum the load has fallen 30 % below; a dip of the loading wave before
// any damage is none; it stays peaked when the load climbs again); it ends at the first of the
// collapse (past the peak, below end_load_fraction of it, damaged), the separation, the strain
// limit of a run that has not peaked, max_displacement on displacement_m, max_steps.
class PeakWatch {
 public:
  static constexpr double kPostPeakFraction = 0.7;

  // After a row is appended: whether it is the new peak (the first row, or a larger load).
  bool notePeak(const Series& series);

  // The end criteria of the last row; `separated()` is asked only when the row has not collapsed.
  template <class Separated>
  RowVerdict judgeRow(const Series& series, const RowFacts& facts, const EndLimits& limits, Separated&& separated);

  std::size_t peakRow = 0;  // state
  bool peaked = false;      // state

 private:
  RowVerdict prejudge(const Series& series, const RowFacts& facts, const EndLimits& limits);
  EndReason afterSeparation(const Series& series, const RowFacts& facts, const EndLimits& limits) const;
};

template <class Separated>
RowVerdict PeakWatch::judgeRow(const Series& series, const RowFacts& facts, const EndLimits& limits,
                               Separated&& separated) {
  RowVerdict v = prejudge(series, facts, limits);
  if (v.end == EndReason::Collapse) return v;
  v.end = separated() ? EndReason::Separated : afterSeparation(series, facts, limits);
  return v;
}

// 0..1 of the nearest end criterion (the progress bar): the travel over max_displacement, the
// steps over max_steps, the travel over the strain limit while not peaked, and past the peak the
// fall of the load towards end_load_fraction of the peak.
double runProgress(const Series& series, std::size_t peakRow, bool peaked, const EndLimits& limits);

class TestRun {
 public:
  virtual ~TestRun() = default;

  // Runs output.every steps (fewer at max_steps), then records a series row and checks the end
  // criteria and the stability guards. Returns false once the run has ended.
  virtual bool advance() = 0;

  virtual const SimulationParameters& parameters() const = 0;
  // The test's name in configs and summaries ("compression").
  virtual const char* kind() const = 0;
  virtual int dimensions() const = 0;  // specimen.dimensions: 2 or 3
  virtual TestCounts counts() const = 0;
  virtual EndReason endReason() const = 0;
  virtual const InstabilityReport& instability() const = 0;
  // The measurements, one row per output interval (the test's channels).
  virtual const Series& series() const = 0;
  virtual std::size_t peakRow() const = 0;
  virtual bool peaked() const = 0;
  virtual double progress() const = 0;  // 0..1 of the nearest end criterion (for the progress bar)

  // What a checkpoint holds of the test (checkpoint/checkpoint.hpp), the same for every test:
  // a fingerprint of the data fixed for a run (it proves that the specimen regenerated from a
  // checkpoint's config is the one the checkpoint was written from), and every member that
  // changes during a run, saved and loaded into the storage of a test constructed from the same
  // parameters and specimen. loadState throws BinaryFormatError on malformed or mismatching
  // bytes (the test is then partly overwritten and must be discarded).
  virtual std::uint64_t modelFingerprint() const = 0;
  virtual void saveState(BinaryWriter& out) const = 0;
  virtual void loadState(BinaryReader& in) = 0;

  bool hasPeak() const { return !series().empty(); }
  // A channel's value at the peak row (the row of the largest load_N; hasPeak() must hold).
  double atPeak(std::string_view channelName) const { return series().at(peakRow(), channelName); }
};

}  // namespace polycrack
