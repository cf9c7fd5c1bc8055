#include "polycrack/run/ensemble_plan.hpp"

#include <algorithm>
#include <charconv>

#include "polycrack/config/config_keys.hpp"

namespace polycrack {
namespace {

bool parseSeed(std::string_view text, std::int64_t* value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size() && *value >= 0;
}

void parseSeeds(std::string_view seeds, EnsemblePlan* plan) {
  std::int64_t& first = plan->firstSeed;
  std::int64_t& last = plan->lastSeed;
  const std::size_t dash = seeds.find('-');
  const bool ok = dash == std::string_view::npos
                      ? parseSeed(seeds, &first) && (last = first, true)
                      : parseSeed(seeds.substr(0, dash), &first) && parseSeed(seeds.substr(dash + 1), &last) &&
                            first <= last;
  if (!ok || last - first >= kMaxEnsembleSeeds) {
    throw EnsemblePlanError("--seeds", "--seeds " + std::string(seeds) +
                                           ": expected A-B (integers 0 <= A <= B, at most 10^6 seeds) or A");
  }
}

void parseSweep(std::string_view sweep, EnsemblePlan* plan) {
  plan->sweepValues = {std::string()};
  if (sweep.empty()) return;
  const std::size_t equals = sweep.find('=');
  plan->sweepKey = std::string(sweep.substr(0, equals));
  if (equals == std::string_view::npos || findConfigKey(plan->sweepKey) == nullptr || plan->sweepKey == "specimen.seed") {
    throw EnsemblePlanError("--sweep", "--sweep " + std::string(sweep) +
                                           ": expected section.key=v1,v2,... with a key of docs/config.md other than "
                                           "specimen.seed (the seeds come from --seeds)");
  }
  plan->sweepValues.clear();
  std::string_view values = sweep.substr(equals + 1);
  while (true) {
    const std::size_t comma = values.find(',');
    const std::string_view value = values.substr(0, comma);
    if (value.empty() || std::find(plan->sweepValues.begin(), plan->sweepValues.end(), value) != plan->sweepValues.end()) {
      throw EnsemblePlanError("--sweep", "--sweep " + std::string(sweep) +
                                             ": expected distinct, non-empty values separated by commas");
    }
    plan->sweepValues.emplace_back(value);
    if (comma == std::string_view::npos) break;
    values.remove_prefix(comma + 1);
  }
}

}  // namespace

EnsemblePlan makeEnsemblePlan(std::string_view seeds, std::string_view sweep) {
  EnsemblePlan plan;
  parseSeeds(seeds, &plan);
  parseSweep(sweep, &plan);
  for (const std::string& value : plan.sweepValues) {
    for (std::int64_t seed = plan.firstSeed; seed <= plan.lastSeed; ++seed) {
      RealisationRecord r;
      r.seed = seed;
      r.sweepValue = value;
      r.runName = realisationRunName(value, seed);
      plan.realisations.push_back(std::move(r));
    }
  }
  return plan;
}

std::vector<std::string> sweepValueOverrides(const EnsemblePlan& plan, const std::string& sweepValue,
                                             std::vector<std::string> overrides) {
  if (!plan.sweepKey.empty()) overrides.push_back(plan.sweepKey + "=" + sweepValue);
  return overrides;
}

std::vector<std::string> realisationOverrides(const EnsemblePlan& plan, const RealisationRecord& realisation,
                                              std::vector<std::string> overrides) {
  overrides = sweepValueOverrides(plan, realisation.sweepValue, std::move(overrides));
  overrides.push_back("specimen.seed=" + std::to_string(realisation.seed));
  return overrides;
}

}  // namespace polycrack
