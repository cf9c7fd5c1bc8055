#include "polycrack/run/realisation_record.hpp"

#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/formats/number_format.hpp"

namespace polycrack {
namespace fs = std::filesystem;

std::string realisationRunName(std::string_view sweepValue, std::int64_t seed) {
  std::string name;
  for (const char c : sweepValue) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '+' || c == '-';
    name += keep ? c : '_';
  }
  if (!name.empty()) name += '_';
  return name + "seed" + std::to_string(seed);
}

bool readRealisationSummary(const fs::path& runDir, RealisationRecord* record, std::string* endReason) {
  std::ifstream in(runDir / "summary.json", std::ios::binary);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return false;
  const auto number = [&](const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : kNotAvailable;
  };
  record->particles = number("particles");
  record->peakLoad = number("peak_load_N");
  record->peakStress = number("peak_stress_Pa");
  record->strainAtPeak = number("strain_at_peak");
  record->brokenBarsFinal = number("broken_bars_final");
  if (endReason != nullptr) *endReason = j.value("end_reason", std::string());
  return true;
}

std::string realisationsCsv(std::span<const RealisationRecord> records, std::string_view sweepKey) {
  std::string text = "seed,";
  if (!sweepKey.empty()) text.append(sweepKey).append(",");
  text += "particles,peak_load_N,peak_stress_Pa,strain_at_peak,broken_bars_final,status,run\n";
  for (const RealisationRecord& r : records) {
    text += std::to_string(r.seed) + ",";
    if (!sweepKey.empty()) text += r.sweepValue + ",";
    for (const double v : {r.particles, r.peakLoad, r.peakStress, r.strainAtPeak, r.brokenBarsFinal}) {
      appendRoundTrip(text, v);
      text += ',';
    }
    text += std::to_string(r.status) + "," + r.runName + "\n";
  }
  return text;
}

std::string statisticsCsv(std::span<const RealisationRecord> records, std::string_view sweepKey,
                          std::span<const std::string> sweepValues, std::span<const CrackScatter> scatter) {
  static const char* const kQuantities[] = {"peak_stress_Pa", "strain_at_peak", "broken_bars_final"};
  std::string text;
  if (!sweepKey.empty()) text.append(sweepKey).append(",");
  text += "realisations,failed,particles_mean";
  for (const char* q : kQuantities) {
    for (const char* s : {"_mean", "_std", "_cv", "_min", "_max"}) text.append(",").append(q).append(s);
  }
  text += ",crack_pairs";
  for (const char* q : {"crack_distance_m", "crack_overlap"}) {
    for (const char* s : {"_mean", "_std", "_min", "_max"}) text.append(",").append(q).append(s);
  }
  text += '\n';
  std::size_t row = 0;
  const std::vector<std::string> noSweep{std::string()};
  for (const std::string& value : sweepKey.empty() ? std::span<const std::string>(noSweep) : sweepValues) {
    std::vector<double> particles, stress, strain, broken;
    std::size_t failed = 0;
    for (const RealisationRecord& r : records) {
      if (r.sweepValue != value) continue;
      if (r.status != 0) {
        ++failed;
        continue;
      }
      particles.push_back(r.particles);
      stress.push_back(r.peakStress);
      strain.push_back(r.strainAtPeak);
      broken.push_back(r.brokenBarsFinal);
    }
    if (!sweepKey.empty()) text += value + ",";
    text += std::to_string(stress.size()) + "," + std::to_string(failed) + ",";
    appendRoundTrip(text, sampleStatistics(particles).mean);
    for (const std::vector<double>* column : {&stress, &strain, &broken}) {
      const SampleStatistics s = sampleStatistics(*column);
      appendColumns(text, {s.mean, s.standardDeviation, s.coefficientOfVariation, s.min, s.max});
    }
    const CrackScatter none;
    const CrackScatter& crack = row < scatter.size() ? scatter[row] : none;
    text += "," + std::to_string(crack.pairs.size());
    for (const SampleStatistics* s : {&crack.distance, &crack.overlap}) {
      appendColumns(text, {s->mean, s->standardDeviation, s->min, s->max});
    }
    text += '\n';
    ++row;
  }
  return text;
}

}  // namespace polycrack
