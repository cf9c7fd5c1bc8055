// CSV tables (formats/csv_writer): header row, round-trip exact numbers, reading back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "polycrack/formats/csv_writer.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// prefix of this file's temporary directories
class TempDir : public testing::TempDir {
 public:
  explicit TempDir(const std::string& name) : testing::TempDir("io_csv", name) {}
};

TEST(ioCsv, HeaderAndRows) {
  CsvTable table({"time_s", "x_m", "y_m", "angle_rad", "load_N"});
  table.addRow({1e-5, 0.05, 0.025, 1.5707963267948966, 12345.5});
  table.addRow({2e-5, 0.1 + 0.2, -0.0, 0.0, 3.0});
  EXPECT_EQ(table.toText(),
            "time_s,x_m,y_m,angle_rad,load_N\n"
            "1e-05,0.05,0.025,1.5707963267948966,12345.5\n"
            "2e-05,0.30000000000000004,-0,0,3\n");
  EXPECT_EQ(table.rowCount(), 2u);
  EXPECT_EQ(table.columnIndex("load_N"), 4u);
  EXPECT_EQ(table.columnIndex("missing"), 5u);
  table.truncate(1);
  EXPECT_EQ(table.rowCount(), 1u);
}

TEST(ioCsv, NumbersRoundTripBitForBit) {
  const TempDir scratch("round_trip");
  const fs::path& dir = scratch.path();
  const double values[] = {0.1,
                           1.0 / 3.0,
                           -2.5e-308,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest(),
                           123456789012345678.0,
                           std::nextafter(1.0, 2.0),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  CsvTable table({"value"});
  for (double v : values) table.addRow({v});
  table.writeAtomically(dir / "series.csv");
  const CsvTable back = readCsvTable(dir / "series.csv");
  ASSERT_EQ(back.rowCount(), std::size(values));
  ASSERT_EQ(back.columns(), table.columns());
  for (std::size_t r = 0; r < std::size(values); ++r) {
    if (std::isnan(values[r])) {
      EXPECT_TRUE(std::isnan(back.value(r, 0)));
    } else {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(back.value(r, 0)), std::bit_cast<std::uint64_t>(values[r])) << values[r];
    }
  }
}

TEST(ioCsv, ReadErrorsNameFileAndLine) {
  const TempDir scratch("errors");
  const fs::path& dir = scratch.path();
  std::ofstream(dir / "bad.csv") << "a,b\n1,2\n3\n";
  try {
    readCsvTable(dir / "bad.csv");
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("bad.csv:3: 1 fields, the header has 2"), std::string::npos) << error.what();
  }
  std::ofstream(dir / "text.csv") << "a,b\n1,x\n";
  EXPECT_THROW(readCsvTable(dir / "text.csv"), std::runtime_error);
  EXPECT_THROW(readCsvTable(dir / "missing.csv"), std::runtime_error);
}

}  // namespace
}  // namespace polycrack
