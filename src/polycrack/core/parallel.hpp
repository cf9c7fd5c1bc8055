#pragma once
// Loops shorter than this run on one thread: an OpenMP fork/join costs microseconds, more than
// a small system's whole stage (and far more when the cores are shared).
namespace polycrack {
inline constexpr long kParallelMinimumItems = 2048;
}  // namespace polycrack
