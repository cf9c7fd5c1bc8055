#include "polycrack/formats/number_format.hpp"

#include <charconv>
#include <cmath>

namespace polycrack {

void appendRoundTrip(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
    return;
  }
  char buffer[32];  // the shortest round-trip form of a double has at most 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string formatRoundTrip(double value) {
  std::string out;
  appendRoundTrip(out, value);
  return out;
}

void appendColumns(std::string& out, std::initializer_list<double> values) {
  for (const double v : values) {
    out += ',';
    appendRoundTrip(out, v);
  }
}

}  // namespace polycrack
