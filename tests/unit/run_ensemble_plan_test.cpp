// run/ensemble_plan: --seeds and --sweep parsed into the list of realisations (swept value outer,
// seed inner, with their run names and overrides), and every refusal an EnsemblePlanError that
// names the option and its value, with the message the command line prints.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "polycrack/run/ensemble_plan.hpp"

namespace polycrack {
namespace {

// The option and the message of the EnsemblePlanError that makeEnsemblePlan throws ("" if none).
std::pair<std::string, std::string> refusal(std::string_view seeds, std::string_view sweep) {
  try {
    makeEnsemblePlan(seeds, sweep);
  } catch (const EnsemblePlanError& e) {
    return {e.option(), e.what()};
  }
  return {};
}

TEST(EnsemblePlan, SeedRangeWithoutSweepIsOneSetOfSeedDirectories) {
  const EnsemblePlan plan = makeEnsemblePlan("3-5", "");
  EXPECT_EQ(plan.firstSeed, 3);
  EXPECT_EQ(plan.lastSeed, 5);
  EXPECT_EQ(plan.seedCount(), 3u);
  EXPECT_EQ(plan.sweepKey, "");
  EXPECT_EQ(plan.sweepValues, std::vector<std::string>{""});
  ASSERT_EQ(plan.realisations.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(plan.realisations[i].seed, static_cast<std::int64_t>(3 + i));
    EXPECT_EQ(plan.realisations[i].sweepValue, "");
    EXPECT_EQ(plan.realisations[i].runName, "seed" + std::to_string(3 + i));
    EXPECT_EQ(plan.realisations[i].status, -1) << "no status before it ends";
  }
}

TEST(EnsemblePlan, OneSeedAndSeedZero) {
  const EnsemblePlan one = makeEnsemblePlan("7", "");
  ASSERT_EQ(one.realisations.size(), 1u);
  EXPECT_EQ(one.realisations[0].seed, 7);
  EXPECT_EQ(makeEnsemblePlan("0-0", "").realisations.at(0).runName, "seed0");
}

TEST(EnsemblePlan, SweepValueIsOuterAndSeedInner) {
  const EnsemblePlan plan = makeEnsemblePlan("1-2", "specimen.particle_size=0.005,0.0035,2.5e-3");
  EXPECT_EQ(plan.sweepKey, "specimen.particle_size");
  EXPECT_EQ(plan.sweepValues, (std::vector<std::string>{"0.005", "0.0035", "2.5e-3"})) << "text as given";
  const std::vector<std::pair<std::string, std::int64_t>> expected{
      {"0.005", 1}, {"0.005", 2}, {"0.0035", 1}, {"0.0035", 2}, {"2.5e-3", 1}, {"2.5e-3", 2}};
  ASSERT_EQ(plan.realisations.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(plan.realisations[i].sweepValue, expected[i].first) << i;
    EXPECT_EQ(plan.realisations[i].seed, expected[i].second) << i;
    EXPECT_EQ(plan.realisations[i].runName, realisationRunName(expected[i].first, expected[i].second)) << i;
  }
  EXPECT_EQ(plan.realisations[3].runName, "0.0035_seed2");
}

TEST(EnsemblePlan, OverridesAreCommonThenSweptKeyThenSeed) {
  const EnsemblePlan plan = makeEnsemblePlan("4", "bonds.model=bar,beam");
  const std::vector<std::string> common{"run.max_steps=10", "specimen.seed=99"};
  EXPECT_EQ(realisationOverrides(plan, plan.realisations[1], common),
            (std::vector<std::string>{"run.max_steps=10", "specimen.seed=99", "bonds.model=beam", "specimen.seed=4"}));
  EXPECT_EQ(sweepValueOverrides(plan, "bar", common),
            (std::vector<std::string>{"run.max_steps=10", "specimen.seed=99", "bonds.model=bar"}));
  const EnsemblePlan plain = makeEnsemblePlan("2", "");
  EXPECT_EQ(realisationOverrides(plain, plain.realisations[0], {}), std::vector<std::string>{"specimen.seed=2"});
  EXPECT_EQ(sweepValueOverrides(plain, "", {"a.b=1"}), std::vector<std::string>{"a.b=1"});
}

TEST(EnsemblePlan, BadSeedsNameTheOptionAndValue) {
  const std::string expected = ": expected A-B (integers 0 <= A <= B, at most 10^6 seeds) or A";
  for (const char* seeds : {"", "x", "1-", "-3", "5-2", "1-2-3", "1.5", " 1", "0-1000000", "1-x"}) {
    const auto [option, message] = refusal(seeds, "");
    EXPECT_EQ(option, "--seeds") << seeds;
    EXPECT_EQ(message, "--seeds " + std::string(seeds) + expected) << seeds;
  }
  EXPECT_EQ(makeEnsemblePlan("0-999999", "").seedCount(), 1000000u) << "10^6 seeds are allowed";
}

TEST(EnsemblePlan, BadSweepsNameTheOptionAndValue) {
  const std::string keyMessage = ": expected section.key=v1,v2,... with a key of docs/config.md other than "
                                 "specimen.seed (the seeds come from --seeds)";
  for (const char* sweep : {"specimen.particle_size", "no.such_key=1,2", "specimen.seed=1,2", "=1"}) {
    const auto [option, message] = refusal("1", sweep);
    EXPECT_EQ(option, "--sweep") << sweep;
    EXPECT_EQ(message, "--sweep " + std::string(sweep) + keyMessage) << sweep;
  }
  const std::string valueMessage = ": expected distinct, non-empty values separated by commas";
  for (const char* sweep : {"run.max_displacement=", "run.max_displacement=1,,2", "run.max_displacement=1,",
                            "run.max_displacement=1,2,1"}) {
    const auto [option, message] = refusal("1", sweep);
    EXPECT_EQ(option, "--sweep") << sweep;
    EXPECT_EQ(message, "--sweep " + std::string(sweep) + valueMessage) << sweep;
  }
}

TEST(EnsemblePlan, SeedsAreCheckedBeforeTheSweep) {
  EXPECT_EQ(refusal("x", "no.such_key=1").first, "--seeds");
}

}  // namespace
}  // namespace polycrack
