#include "polycrack/reports/crack_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/formats/csv_writer.hpp"

namespace polycrack {

CrackAnalysis analyseCracks(const LabTest& test) {
  const System& s = test.system();
  const SimulationParameters& parameters = test.parameters();
  CrackAnalysis analysis;
  analysis.faces = crackFaces(s);
  CrackOptions options;
  options.particleSize = parameters.specimen.particleSize;
  options.loadingAxis = {0.0, 1.0};
  options.peakLoad = test.hasPeak() && test.series().hasChannel(channel::kLoad) ? test.atPeak(channel::kLoad) : 0.0;
  analysis.pattern = findCracks(analysis.faces, options);

  FailureGeometry geometry;
  geometry.kind = parameters.test.kind;
  geometry.particleSize = parameters.specimen.particleSize;
  geometry.notchDepth = parameters.specimen.notchDepth;
  geometry.boxMin = {INFINITY, INFINITY};
  geometry.boxMax = {-INFINITY, -INFINITY};
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    for (int k = 0; k < s.shape[i].local.count; ++k) {
      const Vec2 p = s.initialPosition[i] + s.shape[i].local[k];
      geometry.boxMin = {std::min(geometry.boxMin.x, p.x), std::min(geometry.boxMin.y, p.y)};
      geometry.boxMax = {std::max(geometry.boxMax.x, p.x), std::max(geometry.boxMax.y, p.y)};
    }
  }
  analysis.failureMode = classifyFailure(analysis.faces, analysis.pattern, geometry);
  return analysis;
}

void writeCracks(const std::filesystem::path& file, const CrackAnalysis& analysis) {
  CsvTable table({"id", "faces", "length_m", "extent_m", "tortuosity", "orientation_deg", "inclination_deg",
                  "orientation_coherence", "trend_deg", "elongation", "span_along_load_m", "span_across_load_m",
                  "x_min_m", "y_min_m", "x_max_m", "y_max_m", "mean_opening_m", "max_opening_m", "mean_sliding_m",
                  "birth_time_s", "birth_load_fraction", "largest_first_time_s", "largest_first_load_fraction",
                  "largest_since_time_s"});
  for (const Crack& c : analysis.pattern.cracks) {
    table.addRow({static_cast<double>(c.id), static_cast<double>(c.faces.size()), c.length, c.extent, c.tortuosity,
                  c.orientationDeg, c.inclinationDeg, c.orientationCoherence, c.trendDeg, c.elongation, c.spanAlongLoad,
                  c.spanAcrossLoad, c.boxMin.x, c.boxMin.y, c.boxMax.x, c.boxMax.y, c.meanOpening, c.maxOpening,
                  c.meanSliding, c.birthTime, c.birthLoadFraction, c.largestFirstTime, c.largestFirstLoadFraction,
                  c.largestSinceTime});
  }
  table.writeAtomically(file);
}

void writeCrackFaces(const std::filesystem::path& file, const CrackAnalysis& analysis) {
  CsvTable table({"bond", "crack", "first", "second", "x0_m", "y0_m", "x1_m", "y1_m", "length_m", "opening_m",
                  "sliding_m", "birth_time_s", "birth_load_N", "reference_length_m"});
  for (std::size_t f = 0; f < analysis.faces.size(); ++f) {
    const CrackFace& face = analysis.faces[f];
    table.addRow({static_cast<double>(face.bond), static_cast<double>(analysis.pattern.crackOfFace[f]),
                  static_cast<double>(face.first), static_cast<double>(face.second), face.start.x, face.start.y,
                  face.end.x, face.end.y, face.length(), face.opening, face.sliding, face.birthTime, face.birthLoad,
                  face.referenceLength});
  }
  table.writeAtomically(file);
}

CrackFaceTable readCrackFaces(const std::filesystem::path& file) {
  const CsvTable table = readCsvTable(file);
  const auto column = [&](const char* name) {
    const std::size_t c = table.columnIndex(name);
    if (c == table.columnCount()) throw std::runtime_error(file.string() + " has no column " + name);
    return c;
  };
  const std::size_t bond = column("bond"), crack = column("crack"), first = column("first"), second = column("second"),
                    x0 = column("x0_m"), y0 = column("y0_m"), x1 = column("x1_m"), y1 = column("y1_m"),
                    opening = column("opening_m"), sliding = column("sliding_m"), time = column("birth_time_s"),
                    load = column("birth_load_N");
  CrackFaceTable out;
  out.faces.resize(table.rowCount());
  out.crack.resize(table.rowCount());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    CrackFace& f = out.faces[r];
    f.bond = static_cast<std::uint32_t>(table.value(r, bond));
    f.first = static_cast<std::uint32_t>(table.value(r, first));
    f.second = static_cast<std::uint32_t>(table.value(r, second));
    f.start = {table.value(r, x0), table.value(r, y0)};
    f.end = {table.value(r, x1), table.value(r, y1)};
    f.opening = table.value(r, opening);
    f.sliding = table.value(r, sliding);
    f.birthTime = table.value(r, time);
    f.birthLoad = table.value(r, load);
    out.crack[r] = static_cast<std::uint32_t>(table.value(r, crack));
  }
  return out;
}

void addCrackSummary(const CrackAnalysis& analysis, nlohmann::json* summary) {
  const CrackPattern& pattern = analysis.pattern;
  double total = 0.0, maxOpening = -INFINITY;
  for (const CrackFace& f : analysis.faces) {
    total += f.length();
    maxOpening = std::max(maxOpening, f.opening);
  }
  nlohmann::json& j = *summary;
  j["cracks"] = pattern.cracks.size();
  j["largest_crack"] = pattern.cracks.empty() ? nlohmann::json(nullptr) : nlohmann::json(pattern.largest);
  j["crack_length_m"] = total;
  j["largest_crack_length_m"] = pattern.cracks.empty() ? 0.0 : pattern.cracks[pattern.largest].length;
  if (analysis.faces.empty()) {
    j["crack_orientation_deg"] = nullptr;
    j["max_opening_m"] = nullptr;
  } else {
    j["crack_orientation_deg"] = meanFaceOrientationDeg(analysis.faces, {0.0, 1.0});
    j["max_opening_m"] = maxOpening;
  }
  j["failure_mode"] = std::string(failureModeName(analysis.failureMode));
}

}  // namespace polycrack
