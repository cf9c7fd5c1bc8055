#pragma once
// The record and outputs of `polycrack calibrate --target/--class` (docs/calibration.md
// "Calibration to a target"); names are a contract:
//   DIR/calibration.json   targets, achieved (mean over seeds), std, seeds, parameters (name,
//                          value, bounds), converged, evaluations, history (every evaluation),
//                          and `input` (what the search was started with: config, targets, seeds,
//                          tolerance, the tests' sizes), which a continued search must match.
// calibration.json is rewritten (temporary file and rename) after every evaluation, so an
// interrupted search leaves the evaluations it finished; readCalibrationRecord hands them back.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/studies/calibration_search.hpp"

namespace polycrack {

// What a search starts from; two searches with equal inputs give the same evaluations.
nlohmann::json calibrationSearchInput(const CalibrationSearchPlan& plan, const CalibrationSearchOptions& options,
                                      const nlohmann::json& config);

// calibration.json of a search: `history` and the best evaluation of it. `complete` is false
// while the search runs (the record of an unfinished search); `extra` is merged in (the class's
// values, the targets left out).
nlohmann::json calibrationSearchToJson(const CalibrationSearchPlan& plan, const CalibrationSearchOptions& options,
                                       const nlohmann::json& input, const std::vector<SearchEvaluation>& history,
                                       const CalibrationSearchResult* finished, const nlohmann::json& extra);

// Why each target the best evaluation misses is missed, one line each ("f_c: 31.2 MPa, 18 % low:
// bonds.max_rotation at its upper bound 0.03 rad").
std::vector<std::string> unmetTargets(const CalibrationSearchPlan& plan, const CalibrationSearchOptions& options,
                                      const CalibrationSearchResult& result);

// The evaluations recorded in DIR/calibration.json: none when there is no file; the history when
// its `input` equals `input`. Throws std::runtime_error (one line naming the file) when the file
// cannot be read as a record or is a search of another input.
std::vector<SearchEvaluation> readCalibrationRecord(const std::filesystem::path& dir, const CalibrationSearchPlan& plan,
                                                    const nlohmann::json& input);

// Writes calibration.json into `dir` (which must exist), atomically.
void writeCalibrationRecord(const std::filesystem::path& dir, const nlohmann::json& record);

// The table of targets, achieved values and misses, and the parameters, for the terminal.
std::string calibrationSearchTable(const CalibrationSearchPlan& plan, const CalibrationSearchResult& result);

}  // namespace polycrack
