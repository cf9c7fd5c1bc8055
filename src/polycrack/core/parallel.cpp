#include "polycrack/core/parallel.hpp"

#include <cerrno>
#include <cstdlib>

namespace polycrack {
namespace {

long readThreshold() {
  const char* text = std::getenv("POLYCRACK_PARALLEL_MIN_ITEMS");
  if (text == nullptr || *text == '\0') return kParallelMinimumItems;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || *end != '\0' || value < 1) return kParallelMinimumItems;
  return value;
}

}  // namespace

long parallelMinimumItems() {
  static const long threshold = readThreshold();
  return threshold;
}

}  // namespace polycrack
