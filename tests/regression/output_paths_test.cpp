// Output directories whose names a shell would interpret (issue 15, item 1): `polycrack run` and
// `polycrack ensemble` into directories named with quotes and a command after them, `$(...)`,
// backquotes, `$HOME`, backslashes, spaces, a leading '-' and non-ASCII letters end with status 0,
// write every output and picture into that directory, and run nothing: a sentinel file that the
// injected commands would create (absolute and relative to the working directory) never appears,
// and the working directory holds nothing but the output directory (with plots: the crack pictures
// of plot_run.py too, the small run cracks). And a plot that cannot be drawn gives the plotting
// script's own reason in the warning.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/small_run.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;
using testing::ProcessResult;
using testing::pythonHasMatplotlib;
using testing::runPolycrack;

const char* kQuick = POLYCRACK_SOURCE_DIR "/examples/quick.toml";
const char* kSentinel = "sentinel";

std::string expand(const std::string& pattern, const fs::path& work) {
  std::string text;
  for (const char c : pattern) text += c == '@' ? work.string() : std::string(1, c);
  return text;
}

// Every file under `dir`, as paths relative to it.
std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_directory()) files.insert(fs::relative(entry.path(), dir).string());
  }
  return files;
}

// Nothing named `sentinel` anywhere under `work` (nor in $HOME), and `work` holds only `expected`.
void expectNothingElseCreated(const fs::path& work, const std::set<std::string>& expected) {
  for (const auto& entry : fs::recursive_directory_iterator(work)) {
    EXPECT_NE(entry.path().filename(), kSentinel) << entry.path();
  }
  if (const char* home = std::getenv("HOME")) {
    EXPECT_FALSE(fs::exists(fs::path(home) / kSentinel));
  }
  std::set<std::string> top;
  for (const auto& entry : fs::directory_iterator(work)) top.insert(entry.path().filename().string());
  EXPECT_EQ(top, expected);
}

void expectRunOutputs(const fs::path& dir, bool plots) {
  std::vector<std::string> required{"summary.json", "series.csv", "breaks.csv", "cracks.csv", "crack_faces.csv",
                                    "vtk/run.pvd", "vtk/specimen.vtp", "vtk/cracks_final.vtp",
                                    "pictures/specimen.png"};
  for (const char* when : {"peak", "post_peak", "collapse"}) {
    for (const char* what : {"crack_", "sigma_yy_", "eps_xx_"}) required.push_back(std::string("pictures/") + what + when + ".png");
  }
  if (plots) {
    for (const char* plot : {"stress_strain", "strain_ratio", "damage", "crack_opening", "crack_rose", "crack_length_load"}) {
      required.push_back(std::string("pictures/") + plot + ".png");
    }
  }
  const std::set<std::string> files = filesUnder(dir);
  for (const std::string& file : required) EXPECT_EQ(files.count(file), 1u) << dir / file;
  for (const std::string& file : files) EXPECT_EQ(file.find(".tmp."), std::string::npos) << file;
}

// The first component of the out path: what the run adds to the working directory.
std::string topName(const std::string& out) { return fs::path(out).begin()->string(); }

// The command line `polycrack COMMAND quick.toml OUT_OPTIONS... --quiet --threads 1 --set ...`
// of a small run (support/small_run.hpp).
std::vector<std::string> smallRun(const char* command, std::vector<std::string> options) {
  std::vector<std::string> args{command, kQuick, "--quiet", "--threads", "1"};
  args.insert(args.end(), options.begin(), options.end());
  for (const std::string& o : testing::smallQuickRunOverrides()) args.push_back(o);
  return args;
}

// `polycrack run` into `out` ("@" standing for the absolute path of the working directory, where
// the sentinel would be created).
void expectRunIntoDirectory(const std::string& name, const std::string& pattern) {
  const testing::TempDir scratch("output_paths", name);
  const fs::path& work = scratch.path();
  const std::string out = expand(pattern, work);
  const ProcessResult r = runPolycrack(smallRun("run", {"--out", out}), work);
  ASSERT_EQ(r.status, 0) << r.err;
  const bool plots = pythonHasMatplotlib(work);
  if (plots) {
    EXPECT_EQ(r.err.find("polycrack:"), std::string::npos) << "no warning: " << r.err;
  }
  // A '/' in the name (the absolute sentinel path) makes nested directories below work/.
  const fs::path dir = work / out;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  expectRunOutputs(dir, plots);
  expectNothingElseCreated(work, {topName(out)});
}

TEST(OutputPaths, SingleQuotes) {
  expectRunIntoDirectory("single", "a'; touch sentinel; touch @/sentinel; echo '");
}
TEST(OutputPaths, DoubleQuotesSubstitutionsVariables) {
  expectRunIntoDirectory("double", "c\"; touch sentinel; echo \" $(touch sentinel) `touch sentinel` $HOME ${HOME}");
}
TEST(OutputPaths, BackslashesAndSpaces) { expectRunIntoDirectory("backslash", "back\\slash\\ two  spaces\\\\ \\'"); }
TEST(OutputPaths, LeadingDashAndNonAscii) { expectRunIntoDirectory("dash", "-dash --help b\xC3\xA9t\xC3\xB6n \xE2\x80\xB0"); }

TEST(OutputPaths, EnsembleWritesEverythingThereAndRunsNothing) {
  const testing::TempDir scratch("output_paths", "ensemble");
  const fs::path& work = scratch.path();
  const std::string out = "-ens a'; touch sentinel; echo ' \"$(touch sentinel)\" $HOME \\ b\xC3\xA9t\xC3\xB6n";
  const ProcessResult r =
      runPolycrack(smallRun("ensemble", {"--seeds", "1-2", "--out", out, "--set", "run.max_displacement=0.0003"}), work);
  ASSERT_EQ(r.status, 0) << r.err;
  const bool plots = pythonHasMatplotlib(work);
  if (plots) {
    EXPECT_EQ(r.err.find("polycrack:"), std::string::npos) << "no warning: " << r.err;
  }
  const fs::path dir = work / out;
  const std::set<std::string> files = filesUnder(dir);
  std::vector<std::string> required{"realisations.csv", "statistics.csv", "crack_probability.csv"};
  for (const char* run : {"runs/seed1/", "runs/seed2/"}) {
    for (const char* file : {"summary.json", "series.csv", "breaks.csv", "pictures/crack_collapse.png"}) {
      required.push_back(std::string(run) + file);
    }
    if (plots) required.push_back(std::string(run) + "pictures/stress_strain.png");
  }
  if (plots) {
    required.push_back("pictures/crack_probability.png");
    required.push_back("pictures/stress_strain_overlay.png");
  }
  for (const std::string& file : required) EXPECT_EQ(files.count(file), 1u) << file;
  expectNothingElseCreated(work, {out});
}

TEST(OutputPaths, PlotFailureGivesTheScriptsOwnReason) {
  const testing::TempDir scratch("output_paths", "warning");
  const fs::path& work = scratch.path();
  if (!pythonHasMatplotlib(work)) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  // One output interval: series.csv has one row, too few for a curve.
  const ProcessResult r = runPolycrack(smallRun("run", {"--out", "one row", "--set", "run.max_steps=100"}), work);
  ASSERT_EQ(r.status, 0) << r.err;
  // Its first line (the sanitizer build's LeakSanitizer may add its summary after it).
  EXPECT_EQ(r.err.substr(0, r.err.find('\n') + 1),
            "polycrack: warning: the plots were not drawn: plot_run.py: " + (work / "one row" / "series.csv").string() +
                ": needs at least 2 rows\n");
  EXPECT_TRUE(fs::exists(work / "one row" / "pictures" / "crack_collapse.png"));
}

}  // namespace
}  // namespace polycrack
