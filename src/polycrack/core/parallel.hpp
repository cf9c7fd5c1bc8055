#pragma once
// Loops shorter than a threshold run on one thread: an OpenMP fork/join costs microseconds, more
// than a small system's whole stage (and far more when the cores are shared). The results are
// the same bits either way (docs/architecture.md, "Determinism"); the threshold only decides
// where the work runs.
namespace polycrack {

inline constexpr long kParallelMinimumItems = 2048;  // [items] the default threshold

// The threshold in force [items]: kParallelMinimumItems, or the value of the environment
// variable POLYCRACK_PARALLEL_MIN_ITEMS (a positive integer, read once; a test knob that makes
// the loops of a small specimen fork so that determinism over threads is tested on it).
long parallelMinimumItems();

// The threshold for loops whose items each cost about a polygon clip (a fraction of a
// microsecond, tens of times a particle's kick): parallelMinimumItems() / kHeavyItemWeight, at
// least 1. The wall contacts of a test (a hundred or so clips) fork with it.
inline constexpr long kHeavyItemWeight = 32;
inline long parallelMinimumHeavyItems() {
  const long items = parallelMinimumItems() / kHeavyItemWeight;
  return items > 1 ? items : 1;
}

}  // namespace polycrack
