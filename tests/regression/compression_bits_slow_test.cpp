// The compression test keeps its bits: series.csv, breaks.csv and every VTK file of
// examples/quick.toml (run to collapse, 2 threads) hash to the digests recorded in
// tests/regression/data/quick_bits.txt. The digests were recorded with the build before the test
// rig (issue 16) replaced the two hard-wired platens by bodies with controls and the fixed series
// row by named channels; a refactoring above the step must leave them unchanged.
//
// The acoustic emission's outputs (docs/emission.md) are left out of the digests: series.csv's
// last two channels ae_events and b_value, run.pvd's part 4 and its files vtk/events_*.vtp; the
// rest of those files keeps its recorded bytes.
//
// A deliberate change of the model or of the defaults moves them: rerun this test with
// POLYCRACK_UPDATE_BITS=1 to record the new digests, and say in the commit which numbers moved
// and why (docs/style.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;


namespace {

const char* kDigests = POLYCRACK_SOURCE_DIR "/tests/regression/data/quick_bits.txt";

// FNV-1a, 64 bits (Fowler, Noll, Vo): a digest for change detection, not for security.
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

// The lines of `text` without the acoustic emission's part: in series.csv the last two columns
// (ae_events, b_value), in run.pvd the DataSets of part 4.
std::string withoutEmission(const std::string& text, bool series) {
  std::istringstream in(text);
  std::string kept;
  bool header = true;
  for (std::string line; std::getline(in, line); header = false) {
    if (series) {
      if (header) {
        EXPECT_EQ(line.substr(line.size() - std::string(",ae_events,b_value").size()), ",ae_events,b_value");
      }
      for (int column = 0; column < 2; ++column) line.erase(line.rfind(','));
    } else if (line.find("part=\"4\"") != std::string::npos) {
      continue;
    }
    kept += line + '\n';
  }
  return kept;
}

// name -> digest of series.csv, breaks.csv and vtk/* of a run directory.
std::map<std::string, std::string> digestsOf(const fs::path& dir) {
  std::map<std::string, std::string> d;
  d["series.csv"] = hex(fnv1a(withoutEmission(polycrack::testing::readText(dir / "series.csv"), true)));
  d["breaks.csv"] = hex(fnv1a(polycrack::testing::readText(dir / "breaks.csv")));
  std::vector<fs::path> frames;
  for (const auto& e : fs::directory_iterator(dir / "vtk")) {
    if (e.path().filename().string().rfind("events_", 0) != 0) frames.push_back(e.path());
  }
  std::sort(frames.begin(), frames.end());
  for (const fs::path& f : frames) {
    const std::string text = polycrack::testing::readText(f);
    d["vtk/" + f.filename().string()] = hex(fnv1a(f.extension() == ".pvd" ? withoutEmission(text, false) : text));
  }
  return d;
}

std::map<std::string, std::string> readDigests(const fs::path& file) {
  std::map<std::string, std::string> d;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, digest;
    fields >> name >> digest;
    d[name] = digest;
  }
  return d;
}

}  // namespace

TEST(CompressionBits, QuickExampleOutputsUnchanged) {
  polycrack::testing::TempDir work("compression_bits", "quick");
  const polycrack::testing::ProcessResult r = polycrack::testing::runPolycrack(
      {"run", POLYCRACK_SOURCE_DIR "/examples/quick.toml", "--out", (work.path() / "run").string(), "--threads", "2",
       "--no-plots"},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::map<std::string, std::string> now = digestsOf(work.path() / "run");
  if (const char* update = std::getenv("POLYCRACK_UPDATE_BITS"); update && std::string(update) == "1") {
    std::ofstream out(kDigests);
    out << "# FNV-1a 64 of the outputs of `polycrack run examples/quick.toml --threads 2`\n"
           "# (tests/regression/compression_bits_slow_test.cpp; POLYCRACK_UPDATE_BITS=1 rewrites it)\n";
    for (const auto& [name, digest] : now) out << name << ' ' << digest << '\n';
    GTEST_SKIP() << "digests written to " << kDigests;
  }
  const std::map<std::string, std::string> recorded = readDigests(kDigests);
  ASSERT_FALSE(recorded.empty()) << kDigests << " holds no digests";
  for (const auto& [name, digest] : recorded) {
    const auto found = now.find(name);
    ASSERT_NE(found, now.end()) << name << " is no longer written";
    EXPECT_EQ(found->second, digest) << name << " changed";
  }
  EXPECT_EQ(now.size(), recorded.size()) << "the run writes files that have no recorded digest";
}
