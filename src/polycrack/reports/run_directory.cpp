#include "polycrack/reports/run_directory.hpp"

#include <cmath>
#include <system_error>

#include "polycrack/experiments/loading_path.hpp"
#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/formats/csv_writer.hpp"

namespace polycrack {
namespace fs = std::filesystem;

void prepareOutputDirectory(const fs::path& dir, bool force) {
  std::error_code ec;
  const bool holdsRun = fs::exists(dir / "summary.json", ec) || fs::exists(dir / "series.csv", ec) ||
                        fs::exists(dir / "vtk", ec) || fs::exists(dir / "checkpoint.bin", ec);
  if (holdsRun && !force) {
    throw OutputDirectoryError("output directory '" + dir.string() +
                               "' holds another run: choose another --out or add --force to overwrite it");
  }
  if (holdsRun) {
    for (const char* name :
         {"summary.json", "series.csv", "breaks.csv", "events.csv", "cracks.csv", "crack_faces.csv", "config.toml",
          "checkpoint.bin"}) {
      fs::remove(dir / name, ec);
    }
    for (const char* name : {"vtk", "pictures"}) fs::remove_all(dir / name, ec);
  }
  for (const fs::path& d : {dir, dir / "vtk", dir / "pictures"}) {
    fs::create_directories(d, ec);
    if (ec) throw OutputDirectoryError("cannot create output directory '" + d.string() + "': " + ec.message());
  }
}

void writeSeries(const fs::path& file, const Series& series) {
  std::vector<std::string> names;
  for (const Channel& c : series.channels()) names.push_back(c.name);
  CsvTable table(std::move(names));
  for (std::size_t r = 0; r < series.rowCount(); ++r) table.addRow(series.row(r));
  table.writeAtomically(file);
}

void writeBreaks(const fs::path& file, const std::vector<BondBreak>& breaks, std::span<const std::uint8_t> bondPhasePair) {
  std::vector<std::string> columns{"time_s", "x_m", "y_m", "angle_rad", "load_N", "step", "bond", "strain"};
  const bool phased = !bondPhasePair.empty();
  if (phased) columns.push_back("phase_pair");
  CsvTable table(std::move(columns));
  for (const BondBreak& b : breaks) {
    std::vector<double> row{b.time, b.midpoint.x, b.midpoint.y, b.angle, b.load, static_cast<double>(b.step),
                            static_cast<double>(b.bond), b.strain};
    if (phased) row.push_back(static_cast<double>(bondPhasePair[b.bond]));
    table.addRow(row);
  }
  table.writeAtomically(file);
}

namespace {

nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

// With a loading path: the virgin stiffness, one entry per unloading and its Felicity ratio
// (experiments/loading_path.hpp).
void addPathSummary(const LabTest& test, nlohmann::json* summary) {
  const std::vector<double>& path = test.parameters().loading.displacementPath;
  if (path.empty()) return;
  nlohmann::json& j = *summary;
  j["virgin_stiffness_N_per_m"] = finiteOrNull(virginStiffness(test.series(), path));
  j["cycles"] = nlohmann::json::array();
  j["felicity_ratios"] = nlohmann::json::array();
  for (const PathCycle& cycle : pathCycles(test.series(), path, test.emission().events())) {
    j["cycles"].push_back({{"segment", cycle.segment},
                           {"peak_load_N", finiteOrNull(cycle.peakLoad)},
                           {"unloading_stiffness_N_per_m", finiteOrNull(cycle.unloadingStiffness)},
                           {"residual_displacement_m", finiteOrNull(cycle.residualDisplacement)},
                           {"reloading_stiffness_N_per_m", finiteOrNull(cycle.reloadingStiffness)},
                           {"previous_max_load_N", finiteOrNull(cycle.previousMaxLoad)},
                           {"ae_onset_load_N", finiteOrNull(cycle.emissionOnsetLoad)},
                           {"felicity_ratio", finiteOrNull(cycle.felicityRatio)}});
    j["felicity_ratios"].push_back(finiteOrNull(cycle.felicityRatio));
  }
}

}  // namespace

nlohmann::json makeSummary(const LabTest& test, const RunFigures& figures, const nlohmann::json& config,
                           std::size_t subParticles) {
  return makeSummary(test, figures, config, subParticles, analyseCracks(test));
}

nlohmann::json makeRunSummary(const TestRun& test, const RunFigures& figures, const nlohmann::json& config) {
  const TestCounts c = test.counts();
  nlohmann::json j;
  j["particles"] = c.particles;
  j["bars"] = c.bonds;
  j["steps"] = c.steps;
  j["dt_s"] = c.timeStep;
  j["wall_s"] = figures.wallSeconds;
  j["threads"] = figures.threads;
  j["particle_steps_per_s"] =
      figures.wallSeconds > 0.0 ? static_cast<double>(c.steps) * c.particles / figures.wallSeconds : 0.0;
  j["peak_memory_mib"] = figures.peakMemoryMib;
  const bool hasPeak = test.hasPeak();
  // Read by channel name: a test without a channel leaves its key out.
  const Series& series = test.series();
  j["test"] = test.kind();
  j["dimensions"] = test.dimensions();
  j["peak_reached"] = test.peaked();
  if (test.endReason() == EndReason::NoPeakByMaxStrain) {
    // No peak: the state at the end under names that cannot be read as a strength.
    const auto atEnd = [&](const char* key, const char* channelName) {
      if (series.hasChannel(channelName)) j[key] = series.last(channelName);
    };
    atEnd("load_at_end_N", channel::kLoad);
    atEnd("stress_at_end_Pa", channel::kStress);
    atEnd("lateral_stress_at_end_Pa", channel::kStressLat);
    atEnd("stress_x_at_end_Pa", channel::kStressX);
    atEnd("stress_z_at_end_Pa", channel::kStressZ);
    atEnd("strain_at_end", channel::kStrainLong);
    atEnd("displacement_at_end_m", channel::kDisplacement);
  } else {
    const auto atPeak = [&](const char* key, const char* channelName) {
      if (series.hasChannel(channelName)) j[key] = hasPeak ? test.atPeak(channelName) : 0.0;
    };
    atPeak("peak_load_N", channel::kLoad);
    atPeak("peak_stress_Pa", channel::kStress);
    atPeak("strength_Pa", channel::kStress);  // the test's nominal strength (docs/tests.md)
    atPeak("lateral_stress_at_peak_Pa", channel::kStressLat);
    atPeak("stress_x_at_peak_Pa", channel::kStressX);  // the 3D biaxial and triaxial tests' lateral stresses
    atPeak("stress_z_at_peak_Pa", channel::kStressZ);
    atPeak("cmod_at_peak_m", channel::kCmod);
    atPeak("strain_at_peak", channel::kStrainLong);
    atPeak("displacement_at_peak_m", channel::kDisplacement);
    if (series.hasChannel(channel::kBrokenBars)) {
      j["broken_bars_at_peak"] = hasPeak ? static_cast<std::size_t>(test.atPeak(channel::kBrokenBars)) : 0;
    }
  }
  j["broken_bars_final"] = c.breaks;
  j["end_reason"] = figures.endReason;
  if (!figures.message.empty()) j["message"] = figures.message;
  j["config"] = config;
  return j;
}

nlohmann::json makeSummary(const LabTest& test, const RunFigures& figures, const nlohmann::json& config,
                           std::size_t subParticles, const CrackAnalysis& cracks) {
  nlohmann::json j = makeRunSummary(test, figures, config);
  j["sub_particles"] = subParticles;
  const Series& series = test.series();
  // The acoustic emission (docs/emission.md): the events of the whole run and the b-value at the
  // peak row (null while fewer than emission.b_window events were closed).
  j["ae_events"] = test.emission().events().size();
  if (series.hasChannel(channel::kBValue)) {
    const double b = test.hasPeak() ? test.atPeak(channel::kBValue) : NAN;
    j["b_value_at_peak"] = std::isfinite(b) ? nlohmann::json(b) : nlohmann::json(nullptr);
  }
  addCrackSummary(cracks, &j);
  addPathSummary(test, &j);
  // The test's own figures of the whole run (the bending test's fracture energy).
  for (const SummaryFigure& figure : test.experiment().summaryFigures(series)) {
    j[figure.name] = finiteOrNull(figure.value);
  }
  return j;
}

void writeJson(const fs::path& file, const nlohmann::json& json) { writeFileAtomically(file, json.dump(2) + "\n"); }

}  // namespace polycrack
