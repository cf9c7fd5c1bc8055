#include "polycrack/reports/calibration_report.hpp"

#include <cmath>
#include <cstdio>

#include "polycrack/reports/run_directory.hpp"

namespace polycrack {
namespace {

// A number, or null when it is not finite (not measured).
nlohmann::json numberOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json testToJson(const VirtualTestRun& run) {
  nlohmann::json j;
  j["width_m"] = run.width;
  j["height_m"] = run.height;
  j["particles"] = run.particles;
  j["bars"] = run.bonds;
  j["steps"] = run.steps;
  j["dt_s"] = run.timeStep;
  j["platen_velocity_m_per_s"] = run.platenVelocity;
  j["series_rows"] = run.series.rowCount();
  j["end_reason"] = endReasonName(run.endReason);
  j["peak_reached"] = run.peakReached();
  j["peak_load_N"] = run.series.empty() ? nlohmann::json() : nlohmann::json(run.peakLoad);
  j["peak_row"] = run.peakRow;
  j["broken_bars_at_peak"] = run.series.empty() ? 0 : static_cast<std::size_t>(run.atPeak(channel::kBrokenBars));
  j["wall_s"] = run.wallSeconds;
  if (!run.instability.empty()) j["message"] = run.instability;
  return j;
}

std::string fixed(double value, double scale, const char* format) {
  if (!std::isfinite(value)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, format, value * scale);
  return b;
}

}  // namespace

nlohmann::json calibrationToJson(const CalibrationResult& r, const nlohmann::json& config) {
  const CalibrationOptions& o = r.options;
  const ElasticFit& e = r.elastic;
  nlohmann::json j;
  j["youngs_modulus_Pa"] = numberOrNull(e.youngsModulus);
  j["youngs_modulus_platen_Pa"] = numberOrNull(e.youngsModulusPlaten);
  j["poisson_ratio"] = numberOrNull(e.poissonRatio);
  j["strain_ratio_rve"] = numberOrNull(e.strainRatioRve);
  j["compressive_strength_Pa"] = numberOrNull(r.compression.series.empty() ? NAN : r.compressiveStrength);
  j["compressive_peak_reached"] = r.compression.peakReached();
  j["strain_at_peak"] = numberOrNull(r.compression.series.empty() ? NAN : r.strainAtPeak);
  j["strain_at_peak_platen"] = numberOrNull(r.compression.series.empty() ? NAN : r.strainAtPeakPlaten);
  const bool threeD = r.dimensions == 3;
  if (threeD) {
    // f_t of the direct tension test, f_ct,sp of the Brazilian cylinder beside it
    j["tensile_strength_Pa"] = numberOrNull(r.tension.series.empty() ? NAN : r.directTensileStrength);
    j["tensile_peak_reached"] = r.tension.peakReached();
    j["splitting_tensile_strength_Pa"] = numberOrNull(r.brazilian.series.empty() ? NAN : r.tensileStrength);
    j["splitting_peak_reached"] = r.brazilian.peakReached();
  } else {
    j["tensile_strength_Pa"] = numberOrNull(r.brazilian.series.empty() ? NAN : r.tensileStrength);
    j["tensile_peak_reached"] = r.brazilian.peakReached();
  }
  j["strain_rate_per_s"] = r.strainRate;
  j["elastic_fit"] = {{"stress_low_Pa", e.stressLow},
                      {"stress_high_Pa", e.stressHigh},
                      {"window_fraction_of_peak", {o.elasticLow, o.elasticHigh}},
                      {"rows", e.rows},
                      {"r2", numberOrNull(e.r2)}};
  j["quasi_static_min_transit_times"] = CalibrationResult::kMinTransitTimes;
  nlohmann::json compression = testToJson(r.compression);
  compression["transit_times_to_peak"] = numberOrNull(r.compressionTransitTimes);
  compression["specimen"] = threeD ? "cube" : "square";
  compression["side_particle_sizes"] = o.compressionSide;
  j["compression_test"] = compression;
  nlohmann::json brazilian = testToJson(r.brazilian);
  brazilian["specimen"] = threeD ? "cylinder lying along z between two strips" : "flattened disc";
  brazilian["diameter_m"] = r.discDiameter;
  brazilian["diameter_particle_sizes"] = o.discDiameter;
  if (threeD) {
    brazilian["length_m"] = r.cylinderLength;
    brazilian["strip_width_m"] = o.flatWidth * r.discDiameter;
  } else {
    brazilian["flat_width_m"] = o.flatWidth * r.discDiameter;
  }
  brazilian["central_break_fraction_at_peak"] = r.brazilianCentralBreakFraction;
  brazilian["transit_times_to_peak"] = numberOrNull(r.brazilianTransitTimes);
  j["brazilian_test"] = brazilian;
  if (threeD) {
    nlohmann::json tension = testToJson(r.tension);
    tension["specimen"] = "square prism between two grips";
    tension["section_m2"] = r.tensionArea;
    tension["grip_length_m"] = 2.0 * r.thickness / o.compressionSide;  // 2 a
    tension["transit_times_to_peak"] = numberOrNull(r.tensionTransitTimes);
    j["tension_test"] = tension;
    j["dimensions"] = 3;
  }
  j["thickness_m"] = r.thickness;
  j["strain_per_row"] = o.strainPerRow;
  j["max_strain"] = o.maxStrain;
  j["end_load_fraction"] = o.endLoadFraction;
  nlohmann::json verdicts = nlohmann::json::array();
  for (const CalibrationVerdict& v : calibrationVerdicts(r)) {
    verdicts.push_back({{"kind", calibrationVerdictName(v.kind)}, {"test", v.test}, {"message", v.message}});
  }
  j["verdicts"] = verdicts;
  j["config"] = config;
  return j;
}

void writeCalibrationOutputs(const std::filesystem::path& dir, const CalibrationResult& result,
                             const nlohmann::json& config) {
  writeSeries(dir / "calibration_compression.csv", result.compression.series);
  writeSeries(dir / "calibration_brazilian.csv", result.brazilian.series);
  if (result.dimensions == 3) writeSeries(dir / "calibration_tension.csv", result.tension.series);
  writeJson(dir / "calibration.json", calibrationToJson(result, config));
}

namespace {

std::string tableRow(const char* name, const std::string& value, const char* unit, const std::string& how) {
  char line[400];
  std::snprintf(line, sizeof line, "  %-26s %10s  %-9s %s\n", name, value.c_str(), unit, how.c_str());
  return line;
}

// The rows of the compression test: the column heads, E, E from the platens, nu (measured as
// `ratioHow`), the RVE ratio (the plane's), f_c (`strengthHow`) and the strain at the peak.
std::string compressionRows(const CalibrationResult& r, const char* ratioHow, const char* strengthHow) {
  const ElasticFit& e = r.elastic;
  const bool haveC = !r.compression.series.empty();
  std::string out = tableRow("property", "value", "unit", "measured");
  char how[200];
  std::snprintf(how, sizeof how, "stress / band-gauge strain, %.0f-%.0f %% of f_c, before the first break (%zu rows, r^2 %.5f)",
                100.0 * r.options.elasticLow, 100.0 * r.options.elasticHigh, e.rows, std::isfinite(e.r2) ? e.r2 : 0.0);
  out += tableRow("Young's modulus E", fixed(e.youngsModulus, 1e-9, "%.2f"), "GPa", how);
  out += tableRow("E from the platen travel", fixed(e.youngsModulusPlaten, 1e-9, "%.2f"), "GPa",
                  "stress / platen strain (adds the platen contacts)");
  out += tableRow("Poisson-like ratio nu", fixed(e.poissonRatio, 1.0, "%.3f"), "-", ratioHow);
  if (r.dimensions == 2) {
    out += tableRow("RVE strain ratio", fixed(e.strainRatioRve, 1.0, "%.3f"), "-",
                    "-<eps_xx>/<eps_yy>, central RVEs, mean over the window");
  }
  out += tableRow("compressive strength f_c", fixed(haveC ? r.compressiveStrength : NAN, 1e-6, "%.2f"), "MPa",
                  r.compression.peakReached() ? strengthHow : "NOT REACHED: the highest load, a lower bound");
  std::snprintf(how, sizeof how, "band gauges (platen strain %s per mille)", fixed(haveC ? -r.strainAtPeakPlaten : NAN, 1e3, "%.3f").c_str());
  out += tableRow("strain at peak", fixed(haveC ? -r.strainAtPeak : NAN, 1e3, "%.3f"), "per mille", how);
  return out;
}

// The 3D table: the cube, the cylinder and the prism (studies/calibration3d).
std::string calibrationTable3D(const CalibrationResult& r) {
  const VirtualTestRun& c = r.compression;
  const VirtualTestRun& b = r.brazilian;
  const VirtualTestRun& t = r.tension;
  const bool haveC = !c.series.empty(), haveB = !b.series.empty(), haveT = !t.series.empty();
  std::string out;
  char line[500];
  const auto row = [&](const char* name, const std::string& value, const char* unit, const std::string& how) {
    std::snprintf(line, sizeof line, "  %-26s %10s  %-9s %s\n", name, value.c_str(), unit, how.c_str());
    out += line;
  };
  std::snprintf(line, sizeof line,
                "  compression: cube %.4g mm, %zu particles, %zu bonds; Brazilian: cylinder D = %.4g mm, L = %.4g mm "
                "(strips %.3g mm), %zu particles, %zu bonds; tension: prism %.4g x %.4g x %.4g mm, %zu particles, %zu "
                "bonds; strain rate %.3g /s\n",
                1e3 * c.width, c.particles, c.bonds, 1e3 * r.discDiameter, 1e3 * r.cylinderLength,
                1e3 * r.options.flatWidth * r.discDiameter, b.particles, b.bonds, 1e3 * t.width, 1e3 * t.height,
                1e3 * t.width, t.particles, t.bonds, r.strainRate);
  out += line;
  out += compressionRows(r, "-d eps_lat / d eps_long, band gauges (x and z mean), same window", "peak load / section");
  char how[200];
  row("tensile strength f_t", fixed(haveT ? r.directTensileStrength : NAN, 1e-6, "%.3f"), "MPa",
      t.peakReached() ? "direct tension: P_max / section" : (haveT ? "NOT REACHED: the highest load, a lower bound" : "not run"));
  row("splitting strength f_ct,sp", fixed(haveB ? r.tensileStrength : NAN, 1e-6, "%.3f"), "MPa",
      b.peakReached() ? "Brazilian cylinder: 2 P_max / (pi D L)" : (haveB ? "NOT REACHED: the highest load, a lower bound" : "not run"));
  std::snprintf(how, sizeof how, "of the %zu bonds broken by the Brazilian peak, within D/8 of the loaded diametral plane",
                haveB ? static_cast<std::size_t>(b.atPeak(channel::kBrokenBars)) : std::size_t{0});
  row("central breaks", fixed(haveB ? r.brazilianCentralBreakFraction : NAN, 100.0, "%.0f"), "%", how);
  row("f_t / f_c", fixed(haveC && haveT ? r.directTensileStrength / r.compressiveStrength : NAN, 1.0, "%.3f"), "-", "");
  row("f_t / f_ct,sp", fixed(haveB && haveT ? r.directTensileStrength / r.tensileStrength : NAN, 1.0, "%.3f"), "-",
      "f_ct = alpha_sp f_ct,sp: MC2010 5.1.5.1 alpha_sp = 1.0, EN 1992-1-1 3.1.2 0.9");
  std::snprintf(how, sizeof how, "time to the peak / wave transit time H / sqrt(E / rho); quasi-static above %.0f",
                CalibrationResult::kMinTransitTimes);
  const std::string transits = fixed(r.compressionTransitTimes, 1.0, "%.0f") + " / " + fixed(r.brazilianTransitTimes, 1.0, "%.0f") +
                               " / " + fixed(r.tensionTransitTimes, 1.0, "%.0f");
  row("transit times to peak", transits, "-", how);
  return out;
}

}  // namespace

std::string calibrationTable(const CalibrationResult& r) {
  if (r.dimensions == 3) return calibrationTable3D(r);
  const VirtualTestRun& c = r.compression;
  const VirtualTestRun& b = r.brazilian;
  const bool haveC = !c.series.empty(), haveB = !b.series.empty();
  std::string out;
  char line[400];
  const auto row = [&](const char* name, const std::string& value, const char* unit, const std::string& how) {
    std::snprintf(line, sizeof line, "  %-26s %10s  %-9s %s\n", name, value.c_str(), unit, how.c_str());
    out += line;
  };
  std::snprintf(line, sizeof line,
                "  compression: square %.4g x %.4g mm, %zu particles, %zu bonds; Brazilian: disc D = %.4g mm "
                "(flats %.3g mm), %zu particles, %zu bonds; strain rate %.3g /s\n",
                1e3 * c.width, 1e3 * c.height, c.particles, c.bonds, 1e3 * r.discDiameter,
                1e3 * r.options.flatWidth * r.discDiameter, b.particles, b.bonds, r.strainRate);
  out += line;
  out += compressionRows(r, "-d eps_lat / d eps_long, band gauges, same window", "peak load / (side d)");
  char how[200];
  row("tensile strength f_t", fixed(haveB ? r.tensileStrength : NAN, 1e-6, "%.3f"), "MPa",
      b.peakReached() ? "Brazilian: 2 P_max / (pi D d)" : (haveB ? "NOT REACHED: the highest load, a lower bound" : "not run"));
  std::snprintf(how, sizeof how, "of the %zu bonds broken by the Brazilian peak, within D/8 of the loaded diameter",
                haveB ? static_cast<std::size_t>(b.atPeak(channel::kBrokenBars)) : std::size_t{0});
  row("central breaks", fixed(haveB ? r.brazilianCentralBreakFraction : NAN, 100.0, "%.0f"), "%", how);
  row("f_c / f_t", fixed(haveC && haveB ? r.compressiveStrength / r.tensileStrength : NAN, 1.0, "%.2f"), "-", "");
  std::snprintf(how, sizeof how, "time to the peak / wave transit time H / sqrt(E / rho); quasi-static above %.0f",
                CalibrationResult::kMinTransitTimes);
  const std::string transits = fixed(r.compressionTransitTimes, 1.0, "%.0f") + " / " + fixed(r.brazilianTransitTimes, 1.0, "%.0f");
  row("transit times to peak", transits, "-", how);
  return out;
}

}  // namespace polycrack
