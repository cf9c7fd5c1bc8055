// `cmake --install BUILD --prefix PREFIX` (issue 15, item 2): the installed program, moved with
// its prefix to another place, runs an installed example from an unrelated working directory and
// draws every picture and plot with the installed scripts (found relative to the program; the
// source tree's scripts are named nowhere in the binary, and without the installed script the
// plots are not drawn, with a warning that names where it was looked for); POLYCRACK_SCRIPTS_DIR
// overrides the place. A tiny CMake project (tests/install/consumer/) does
// find_package(polycrack CONFIG REQUIRED), links polycrack::polycrack, configures without a
// warning, builds, and prints the particle count of the specimen that the installed program
// generates from the same parameters.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/small_run.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;
using testing::ProcessResult;
using testing::readTextFile;
using testing::pythonHasMatplotlib;
using testing::runExecutable;

// The installed program on the installed examples/quick.toml, cut to a small run.
std::vector<std::string> quickRun(const fs::path& prefix, const std::string& out) {
  std::vector<std::string> argv{(prefix / POLYCRACK_INSTALL_BINDIR / "polycrack").string(), "run",
                                (prefix / POLYCRACK_INSTALL_DOCDIR / "examples" / "quick.toml").string(),
                                "--out", out, "--quiet", "--threads", "1"};
  for (const std::string& o : testing::smallQuickRunOverrides()) argv.push_back(o);
  return argv;
}

// Installs the build tree into `prefix`.
void install(const fs::path& prefix, const fs::path& workDirectory) {
  const ProcessResult r = runExecutable(
      {POLYCRACK_CMAKE_COMMAND, "--install", POLYCRACK_BINARY_DIR, "--prefix", prefix.string()}, workDirectory);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
}

TEST(Install, InstalledProgramDrawsEveryPictureFromAnywhere) {
  const testing::TempDir scratch("install", "program");
  const fs::path& root = scratch.path();
  ASSERT_NO_FATAL_FAILURE(install(root / "installed", root));
  // Relocatable: the prefix moved elsewhere after the install still works.
  const fs::path prefix = root / "moved";
  fs::rename(root / "installed", prefix);
  for (const fs::path& file :
       {fs::path(POLYCRACK_INSTALL_BINDIR) / "polycrack", fs::path(POLYCRACK_INSTALL_DATADIR) / "plot_run.py",
        fs::path(POLYCRACK_INSTALL_DATADIR) / "plot_ensemble.py", fs::path(POLYCRACK_INSTALL_DATADIR) / "plot_calibration.py",
        fs::path(POLYCRACK_INSTALL_DOCDIR) / "README.md",
        fs::path(POLYCRACK_INSTALL_DOCDIR) / "docs" / "model.md",
        fs::path(POLYCRACK_INSTALL_DOCDIR) / "examples" / "quick.toml",
        fs::path(POLYCRACK_INSTALL_INCLUDEDIR) / "polycrack" / "specimen" / "generator.hpp",
        fs::path(POLYCRACK_INSTALL_LIBDIR) / "cmake" / "polycrack" / "polycrackConfig.cmake"}) {
    EXPECT_TRUE(fs::exists(prefix / file)) << file;
  }
  const std::string binary = readTextFile(prefix / POLYCRACK_INSTALL_BINDIR / "polycrack");
  EXPECT_EQ(binary.find(POLYCRACK_SOURCE_DIR "/scripts"), std::string::npos) << "a compiled-in source-tree path";
  EXPECT_EQ(binary.find(POLYCRACK_BINARY_DIR "/share"), std::string::npos) << "a compiled-in build-tree path";

  ::unsetenv("POLYCRACK_SCRIPTS_DIR");
  const fs::path elsewhere = root / "elsewhere";
  fs::create_directories(elsewhere);
  const ProcessResult run = runExecutable(quickRun(prefix, "out"), elsewhere);
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path pictures = elsewhere / "out" / "pictures";
  for (const char* picture : {"specimen.png", "crack_peak.png", "crack_post_peak.png", "crack_collapse.png",
                              "sigma_yy_peak.png", "sigma_yy_post_peak.png", "sigma_yy_collapse.png",
                              "eps_xx_peak.png", "eps_xx_post_peak.png", "eps_xx_collapse.png"}) {
    EXPECT_TRUE(fs::exists(pictures / picture)) << picture;
  }
  if (!pythonHasMatplotlib(root)) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib: the plots are not checked";
  // No warning (under the sanitizers LeakSanitizer adds its summary of suppressions to stderr).
  EXPECT_EQ(run.err.find("polycrack:"), std::string::npos) << run.err;
  for (const char* plot : {"stress_strain.png", "strain_ratio.png", "damage.png"}) {
    EXPECT_GT(fs::exists(pictures / plot) ? fs::file_size(pictures / plot) : 0u, 10000u) << plot;
  }

  // Without the installed script, no other copy is found (the source tree's and the build
  // tree's are not reachable); the warning says where it looked.
  fs::rename(prefix / POLYCRACK_INSTALL_DATADIR, root / "scripts");
  const ProcessResult without = runExecutable(quickRun(prefix, "without"), elsewhere);
  EXPECT_EQ(without.status, 0) << without.err;
  EXPECT_NE(without.err.find("the plots were not drawn: plot_run.py not found in " +
                             (prefix / POLYCRACK_INSTALL_DATADIR).string()),
            std::string::npos)
      << without.err;
  EXPECT_FALSE(fs::exists(elsewhere / "without" / "pictures" / "stress_strain.png"));

  // POLYCRACK_SCRIPTS_DIR names the place.
  ::setenv("POLYCRACK_SCRIPTS_DIR", (root / "scripts").c_str(), 1);
  const ProcessResult overridden = runExecutable(quickRun(prefix, "overridden"), elsewhere);
  ::unsetenv("POLYCRACK_SCRIPTS_DIR");
  EXPECT_EQ(overridden.status, 0) << overridden.err;
  EXPECT_EQ(overridden.err.find("polycrack:"), std::string::npos) << overridden.err;
  EXPECT_TRUE(fs::exists(elsewhere / "overridden" / "pictures" / "stress_strain.png"));
}

// The installed Python module (docs/python.md), moved with its prefix: /usr/bin/python3 imports it
// from PREFIX/lib/python3/dist-packages and its run finds the installed plotting scripts.
TEST(Install, InstalledPythonModuleRunsAConfigWithItsPlots) {
  if (!POLYCRACK_WITH_PYTHON) GTEST_SKIP() << "built without the Python module (sanitizers)";
  const testing::TempDir scratch("install", "python");
  const fs::path& root = scratch.path();
  ASSERT_NO_FATAL_FAILURE(install(root / "installed", root));
  const fs::path prefix = root / "moved";
  fs::rename(root / "installed", prefix);
  ::unsetenv("POLYCRACK_SCRIPTS_DIR");
  std::string script = "import sys; sys.path.insert(0, '" + (prefix / "lib" / "python3" / "dist-packages").string() +
                       "'); import polycrack; s = polycrack.run('" +
                       (prefix / POLYCRACK_INSTALL_DOCDIR / "examples" / "quick.toml").string() +
                       "', out='out', threads=1, set=[";
  for (const std::string& o : testing::smallQuickRunOverrides()) {
    if (o != "--set") script += "'" + o + "', ";
  }
  script += "]); print(s['particles'])";
  const ProcessResult r = runExecutable({"/usr/bin/python3", "-c", script}, root);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(std::stoi(r.out), 0) << r.out;
  EXPECT_TRUE(fs::exists(root / "out" / "summary.json"));
  if (pythonHasMatplotlib(root)) {
    EXPECT_TRUE(fs::exists(root / "out" / "pictures" / "stress_strain.png")) << r.err;
  }
}

TEST(Install, CMakeProjectFindsAndLinksTheLibrary) {
  const testing::TempDir scratch("install", "consumer");
  const fs::path& root = scratch.path();
  const fs::path prefix = root / "prefix";
  ASSERT_NO_FATAL_FAILURE(install(prefix, root));

  std::vector<std::string> configure{POLYCRACK_CMAKE_COMMAND,
                                     "-S", POLYCRACK_SOURCE_DIR "/tests/install/consumer",
                                     "-B", (root / "build").string(),
                                     "-G", POLYCRACK_CMAKE_GENERATOR,
                                     "-DCMAKE_CXX_COMPILER=" POLYCRACK_CXX_COMPILER,
                                     "-DCMAKE_PREFIX_PATH=" + prefix.string()};
  if (std::string(POLYCRACK_CXX_COMPILER_LAUNCHER) != "") {
    configure.push_back("-DCMAKE_CXX_COMPILER_LAUNCHER=" POLYCRACK_CXX_COMPILER_LAUNCHER);
  }
  const ProcessResult configured = runExecutable(configure, root);
  ASSERT_EQ(configured.status, 0) << configured.out << configured.err;
  EXPECT_EQ(configured.err.find("CMake Warning"), std::string::npos) << configured.err;
  EXPECT_EQ(configured.err.find("CMake Deprecation Warning"), std::string::npos) << configured.err;

  const ProcessResult built = runExecutable({POLYCRACK_CMAKE_COMMAND, "--build", (root / "build").string()}, root);
  ASSERT_EQ(built.status, 0) << built.out << built.err;
  const ProcessResult consumer = runExecutable({(root / "build" / "consumer").string()}, root);
  ASSERT_EQ(consumer.status, 0) << consumer.err;

  // The same count as the installed program's for examples/quick.toml (10 cm, 5 mm, seed 1).
  const ProcessResult generated = runExecutable(
      {(prefix / POLYCRACK_INSTALL_BINDIR / "polycrack").string(), "generate",
       (prefix / POLYCRACK_INSTALL_DOCDIR / "examples" / "quick.toml").string(), "--out", "generated"},
      root);
  ASSERT_EQ(generated.status, 0) << generated.err;
  // Its first line: "specimen: N particles (...)"; the consumer prints "specimen: N particles".
  // (No std::regex: GCC 12 warns inside it under the sanitizer build's -O1.)
  const std::string line = generated.out.substr(0, generated.out.find('\n'));
  const std::size_t end = line.find(" particles");
  ASSERT_EQ(line.rfind("specimen: ", 0), 0u) << generated.out;
  ASSERT_NE(end, std::string::npos) << generated.out;
  EXPECT_EQ(consumer.out, line.substr(0, end) + " particles\n");
}

}  // namespace
}  // namespace polycrack
