#pragma once
// A measured figure of a test, recorded as a property in its XML output (--gtest_output=xml),
// for the reports that quote it.
#include <gtest/gtest.h>

#include <sstream>

namespace polycrack::test {

inline void recordFigure(const char* key, double value) {
  std::ostringstream text;
  text.precision(3);
  text << value;
  ::testing::Test::RecordProperty(key, text.str());
}

}  // namespace polycrack::test
