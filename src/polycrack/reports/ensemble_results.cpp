#include "polycrack/reports/ensemble_results.hpp"

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/reports/crack_report.hpp"
#include "polycrack/reports/plot_process.hpp"

namespace polycrack {
namespace fs = std::filesystem;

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
  return crackScatter(std::span<const std::vector<CrackFace>>(patterns), names, originX, originY, cellSize);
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

CrackProbabilityMap crackProbability(std::span<const fs::path> runDirs, double x0, double y0, double width,
                                     double height, double cellSize) {
  std::vector<std::vector<Vec2>> midpoints;
  for (const fs::path& dir : runDirs) {
    const CsvTable breaks = readCsvTable(dir / "breaks.csv");
    const std::size_t xColumn = breaks.columnIndex("x_m"), yColumn = breaks.columnIndex("y_m");
    if (xColumn == breaks.columnCount() || yColumn == breaks.columnCount()) {
      throw std::runtime_error((dir / "breaks.csv").string() + ": no columns x_m and y_m");
    }
    std::vector<Vec2>& points = midpoints.emplace_back();
    for (std::size_t row = 0; row < breaks.rowCount(); ++row) {
      points.push_back({breaks.value(row, xColumn), breaks.value(row, yColumn)});
    }
  }
  return crackProbability(std::span<const std::vector<Vec2>>(midpoints), x0, y0, width, height, cellSize);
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
