#pragma once
// Decimal text of a double that reads back to the identical double (round-trip exact), in the
// shortest such form (std::to_chars): 0.1 -> "0.1", 3e10 -> "30000000000", 1e-06 -> "1e-06".
// Not finite values become "nan", "inf", "-inf" (as numpy, pandas and VTK read them).
#include <initializer_list>
#include <string>

namespace polycrack {

void appendRoundTrip(std::string& out, double value);
std::string formatRoundTrip(double value);
// Appends ",v" for each value in turn: the columns of a CSV row after its first.
void appendColumns(std::string& out, std::initializer_list<double> values);

}  // namespace polycrack
