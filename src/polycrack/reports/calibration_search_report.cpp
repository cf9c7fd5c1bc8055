#include "polycrack/reports/calibration_search_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "polycrack/formats/atomic_file.hpp"

namespace polycrack {
namespace fs = std::filesystem;
namespace {

const char* targetName(const Target& t) { return targetQuantityInfo(t.quantity).name; }

// A number, or null where it is not finite (JSON has no NaN).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double fromJson(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

nlohmann::json byTarget(const CalibrationSearchPlan& plan, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t t = 0; t < plan.targets.size(); ++t) j[targetName(plan.targets[t])] = number(values[t]);
  return j;
}

nlohmann::json evaluationToJson(const CalibrationSearchPlan& plan, const SearchEvaluation& e, std::size_t index) {
  nlohmann::json values = nlohmann::json::object(), perSeed = nlohmann::json::object();
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) values[plan.parameters[i].name] = e.values[i];
  for (std::size_t t = 0; t < plan.targets.size(); ++t) {
    nlohmann::json seeds = nlohmann::json::array();
    for (const double v : e.perSeed[t]) seeds.push_back(number(v));
    perSeed[targetName(plan.targets[t])] = seeds;
  }
  return {{"evaluation", index},     {"values", values},           {"per_seed", perSeed},
          {"achieved", byTarget(plan, e.mean)}, {"std", byTarget(plan, e.std)}, {"objective", e.objective},
          {"unstable", e.unstable},  {"verdicts", e.verdicts},         {"wall_s", e.wallSeconds}};
}

std::string formatTargetValue(TargetQuantity q, double v) {
  std::string text = describeTargets({{q, v}});
  return text.substr(text.find('=') + 2);
}

}  // namespace

nlohmann::json calibrationSearchInput(const CalibrationSearchPlan& plan, const CalibrationSearchOptions& options,
                                      const nlohmann::json& config) {
  nlohmann::json targets = nlohmann::json::object();
  for (const Target& t : plan.targets) targets[targetName(t)] = t.value;
  const CalibrationOptions& c = options.tests;
  nlohmann::json input = {{"config", config},
          {"targets", targets},
          {"seeds", plan.seeds},
          {"tolerance", options.tolerance},
          {"tests",
           {{"compression_side", c.compressionSide}, {"disc_diameter", c.discDiameter}, {"flat_width", c.flatWidth},
            {"disc_sides", c.discSides}, {"strain_per_row", c.strainPerRow}, {"max_strain", c.maxStrain},
            {"end_load_fraction", c.endLoadFraction}, {"elastic_low", c.elasticLow}, {"elastic_high", c.elasticHigh}}}};
  if (measuresFractureEnergy(plan)) input["tests"]["beam_depth"] = c.beamDepth;
  return input;
}

nlohmann::json calibrationSearchToJson(const CalibrationSearchPlan& plan, const CalibrationSearchOptions& options,
                                       const nlohmann::json& input, const std::vector<SearchEvaluation>& history,
                                       const CalibrationSearchResult* finished, const nlohmann::json& extra) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < history.size(); ++k) {
    if (history[k].objective < history[best].objective) best = k;
  }
  if (finished) best = finished->best;
  nlohmann::json j;
  j["targets"] = input["targets"];
  j["seeds"] = plan.seeds;
  j["tolerance"] = options.tolerance;
  j["optimiser"] = "NLopt LN_BOBYQA on x = ln(p / p0) (bonds.poisson_ratio: (p - p0) / 0.5)";
  nlohmann::json parameters = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
    const SearchParameter& p = plan.parameters[i];
    parameters.push_back({{"name", p.name},
                          {"value", history.empty() ? nlohmann::json(nullptr) : nlohmann::json(history[best].values[i])},
                          {"initial", p.initial},
                          {"bounds", {p.lowest, p.highest}},
                          {"unit", p.unit},
                          {"scaling", p.logScaled ? "log" : "linear"},
                          {"target", targetQuantityInfo(p.target).name}});
  }
  j["parameters"] = parameters;
  j["evaluations"] = history.size();
  j["complete"] = finished != nullptr;
  j["converged"] = finished != nullptr && finished->converged;
  j["stop_reason"] = finished ? nlohmann::json(finished->stopReason) : nlohmann::json(nullptr);
  if (!history.empty()) {
    j["best_evaluation"] = best;
    j["achieved"] = byTarget(plan, history[best].mean);
    j["std"] = byTarget(plan, history[best].std);
    j["relative_miss"] = byTarget(plan, relativeMisses(plan.targets, history[best]));
  }
  if (finished) j["unmet"] = unmetTargets(plan, options, *finished);
  if (!history.empty()) j["verdicts"] = history[best].verdicts;
  nlohmann::json h = nlohmann::json::array();
  for (std::size_t k = 0; k < history.size(); ++k) h.push_back(evaluationToJson(plan, history[k], k));
  j["history"] = h;
  j["input"] = input;
  for (const auto& [key, value] : extra.items()) j[key] = value;
  return j;
}

std::vector<std::string> unmetTargets(const CalibrationSearchPlan& plan, const CalibrationSearchOptions& options,
                                      const CalibrationSearchResult& result) {
  std::vector<std::string> lines;
  const SearchEvaluation& best = result.history[result.best];
  const std::vector<double> misses = relativeMisses(plan.targets, best);
  for (std::size_t t = 0; t < plan.targets.size(); ++t) {
    if (std::abs(misses[t]) <= options.tolerance) continue;
    const Target& target = plan.targets[t];
    char line[400];
    if (!std::isfinite(misses[t])) {
      std::snprintf(line, sizeof line, "%s: not measured by the best evaluation (a test became unstable or had no elastic window)",
                    targetName(target));
      lines.emplace_back(line);
      continue;
    }
    std::string why = result.stopReason == "max_evaluations"
                          ? "the search stopped at --max-evaluations " + std::to_string(options.maxEvaluations) +
                                " (run it again into the same DIR with a larger one to continue)"
                          : "the optimiser found no better point with the parameters it may move: the targets compete "
                            "(the homogeneous lattice ties f_c / f_t and the strain at the peak to its bond law)";
    const bool ownParameter = std::any_of(plan.parameters.begin(), plan.parameters.end(),
                                          [&](const SearchParameter& p) { return p.target == target.quantity; });
    if (target.quantity == TargetQuantity::FractureEnergy && !ownParameter) {
      why = "no parameter of its own: the bond law breaks its bonds at once (G_F counts in the objective only; "
            "bonds.failure = \"surface\" moves bonds.fracture_energy)";
    }
    for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
      const SearchParameter& p = plan.parameters[i];
      if (p.target != target.quantity) continue;
      const double v = best.values[i];
      if (v <= p.lowest * (1.0 + 1e-9) || v >= p.highest * (1.0 - 1e-9)) {
        std::snprintf(line, sizeof line, "%s at its %s bound %.4g %s", p.name.c_str(), v <= p.lowest * (1.0 + 1e-9) ? "lower" : "upper",
                      v, p.unit.c_str());
        why = line;
      }
    }
    std::snprintf(line, sizeof line, "%s: %s against %s, %+.1f %%: %s", targetName(target),
                  formatTargetValue(target.quantity, best.mean[t]).c_str(), formatTargetValue(target.quantity, target.value).c_str(),
                  100.0 * misses[t], why.c_str());
    lines.emplace_back(line);
  }
  return lines;
}

std::vector<SearchEvaluation> readCalibrationRecord(const fs::path& dir, const CalibrationSearchPlan& plan,
                                                    const nlohmann::json& input) {
  const fs::path file = dir / "calibration.json";
  std::vector<SearchEvaluation> evaluations;
  if (!fs::exists(file)) return evaluations;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(file.string() + ": not a JSON calibration record");
  if (!j.contains("input") || !j.contains("history")) {
    throw std::runtime_error(file.string() + ": holds a measurement of `polycrack calibrate` without --target, not a search: "
                             "give another --out");
  }
  if (j["input"] != input) {
    throw std::runtime_error(file.string() + ": a calibration of another config, targets, seeds or tolerance: give "
                             "another --out (or remove the file to start over)");
  }
  try {
    for (const nlohmann::json& h : j.at("history")) {
      SearchEvaluation e;
      for (const SearchParameter& p : plan.parameters) e.values.push_back(h.at("values").at(p.name).get<double>());
      for (const Target& t : plan.targets) {
        std::vector<double> seeds;
        for (const nlohmann::json& v : h.at("per_seed").at(targetName(t))) seeds.push_back(fromJson(v));
        if (seeds.size() != plan.seeds.size()) throw std::runtime_error("a target without a value per seed");
        e.perSeed.push_back(seeds);
      }
      e.unstable = h.at("unstable").get<bool>();
      e.verdicts = h.at("verdicts").get<std::vector<std::string>>();
      e.wallSeconds = h.at("wall_s").get<double>();
      summariseEvaluation(plan.targets, &e);
      evaluations.push_back(std::move(e));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": evaluation " + std::to_string(evaluations.size() + 1) + " cannot be read (" +
                             e.what() + "): remove the file to start over");
  }
  return evaluations;
}

void writeCalibrationRecord(const fs::path& dir, const nlohmann::json& record) {
  writeFileAtomically(dir / "calibration.json", record.dump(2) + "\n");
}

std::string calibrationSearchTable(const CalibrationSearchPlan& plan, const CalibrationSearchResult& result) {
  const SearchEvaluation& best = result.history[result.best];
  const std::vector<double> misses = relativeMisses(plan.targets, best);
  std::ostringstream out;
  char line[300];
  std::snprintf(line, sizeof line, "  %-8s %14s %14s %12s %9s\n", "target", "wanted", "achieved", "std", "miss");
  out << line;
  for (std::size_t t = 0; t < plan.targets.size(); ++t) {
    const Target& target = plan.targets[t];
    std::snprintf(line, sizeof line, "  %-8s %14s %14s %12s %+8.1f%%\n", targetName(target),
                  formatTargetValue(target.quantity, target.value).c_str(),
                  formatTargetValue(target.quantity, best.mean[t]).c_str(),
                  formatTargetValue(target.quantity, best.std[t]).c_str(), 100.0 * misses[t]);
    out << line;
  }
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
    const SearchParameter& p = plan.parameters[i];
    std::snprintf(line, sizeof line, "  %-24s %.6g %s (from %.6g, bounds %.4g-%.4g)\n", p.name.c_str(), best.values[i], p.unit.c_str(),
                  p.initial, p.lowest, p.highest);
    out << line;
  }
  return out.str();
}

}  // namespace polycrack
