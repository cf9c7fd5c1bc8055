#pragma once
// Live progress of a run: a one-line bar redrawn in place on a terminal (displacement, load,
// broken bars, steps/s, time left), plain periodic lines when stdout is not a terminal (logs),
// nothing when quiet.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace polycrack {
class TestRun;
}

namespace polycrack::app {

struct ProgressSample {
  double fraction = 0.0;        // 0..1
  double displacement = 0.0;    // [m]
  double load = 0.0;            // [N]
  std::size_t brokenBars = 0;
  std::int64_t steps = 0;
  std::size_t particles = 0;
};

// The sample of a test's last series row (channels displacement_m, load_N, broken_bars, step).
ProgressSample progressOf(const TestRun& test);

class ProgressReporter {
 public:
  enum class Mode { Terminal, Lines, Quiet };
  explicit ProgressReporter(Mode mode);
  static Mode detectMode(bool quiet);

  // A resumed run: the progress and steps already done before this process started, so that
  // steps/s and the time left count this process's work only.
  void setBaseline(double fraction, std::int64_t steps) {
    baseFraction_ = fraction;
    baseSteps_ = steps;
  }
  void update(const ProgressSample& sample);
  void finish();  // ends the bar's line

 private:
  Mode mode_;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  bool printed_ = false;
  double baseFraction_ = 0.0;
  std::int64_t baseSteps_ = 0;
};

}  // namespace polycrack::app
