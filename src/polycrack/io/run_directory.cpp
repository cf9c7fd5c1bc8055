#include "polycrack/io/run_directory.hpp"

#include <system_error>

#include "polycrack/io/atomic_file.hpp"
#include "polycrack/io/csv_writer.hpp"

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
    for (const char* name : {"summary.json", "series.csv", "breaks.csv", "config.toml", "checkpoint.bin"}) fs::remove(dir / name, ec);
    for (const char* name : {"vtk", "pictures"}) fs::remove_all(dir / name, ec);
  }
  for (const fs::path& d : {dir, dir / "vtk", dir / "pictures"}) {
    fs::create_directories(d, ec);
    if (ec) throw OutputDirectoryError("cannot create output directory '" + d.string() + "': " + ec.message());
  }
}

void writeSeries(const fs::path& file, const std::vector<SeriesRow>& rows) {
  CsvTable table({"time_s", "displacement_m", "load_N", "stress_Pa", "strain_long", "strain_lat", "strain_ratio",
                  "broken_bars", "kinetic_energy_J", "contacts", "step", "load_lower_N", "strain_long_platen",
                  "strain_ratio_rve", "load_upper_N"});
  for (const SeriesRow& r : rows) {
    table.addRow({r.time, r.displacement, r.load, r.stress, r.strainLong, r.strainLat, r.strainRatio,
                  static_cast<double>(r.brokenBars), r.kineticEnergy, static_cast<double>(r.contacts),
                  static_cast<double>(r.step), r.loadLower, r.strainLongPlaten, r.strainRatioRve, r.loadUpper});
  }
  table.writeAtomically(file);
}

void writeBreaks(const fs::path& file, const std::vector<BondBreak>& breaks) {
  CsvTable table({"time_s", "x_m", "y_m", "angle_rad", "load_N", "step", "bond", "strain"});
  for (const BondBreak& b : breaks) {
    table.addRow({b.time, b.midpoint.x, b.midpoint.y, b.angle, b.load, static_cast<double>(b.step),
                  static_cast<double>(b.bond), b.strain});
  }
  table.writeAtomically(file);
}

nlohmann::json makeSummary(const CompressionTest& test, const RunFigures& figures, const nlohmann::json& config,
                           std::size_t subParticles) {
  const System& s = test.system();
  nlohmann::json j;
  j["particles"] = s.particleCount();
  j["sub_particles"] = subParticles;
  j["bars"] = s.bonds.size();
  j["steps"] = s.stepCount;
  j["dt_s"] = s.timeStep;
  j["wall_s"] = figures.wallSeconds;
  j["threads"] = figures.threads;
  j["particle_steps_per_s"] = figures.wallSeconds > 0.0
                                  ? static_cast<double>(s.stepCount) * s.particleCount() / figures.wallSeconds
                                  : 0.0;
  j["peak_memory_mib"] = figures.peakMemoryMib;
  const bool hasPeak = test.hasPeak();
  j["peak_load_N"] = hasPeak ? test.peak().load : 0.0;
  j["peak_stress_Pa"] = hasPeak ? test.peak().stress : 0.0;
  j["strain_at_peak"] = hasPeak ? test.peak().strainLong : 0.0;
  j["displacement_at_peak_m"] = hasPeak ? test.peak().displacement : 0.0;
  j["broken_bars_at_peak"] = hasPeak ? test.peak().brokenBars : 0;
  j["broken_bars_final"] = s.breaks.size();
  j["end_reason"] = figures.endReason;
  if (!figures.message.empty()) j["message"] = figures.message;
  j["config"] = config;
  return j;
}

void writeJson(const fs::path& file, const nlohmann::json& json) { writeFileAtomically(file, json.dump(2) + "\n"); }

}  // namespace polycrack
