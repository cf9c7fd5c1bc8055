#pragma once
// The plan of an ensemble (`polycrack ensemble --seeds A-B [--sweep section.key=v1,v2,...]`,
// docs/ensembles.md): the list of its realisations, one per (swept value, seed), swept value outer
// and seed inner. The plan is validated once, here, for every front end; a refused option comes
// back as an EnsemblePlanError whose message is the one line to show (without a program prefix).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "polycrack/run/realisation_record.hpp"

namespace polycrack {

// A refused --seeds or --sweep; option() is "--seeds" or "--sweep", what() names it and its value.
class EnsemblePlanError : public std::runtime_error {
 public:
  EnsemblePlanError(std::string option, const std::string& message)
      : std::runtime_error(message), option_(std::move(option)) {}
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

struct EnsemblePlan {
  std::int64_t firstSeed = 0, lastSeed = 0;     // inclusive
  std::string sweepKey;                         // "section.key"; empty without a sweep
  std::vector<std::string> sweepValues;         // the values' text as given; {""} without a sweep
  std::vector<RealisationRecord> realisations;  // sweep value outer, seed inner; status -1 until each ends

  std::size_t seedCount() const { return static_cast<std::size_t>(lastSeed - firstSeed + 1); }
};

// The most seeds one ensemble may have (a typo such as 1-1000000000 is refused, not started).
inline constexpr std::int64_t kMaxEnsembleSeeds = 1000000;

// Parses `seeds` ("A-B" with integers 0 <= A <= B, at most kMaxEnsembleSeeds, or "A") and `sweep`
// ("section.key=v1,v2,..." with a key of docs/config.md other than specimen.seed and distinct,
// non-empty values; empty for none). The values are not checked against the key: an invalid one
// makes its realisations end with bad input (status 2), recorded, not fatal. Throws
// EnsemblePlanError.
EnsemblePlan makeEnsemblePlan(std::string_view seeds, std::string_view sweep);

// The --set overrides of one realisation: `overrides` (those of every realisation), then the swept
// key's value, then specimen.seed (later ones win).
std::vector<std::string> realisationOverrides(const EnsemblePlan& plan, const RealisationRecord& realisation,
                                              std::vector<std::string> overrides);

// The overrides of every realisation of one swept value (for what does not depend on the seed).
std::vector<std::string> sweepValueOverrides(const EnsemblePlan& plan, const std::string& sweepValue,
                                             std::vector<std::string> overrides);

}  // namespace polycrack
