#pragma once
// A calibration search into its directory, whole: what `polycrack calibrate CONFIG --target ...
// | --class ... --out DIR` does, for every front end (the command line, the Python module's
// polycrack.calibrate). Bad input is reported, not printed: the report's error is the one line
// the front end shows (status kRunBadInput), and nothing is written or made before the config,
// the targets and the plan are valid (docs/calibration.md "Calibration to a target").
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/run/run_request.hpp"
#include "polycrack/studies/calibration_search.hpp"

namespace polycrack {

struct CalibrationSearchRequest {
  RunRequest config;          // config (file or text) and overrides; its out and threads are used
  std::string targets;        // "name=value,..." in SI units; empty: none
  std::string concreteClass;  // "C30/37"; empty: none (exactly one of the two is given)
  CalibrationSearchOptions options;  // its `tests` are set from testSize and the config's dimension
  int testSize = 0;           // --test-size N (0: the dimension's default): studies/calibration calibrationTestSizes
  bool plots = true;          // draw the pictures (scripts/plot_calibration.py)
};

struct CalibrationSearchHooks {
  // After the record is read, before the first evaluation: the plan, the evaluations taken from
  // the record, the threads of each test. May be empty.
  std::function<void(const CalibrationSearchPlan&, std::size_t recorded, int threads)> onStart;
  // After every new evaluation, once it is recorded. May be empty.
  std::function<void(const CalibrationSearchPlan&, const std::vector<SearchEvaluation>& history)> onEvaluation;
};

struct CalibrationSearchReport {
  int status = kRunDone;
  std::string error;                  // one line for kRunBadInput, without a program prefix
  std::vector<std::string> notes;     // lines for the user (a class's G_F that is not a target)
  std::vector<std::string> warnings;  // targets not met and why; pictures not drawn
  CalibrationSearchPlan plan;
  CalibrationSearchResult result;     // when status is kRunDone
  nlohmann::json record;              // calibration.json as written
};

// Validates the request, reads DIR/calibration.json of an earlier run of the same input (the
// evaluations it holds are replayed), runs the search, writes calibration.json (after every
// evaluation and at the end), DIR/calibrated.toml and the pictures. Throws what the writers throw.
CalibrationSearchReport runCalibrationSearch(const CalibrationSearchRequest& request, const CalibrationSearchHooks& hooks);

}  // namespace polycrack
