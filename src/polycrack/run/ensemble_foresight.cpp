#include "polycrack/run/ensemble_foresight.hpp"

#include <omp.h>

#include <cmath>
#include <exception>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "polycrack/io/formats/atomic_file.hpp"
#include "polycrack/io/config/config.hpp"
#include "polycrack/io/formats/csv_writer.hpp"
#include "polycrack/io/formats/number_format.hpp"
#include "polycrack/run/run_status.hpp"
#include "polycrack/studies/foresight.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace fs = std::filesystem;

std::string ensureForesight(const fs::path& dir, double loadFraction, int threads) {
  try {
    std::ifstream existing(dir / "foresight.json");
    if (existing) {
      const nlohmann::json j = nlohmann::json::parse(existing, nullptr, false);
      if (j.is_object() && j.value("load_fraction", -1.0) == loadFraction) return {};
    }
    // The run's own config.toml: the replay has the run's parameters and specimen, bit for bit.
    const SimulationParameters parameters = loadConfig(dir / "config.toml", {});
    const Specimen specimen = generateSpecimen(parameters.specimen);
    RealisationRecord summary;
    std::string endReason;
    if (!readRealisationSummary(dir, &summary, &endReason)) throw std::runtime_error("no summary.json");
    const CsvTable breaks = readCsvTable(dir / "breaks.csv");
    const std::size_t bondColumn = breaks.columnIndex("bond");
    if (bondColumn == breaks.columnCount()) throw std::runtime_error("breaks.csv has no column bond");
    std::vector<std::uint32_t> broken;
    for (std::size_t r = 0; r < breaks.rowCount(); ++r) broken.push_back(static_cast<std::uint32_t>(breaks.value(r, bondColumn)));
    if (threads > 0) omp_set_num_threads(threads);
    const ForesightResult f = foresightStudy(parameters, specimen, summary.peakLoad, loadFraction, broken);
    nlohmann::json j;
    j["load_fraction"] = f.loadFraction;
    j["step"] = f.step;
    j["load_N"] = std::isfinite(f.load) ? nlohmann::json(f.load) : nlohmann::json(nullptr);
    j["particles"] = f.particles;
    j["positives"] = f.positives;
    j["auc_eps_xx"] = std::isfinite(f.auc) ? nlohmann::json(f.auc) : nlohmann::json(nullptr);
    writeFileAtomically(dir / "foresight.json", j.dump(2) + "\n");
    return {};
  } catch (const std::exception& e) {
    return "warning: " + dir.string() + ": foresight study failed: " + e.what();
  }
}

std::vector<SampleStatistics> writeForesightTables(const fs::path& dir, const EnsemblePlan& plan,
                                                   std::span<const RealisationRecord> finished) {
  const std::string key = plan.sweepKey.empty() ? "" : plan.sweepKey + ",";
  std::string rows = "seed," + key + "load_fraction,step,load_N,particles,positives,auc_eps_xx,run\n";
  std::string stats = key + "realisations,auc_mean,auc_std,auc_min,auc_max\n";
  const auto number = [](const nlohmann::json& j, const char* name) {
    const auto it = j.find(name);
    return it != j.end() && it->is_number() ? it->get<double>() : kNotAvailable;
  };
  std::vector<SampleStatistics> distributions;
  for (const std::string& value : plan.sweepValues) {
    std::vector<double> aucs;
    for (const RealisationRecord& r : finished) {
      if (r.sweepValue != value || r.status != kRunDone) continue;
      std::ifstream in(dir / "runs" / r.runName / "foresight.json");
      const nlohmann::json j = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
      if (!j.is_object()) continue;
      rows += std::to_string(r.seed) + "," + (plan.sweepKey.empty() ? "" : value + ",");
      for (const char* name : {"load_fraction", "step", "load_N", "particles", "positives", "auc_eps_xx"}) {
        appendRoundTrip(rows, number(j, name));
        rows += ',';
      }
      rows += r.runName + "\n";
      if (std::isfinite(number(j, "auc_eps_xx"))) aucs.push_back(number(j, "auc_eps_xx"));
    }
    const SampleStatistics s = sampleStatistics(aucs);
    stats += (plan.sweepKey.empty() ? "" : value + ",") + std::to_string(s.count);
    for (const double v : {s.mean, s.standardDeviation, s.min, s.max}) {
      stats += ',';
      appendRoundTrip(stats, v);
    }
    stats += '\n';
    distributions.push_back(s);
  }
  writeFileAtomically(dir / "foresight.csv", rows);
  writeFileAtomically(dir / "foresight_statistics.csv", stats);
  return distributions;
}

}  // namespace polycrack
