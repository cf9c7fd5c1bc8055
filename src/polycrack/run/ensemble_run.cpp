#include "polycrack/run/ensemble_run.hpp"

#include <algorithm>
#include <exception>
#include <system_error>

#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/run/ensemble_foresight.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace fs = std::filesystem;

bool prepareEnsemble(const EnsembleRequest& request, std::string* error) {
  try {
    if (loadConfig(request.config, request.overrides).specimen.dimensions == 3 && request.foresightLoad > 0.0) {
      *error = request.config.string() + ": " + std::string(kNoForesight3DMessage);
      return false;
    }
  } catch (const ConfigError& e) {
    *error = e.what();
    return false;
  }
  const fs::path runs = request.out / "runs";
  std::error_code ec;
  fs::create_directories(runs, ec);
  if (ec) {
    *error = "cannot create '" + runs.string() + "': " + ec.message();
    return false;
  }
  return true;
}

fs::path realisationDirectory(const fs::path& ensembleDir, const RealisationRecord& realisation) {
  return ensembleDir / "runs" / realisation.runName;
}

int endedRealisationStatus(const fs::path& runDir) {
  RealisationRecord summary;
  std::string endReason;
  if (!readRealisationSummary(runDir, &summary, &endReason) || endReason == "interrupted") return -1;
  return endReason == "unstable" ? kRunUnstable : kRunDone;
}

namespace {

// The run or the resume of a realisation that has not ended, through run/run_request.
RealisationReport runOrResume(const EnsembleRequest& request, const EnsemblePlan& plan, const RealisationRecord& r,
                              const fs::path& dir, const RealisationHooks& hooks) {
  const RunHooks runHooks = hooks.runHooks ? hooks.runHooks(dir) : RunHooks();
  std::error_code ec;
  RunReport run;
  if (fs::exists(dir / kCheckpointFileName, ec)) {
    run = resumeRun(dir, request.threads, runHooks);
  } else {
    // force: a directory of this ensemble left by a killed run is started afresh.
    run = runConfig({request.config, dir, realisationOverrides(plan, r, request.overrides), request.threads, true, {}},
                    runHooks);
  }
  RealisationReport report;
  report.status = run.status;
  if (!run.error.empty()) report.messages.push_back(run.error);
  report.notice = run.notice;
  return report;
}

}  // namespace

RealisationReport runRealisation(const EnsembleRequest& request, const EnsemblePlan& plan, std::size_t index,
                                 const RealisationHooks& hooks) {
  const RealisationRecord& r = plan.realisations.at(index);
  const fs::path dir = realisationDirectory(request.out, r);
  RealisationReport report;
  try {
    const int ended = endedRealisationStatus(dir);
    if (ended >= 0) {
      report.status = ended;
      report.skipped = true;
    } else {
      report = runOrResume(request, plan, r, dir, hooks);
    }
    if (report.status == kRunDone && request.foresightLoad > 0.0) {
      std::string warning = ensureForesight(dir, request.foresightLoad, request.threads);
      if (!warning.empty()) report.messages.push_back(std::move(warning));
    }
  } catch (const std::exception& e) {
    report.status = kRunOutputError;
    report.messages.push_back(dir.string() + ": error: " + e.what());
  }
  return report;
}

std::vector<RealisationRecord> finishedRealisations(const EnsemblePlan& plan) {
  std::vector<RealisationRecord> finished;
  for (const RealisationRecord& r : plan.realisations) {
    if (r.status >= 0) finished.push_back(r);
  }
  return finished;
}

void recordRealisation(const fs::path& ensembleDir, EnsemblePlan& plan, std::size_t index, int status) {
  RealisationRecord& r = plan.realisations.at(index);
  r.status = status;
  std::string endReason;
  readRealisationSummary(realisationDirectory(ensembleDir, r), &r, &endReason);
  writeFileAtomically(ensembleDir / "realisations.csv", realisationsCsv(finishedRealisations(plan), plan.sweepKey));
}

namespace {

// The crack-probability map and the crack scatter of the completed realisations of one swept
// value, on a grid over the bounding box of that value's specimen outline (the width x height
// rectangle without one; of a 3D specimen, its outline's extent in x and y, each cell a column
// through z).
struct SweepValueCracks {
  CrackProbabilityMap map;
  CrackScatter scatter;
};

SweepValueCracks sweepValueCracks(const EnsembleRequest& request, const EnsemblePlan& plan,
                                  std::span<const RealisationRecord> finished, const std::string& value, double cellSize) {
  std::vector<fs::path> runs;
  std::vector<std::string> names;
  for (const RealisationRecord& r : finished) {
    if (r.sweepValue != value || r.status != kRunDone) continue;
    runs.push_back(realisationDirectory(request.out, r));
    names.push_back(r.runName);
  }
  SweepValueCracks cracks;
  try {
    const SimulationParameters p = loadConfig(request.config, sweepValueOverrides(plan, value, request.overrides));
    double x0 = 0.0, y0 = 0.0, x1 = p.specimen.width, y1 = p.specimen.height;
    if (p.specimen.dimensions == 3) {
      // The 3D outline's extent in x and y: the map counts the breaks of each column through z.
      const Outline3D outline = specimenOutline3D(p.specimen);
      x0 = outline.lo.x, y0 = outline.lo.y, x1 = outline.hi.x, y1 = outline.hi.y;
    } else if (!p.specimen.outline.empty()) {
      x0 = x1 = p.specimen.outline.front().x;
      y0 = y1 = p.specimen.outline.front().y;
      for (const Vec2& v : p.specimen.outline) {
        x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
      }
    }
    if (!runs.empty()) {
      cracks.map = crackProbability(runs, x0, y0, x1 - x0, y1 - y0, cellSize);
      cracks.scatter = crackScatter(runs, names, x0, y0, cellSize);
    }
  } catch (const ConfigError&) {
    // An invalid swept value: its realisations failed with status 2; its map stays empty.
  }
  return cracks;
}

}  // namespace

EnsembleAggregates aggregateEnsemble(const EnsembleRequest& request, const EnsemblePlan& plan) {
  const fs::path& dir = request.out;
  const double cellSize =
      request.cellSize > 0.0 ? request.cellSize : loadConfig(request.config, request.overrides).specimen.particleSize;
  const std::vector<RealisationRecord> finished = finishedRealisations(plan);
  writeFileAtomically(dir / "realisations.csv", realisationsCsv(finished, plan.sweepKey));
  std::vector<CrackProbabilityMap> maps;
  std::vector<CrackScatter> scatter;
  for (const std::string& value : plan.sweepValues) {
    SweepValueCracks cracks = sweepValueCracks(request, plan, finished, value, cellSize);
    maps.push_back(std::move(cracks.map));
    scatter.push_back(std::move(cracks.scatter));
  }
  writeFileAtomically(dir / "statistics.csv", statisticsCsv(finished, plan.sweepKey, plan.sweepValues, scatter));
  writeFileAtomically(dir / "crack_probability.csv", crackProbabilityCsv(maps, plan.sweepKey, plan.sweepValues));
  writeFileAtomically(dir / "crack_distances.csv", crackDistancesCsv(scatter, plan.sweepKey, plan.sweepValues));
  EnsembleAggregates aggregates;
  if (request.foresightLoad > 0.0) aggregates.foresight = writeForesightTables(dir, plan, finished);
  return aggregates;
}

}  // namespace polycrack
