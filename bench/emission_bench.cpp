// The acoustic-emission catalogue's cost per run (docs/emission.md "Cost"): the breaks of a run
// clustered row by row and the b-value of every row, as LabTest does. The breaks are those of a
// breaks.csv named by $POLYCRACK_BREAKS (e.g. a run of examples/cube.toml; its rows, 162 for the
// cube, by $POLYCRACK_ROWS), else a synthetic sequence of the cube's size: 1,600 breaks in 160
// bursts of 10 along short cracks, on 162 rows.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <vector>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/core/rng.hpp"
#include "polycrack/formats/csv_writer.hpp"

namespace polycrack {
namespace {

std::vector<BondBreak> benchBreaks() {
  std::vector<BondBreak> breaks;
  if (const char* file = std::getenv("POLYCRACK_BREAKS")) {
    const CsvTable t = readCsvTable(file);
    const std::size_t time = t.columnIndex("time_s"), x = t.columnIndex("x_m"), y = t.columnIndex("y_m");
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
      BondBreak b;
      b.time = t.value(r, time);
      b.midpoint = {t.value(r, x), t.value(r, y)};
      b.energy = 1e-3;
      b.force = {1.0e3, 0.0};
      b.chord = {1.4e-3, 0.0};
      breaks.push_back(b);
    }
    return breaks;
  }
  Rng rng(1);
  double t = 0.0;
  for (int burst = 0; burst < 160; ++burst) {
    t += 1.0e-5 * (1.0 + rng.uniform01());
    Vec2 at{rng.uniform(0.0, 0.1), rng.uniform(0.0, 0.1)};
    for (int k = 0; k < 10; ++k) {
      BondBreak b;
      b.time = t + 2.5e-7 * k;
      at += Vec2{1.4e-3 * rng.uniform(-1.0, 1.0), 1.4e-3 * rng.uniform(-1.0, 1.0)};
      b.midpoint = at;
      b.energy = rng.uniform(1e-4, 1e-2);
      b.force = {rng.uniform(0.0, 1e4), rng.uniform(-1e3, 1e3)};
      b.chord = {1.4e-3, 0.0};
      breaks.push_back(b);
    }
  }
  return breaks;
}

void BM_EmissionPerRun(benchmark::State& state) {
  const std::vector<BondBreak> breaks = benchBreaks();
  const char* rowsText = std::getenv("POLYCRACK_ROWS");
  const std::size_t rows = rowsText ? static_cast<std::size_t>(std::atol(rowsText)) : 162;
  const double end = breaks.back().time * 1.0001;
  for (auto _ : state) {
    EventCatalogue catalogue({2.0 * 1.4e-3, 3.21e-6});
    double b = 0.0;
    std::size_t fed = 0;
    for (std::size_t r = 1; r <= rows; ++r) {
      const double time = end * static_cast<double>(r) / static_cast<double>(rows);
      while (fed < breaks.size() && breaks[fed].time <= time) ++fed;
      catalogue.update(std::span<const BondBreak>(breaks.data(), fed));
      b += catalogue.bValue(time, 30);
    }
    benchmark::DoNotOptimize(b);
    benchmark::DoNotOptimize(catalogue.events().size());
  }
  state.counters["breaks"] = static_cast<double>(breaks.size());
}
BENCHMARK(BM_EmissionPerRun)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace polycrack
