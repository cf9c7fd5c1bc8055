#include "polycrack/run/ensemble_foresight.hpp"

#include <cmath>
#include <exception>
#include <fstream>
#include <iterator>
#include <system_error>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/reports/crack_report.hpp"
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
      // A study of this load fraction with every score and label of this version is kept.
      if (j.is_object() && j.value("load_fraction", -1.0) == loadFraction &&
          j.contains("auc_ae_density_macro"))
        return {};
    }
    // The run's own config.toml: the replay has the run's parameters and specimen, bit for bit.
    SimulationParameters parameters = loadConfig(dir / "config.toml", {});
    if (threads > 0) parameters.run.threads = threads;  // the replay's own team; no result depends on it
    const Specimen specimen = generateSpecimen(parameters.specimen);
    RealisationRecord summary;
    std::string endReason;
    if (!readRealisationSummary(dir, &summary, &endReason)) throw std::runtime_error("no summary.json");
    const CsvTable breaks = readCsvTable(dir / "breaks.csv");
    const std::size_t bondColumn = breaks.columnIndex("bond");
    if (bondColumn == breaks.columnCount()) throw std::runtime_error("breaks.csv has no column bond");
    std::vector<std::uint32_t> broken;
    for (std::size_t r = 0; r < breaks.rowCount(); ++r) broken.push_back(static_cast<std::uint32_t>(breaks.value(r, bondColumn)));
    // The macro-crack: the faces of summary.json's largest_crack in crack_faces.csv (none in the
    // run directories written without the crack analysis: the macro AUCs are then null).
    std::vector<std::uint32_t> macroCrack;
    std::ifstream summaryFile(dir / "summary.json");
    const nlohmann::json summaryJson = nlohmann::json::parse(summaryFile, nullptr, false);
    std::error_code ec;
    if (summaryJson.is_object() && summaryJson.contains("largest_crack") && summaryJson["largest_crack"].is_number() &&
        fs::exists(dir / "crack_faces.csv", ec)) {
      const auto largest = summaryJson["largest_crack"].get<std::uint32_t>();
      const CrackFaceTable faces = readCrackFaces(dir / "crack_faces.csv");
      for (std::size_t f = 0; f < faces.faces.size(); ++f) {
        if (faces.crack[f] == largest) macroCrack.push_back(faces.faces[f].bond);
      }
    }
    const ForesightResult f = foresightStudy(parameters, specimen, summary.peakLoad, loadFraction, broken, macroCrack);
    const auto orNull = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j;
    j["load_fraction"] = f.loadFraction;
    j["step"] = f.step;
    j["load_N"] = std::isfinite(f.load) ? nlohmann::json(f.load) : nlohmann::json(nullptr);
    j["particles"] = f.particles;
    j["positives"] = f.positives;
    j["positives_macro"] = f.positivesMacro;
    j["auc_eps_xx"] = orNull(f.auc);
    j["auc_eps_1"] = orNull(f.aucPrincipal);
    j["auc_eps_xx_macro"] = orNull(f.aucMacro);
    j["auc_eps_1_macro"] = orNull(f.aucPrincipalMacro);
    j["auc_ae_density"] = orNull(f.aucEmission);
    j["auc_ae_density_macro"] = orNull(f.aucEmissionMacro);
    writeFileAtomically(dir / "foresight.json", j.dump(2) + "\n");
    return {};
  } catch (const std::exception& e) {
    return "warning: " + dir.string() + ": foresight study failed: " + e.what();
  }
}

std::vector<ForesightStatistics> writeForesightTables(const fs::path& dir, const EnsemblePlan& plan,
                                                      std::span<const RealisationRecord> finished) {
  // The six AUCs of foresight.json: eps_xx, eps_1 and the AE density predicting any broken bar and
  // the macro-crack.
  static const char* const kAucs[] = {"auc_eps_xx",      "auc_eps_1",      "auc_eps_xx_macro",
                                      "auc_eps_1_macro", "auc_ae_density", "auc_ae_density_macro"};
  const std::string key = plan.sweepKey.empty() ? "" : plan.sweepKey + ",";
  std::string rows = "seed," + key + "load_fraction,step,load_N,particles,positives,positives_macro";
  for (const char* auc : kAucs) rows.append(",").append(auc);
  rows += ",run\n";
  // auc_* of eps_xx and any broken bar, as before the macro label; then each of the others.
  std::string stats = key + "realisations,auc_mean,auc_std,auc_min,auc_max";
  for (const char* auc :
       {"auc_eps_1", "auc_eps_xx_macro", "auc_eps_1_macro", "auc_ae_density", "auc_ae_density_macro"}) {
    for (const char* s : {"_count", "_mean", "_std", "_min", "_max"}) stats.append(",").append(auc).append(s);
  }
  stats += '\n';
  const auto number = [](const nlohmann::json& j, const char* name) {
    const auto it = j.find(name);
    return it != j.end() && it->is_number() ? it->get<double>() : kNotAvailable;
  };
  const auto appendStatistics = [](std::string& line, const SampleStatistics& s) {
    appendColumns(line, {s.mean, s.standardDeviation, s.min, s.max});
  };
  std::vector<ForesightStatistics> distributions;
  for (const std::string& value : plan.sweepValues) {
    std::vector<double> aucs[std::size(kAucs)];
    for (const RealisationRecord& r : finished) {
      if (r.sweepValue != value || r.status != kRunDone) continue;
      std::ifstream in(dir / "runs" / r.runName / "foresight.json");
      const nlohmann::json j = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
      if (!j.is_object()) continue;
      rows += std::to_string(r.seed) + "," + (plan.sweepKey.empty() ? "" : value + ",");
      for (const char* name : {"load_fraction", "step", "load_N", "particles", "positives", "positives_macro"}) {
        appendRoundTrip(rows, number(j, name));
        rows += ',';
      }
      for (std::size_t a = 0; a < std::size(kAucs); ++a) {
        appendRoundTrip(rows, number(j, kAucs[a]));
        rows += ',';
        if (std::isfinite(number(j, kAucs[a]))) aucs[a].push_back(number(j, kAucs[a]));
      }
      rows += r.runName + "\n";
    }
    const ForesightStatistics f{sampleStatistics(aucs[0]), sampleStatistics(aucs[1]),
                                sampleStatistics(aucs[2]), sampleStatistics(aucs[3]),
                                sampleStatistics(aucs[4]), sampleStatistics(aucs[5])};
    stats += (plan.sweepKey.empty() ? "" : value + ",") + std::to_string(f.lateralAny.count);
    appendStatistics(stats, f.lateralAny);
    for (const SampleStatistics* other :
         {&f.principalAny, &f.lateralMacro, &f.principalMacro, &f.emissionAny, &f.emissionMacro}) {
      stats += "," + std::to_string(other->count);
      appendStatistics(stats, *other);
    }
    stats += '\n';
    distributions.push_back(f);
  }
  writeFileAtomically(dir / "foresight.csv", rows);
  writeFileAtomically(dir / "foresight_statistics.csv", stats);
  return distributions;
}

}  // namespace polycrack
