#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

#include "polycrack/experiments/lab_test.hpp"

namespace polycrack::app {

ProgressSample progressOf(const TestRun& test) {
  const Series& series = test.series();
  return {test.progress(),
          series.last(channel::kDisplacement),
          series.last(channel::kLoad),
          static_cast<std::size_t>(series.last(channel::kBrokenBars)),
          static_cast<std::int64_t>(series.last(channel::kStep)),
          test.counts().particles};
}

ProgressReporter::ProgressReporter(Mode mode)
    : mode_(mode), start_(std::chrono::steady_clock::now()), lastPrint_(start_) {}

ProgressReporter::Mode ProgressReporter::detectMode(bool quiet) {
  if (quiet) return Mode::Quiet;
  return isatty(STDOUT_FILENO) ? Mode::Terminal : Mode::Lines;
}

namespace {
std::string formatDuration(double seconds) {
  char b[32];
  if (!(seconds >= 0.0) || seconds > 99 * 3600.0) return "--:--";
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600) std::snprintf(b, sizeof b, "%dh%02dm", s / 3600, (s / 60) % 60);
  else std::snprintf(b, sizeof b, "%02d:%02d", s / 60, s % 60);
  return b;
}
}  // namespace

void ProgressReporter::update(const ProgressSample& p) {
  if (mode_ == Mode::Quiet) return;
  const auto now = std::chrono::steady_clock::now();
  const double sinceLast = std::chrono::duration<double>(now - lastPrint_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // Terminal: redraw at most 10 times a second; logs: a line every 10 s.
  if (sinceLast < (mode_ == Mode::Terminal ? 0.1 : 10.0) && p.fraction < 1.0) return;
  lastPrint_ = now;
  const double stepsPerSecond = elapsed > 0.0 ? static_cast<double>(p.steps - baseSteps_) / elapsed : 0.0;
  const double done = p.fraction - baseFraction_;
  const double left = done > 0.0 ? elapsed * (1.0 - p.fraction) / done : -1.0;
  char stats[200];
  std::snprintf(stats, sizeof stats, "u=%.3f mm  F=%.1f kN  broken=%zu  %.0f steps/s  left %s",
                p.displacement * 1e3, p.load * 1e-3, p.brokenBars, stepsPerSecond, formatDuration(left).c_str());
  if (mode_ == Mode::Terminal) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(std::clamp(p.fraction, 0.0, 1.0) * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::printf("\r[%s] %3.0f%%  %s\033[K", bar.c_str(), 100.0 * p.fraction, stats);
  } else {
    std::printf("%5.1f%%  step %lld  %s\n", 100.0 * p.fraction, static_cast<long long>(p.steps), stats);
  }
  std::fflush(stdout);
  printed_ = true;
}

void ProgressReporter::finish() {
  if (mode_ == Mode::Terminal && printed_) std::printf("\n");
  std::fflush(stdout);
}

}  // namespace polycrack::app
