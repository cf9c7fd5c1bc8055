#include "polycrack/experiments/test_run.hpp"

#include <algorithm>

#include "polycrack/experiments/channels.hpp"

namespace polycrack {

const char* endReasonName(EndReason reason) {
  switch (reason) {
    case EndReason::Running: return "running";
    case EndReason::Collapse: return "collapse";
    case EndReason::MaxDisplacement: return "max_displacement";
    case EndReason::MaxSteps: return "max_steps";
    case EndReason::Unstable: return "unstable";
    case EndReason::Separated: return "separated";
    case EndReason::NoPeakByMaxStrain: return "no_peak_by_max_strain";
  }
  return "unknown";
}

bool PeakWatch::notePeak(const Series& series) {
  const std::size_t rowIndex = series.rowCount() - 1;
  const std::size_t loadChannel = series.channel(channel::kLoad);
  if (rowIndex == 0 || series.at(rowIndex, loadChannel) > series.at(peakRow, loadChannel)) {
    peakRow = rowIndex;
    return true;
  }
  return false;
}

RowVerdict PeakWatch::prejudge(const Series& series, const RowFacts& facts, const EndLimits& limits) {
  const std::size_t rowIndex = series.rowCount() - 1;
  const std::size_t loadChannel = series.channel(channel::kLoad);
  RowVerdict v;
  v.load = series.at(rowIndex, loadChannel);
  v.peakLoad = series.at(peakRow, loadChannel);
  v.pastPeak = facts.pathDone && rowIndex > peakRow && v.peakLoad > 0.0;
  if (v.pastPeak && facts.damaged && v.load < kPostPeakFraction * v.peakLoad) peaked = true;
  if (v.pastPeak && facts.damaged && v.load < limits.endLoadFraction * v.peakLoad) v.end = EndReason::Collapse;
  return v;
}

EndReason PeakWatch::afterSeparation(const Series& series, const RowFacts& facts, const EndLimits& limits) const {
  const double travel = series.at(series.rowCount() - 1, channel::kDisplacement);
  if (facts.pathDone && limits.maxStrain > 0.0 && !peaked && travel >= limits.maxStrain * limits.specimenHeight) {
    return EndReason::NoPeakByMaxStrain;
  }
  if (travel >= limits.maxDisplacement) return EndReason::MaxDisplacement;
  if (facts.steps >= limits.maxSteps) return EndReason::MaxSteps;
  return EndReason::Running;
}

double runProgress(const Series& series, std::size_t peakRow, bool peaked, const EndLimits& limits) {
  if (series.empty()) return 0.0;
  double p = std::max(series.last(channel::kDisplacement) / limits.maxDisplacement,
                      series.last(channel::kStep) / static_cast<double>(limits.maxSteps));
  if (limits.maxStrain > 0.0 && !peaked) {
    p = std::max(p, series.last(channel::kDisplacement) / (limits.maxStrain * limits.specimenHeight));
  }
  const double peakLoad = series.at(peakRow, channel::kLoad);
  if (peakLoad > 0.0 && peakRow + 1 < series.rowCount()) {
    // Past the peak: the load falls from the peak towards end_load_fraction of it.
    const double fall = (peakLoad - series.last(channel::kLoad)) / ((1.0 - limits.endLoadFraction) * peakLoad);
    p = std::max(p, std::clamp(fall, 0.0, 1.0));
  }
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace polycrack
