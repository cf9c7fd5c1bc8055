#pragma once
// The outputs of `polycrack calibrate` (docs/calibration.md), names are a contract:
//   DIR/calibration.json              the macroscopic properties, the fit windows, both tests
//   DIR/calibration_compression.csv   the compression test's series (columns of series.csv)
//   DIR/calibration_brazilian.csv     the Brazilian test's series (columns of series.csv)
// and the table printed on the terminal. Every file is written whole and renamed (atomic_file).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "polycrack/studies/calibration.hpp"

namespace polycrack {

// calibration.json: values in SI units, key suffixes name the unit (_Pa, _m, _s); a value that
// could not be measured is null. `config` is the resolved config (parametersToJson).
nlohmann::json calibrationToJson(const CalibrationResult& result, const nlohmann::json& config);

// Writes calibration.json and the two CSV series into `dir` (which must exist).
void writeCalibrationOutputs(const std::filesystem::path& dir, const CalibrationResult& result,
                             const nlohmann::json& config);

// The table of the properties with units and how each was measured, one line each.
std::string calibrationTable(const CalibrationResult& result);

}  // namespace polycrack
