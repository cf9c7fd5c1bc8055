#include "polycrack/reports/ensemble_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "polycrack/analysis/crack_pattern_distance.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/reports/crack_report.hpp"
#include "polycrack/reports/plot_process.hpp"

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

SampleStatistics sampleStatistics(std::span<const double> values) {
  SampleStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standardDeviation = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  s.coefficientOfVariation = s.mean != 0.0 ? s.standardDeviation / std::abs(s.mean) : kNotAvailable;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

CrackScatter crackScatter(std::span<const fs::path> runDirs, std::span<const std::string> runNames, double originX,
                          double originY, double cellSize) {
  std::vector<std::vector<CrackFace>> patterns;
  std::vector<std::string> names;
  for (std::size_t r = 0; r < runDirs.size(); ++r) {
    try {
      patterns.push_back(readCrackFaces(runDirs[r] / "crack_faces.csv").faces);
      names.push_back(runNames[r]);
    } catch (const std::exception&) {
      // No crack analysis in this run directory: left out.
    }
  }
  CrackScatter scatter;
  std::vector<double> distances, overlaps;
  for (std::size_t a = 0; a < patterns.size(); ++a) {
    for (std::size_t b = a + 1; b < patterns.size(); ++b) {
      CrackPairDistance pair{names[a], names[b], meanFaceDistance(patterns[a], patterns[b]),
                             crackedCellOverlap(patterns[a], patterns[b], {originX, originY}, cellSize)};
      if (std::isfinite(pair.distance)) distances.push_back(pair.distance);
      overlaps.push_back(pair.overlap);
      scatter.pairs.push_back(std::move(pair));
    }
  }
  scatter.distance = sampleStatistics(distances);
  scatter.overlap = sampleStatistics(overlaps);
  return scatter;
}

std::string crackDistancesCsv(std::span<const CrackScatter> scatter, std::string_view sweepKey,
                              std::span<const std::string> sweepValues) {
  std::string text;
  if (!sweepKey.empty()) text.append(sweepKey).append(",");
  text += "run_a,run_b,crack_distance_m,crack_overlap\n";
  for (std::size_t v = 0; v < scatter.size(); ++v) {
    for (const CrackPairDistance& pair : scatter[v].pairs) {
      if (!sweepKey.empty()) text += sweepValues[v] + ",";
      text += pair.runA + "," + pair.runB + ",";
      appendRoundTrip(text, pair.distance);
      text += ',';
      appendRoundTrip(text, pair.overlap);
      text += '\n';
    }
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

CrackProbabilityMap crackProbability(std::span<const fs::path> runDirs, double x0, double y0, double width,
                                     double height, double cellSize) {
  CrackProbabilityMap map;
  map.x0 = x0;
  map.y0 = y0;
  map.cellSize = cellSize;
  map.nx = static_cast<std::size_t>(std::max(1.0, std::ceil(width / cellSize - 1e-9)));
  map.ny = static_cast<std::size_t>(std::max(1.0, std::ceil(height / cellSize - 1e-9)));
  map.runs = runDirs.size();
  std::vector<std::size_t> hits(map.nx * map.ny, 0);
  const auto cellIndex = [&](double coordinate, double origin, std::size_t cells) {
    // clamped while a double: NaN (a coordinate read as nan) to cell 0, never cast
    const double i = std::floor((coordinate - origin) / cellSize);
    if (!(i > 0.0)) return std::size_t{0};
    return static_cast<std::size_t>(std::min(i, static_cast<double>(cells - 1)));
  };
  for (const fs::path& dir : runDirs) {
    const CsvTable breaks = readCsvTable(dir / "breaks.csv");
    const std::size_t xColumn = breaks.columnIndex("x_m"), yColumn = breaks.columnIndex("y_m");
    if (xColumn == breaks.columnCount() || yColumn == breaks.columnCount()) {
      throw std::runtime_error((dir / "breaks.csv").string() + ": no columns x_m and y_m");
    }
    std::set<std::size_t> cells;  // each run counts once per cell
    for (std::size_t row = 0; row < breaks.rowCount(); ++row) {
      cells.insert(cellIndex(breaks.value(row, yColumn), y0, map.ny) * map.nx +
                   cellIndex(breaks.value(row, xColumn), x0, map.nx));
    }
    for (const std::size_t c : cells) ++hits[c];
  }
  map.fraction.resize(hits.size());
  for (std::size_t c = 0; c < hits.size(); ++c) {
    map.fraction[c] = map.runs > 0 ? static_cast<double>(hits[c]) / static_cast<double>(map.runs) : kNotAvailable;
  }
  return map;
}

std::string crackProbabilityCsv(std::span<const CrackProbabilityMap> maps, std::string_view sweepKey,
                                std::span<const std::string> sweepValues) {
  std::string text;
  if (!sweepKey.empty()) text.append(sweepKey).append(",");
  text += "ix,iy,x_m,y_m,runs,fraction\n";
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const CrackProbabilityMap& map = maps[m];
    for (std::size_t iy = 0; iy < map.ny; ++iy) {
      for (std::size_t ix = 0; ix < map.nx; ++ix) {
        if (!sweepKey.empty()) text += sweepValues[m] + ",";
        text += std::to_string(ix) + "," + std::to_string(iy) + ",";
        appendRoundTrip(text, map.x0 + (static_cast<double>(ix) + 0.5) * map.cellSize);
        text += ',';
        appendRoundTrip(text, map.y0 + (static_cast<double>(iy) + 0.5) * map.cellSize);
        text += "," + std::to_string(map.runs) + ",";
        appendRoundTrip(text, map.fraction[iy * map.nx + ix]);
        text += '\n';
      }
    }
  }
  return text;
}

bool drawEnsemblePlots(const fs::path& dir) {
  if (const std::optional<std::string> failure = runPlotScript("plot_ensemble.py", dir)) {
    std::fprintf(stderr, "polycrack: warning: the ensemble pictures were not drawn: %s\n", failure->c_str());
    return false;
  }
  return true;
}

}  // namespace polycrack
