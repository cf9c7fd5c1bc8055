// reports/plot_process: a program started by argument vector gets its arguments verbatim (no shell
// reads them), its exit status, signal and stderr come back, a program that cannot be started
// says why; the plotting scripts are found next to the executable (build/share/polycrack/ for
// the build tree's test executables) or in $POLYCRACK_SCRIPTS_DIR.
#include "polycrack/reports/plot_process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

TEST(ioPlotProcess, ArgumentsArriveVerbatimAndStderrComesBack) {
  // The shell here is the started program itself; the argument after "sh" is $1, never parsed.
  const std::string argument = "a'; touch x; echo \"$HOME\" `id` \\ -x b\xC3\xA9t\xC3\xB6n";
  const ProgramOutcome outcome = runProgram({"/bin/sh", "-c", "printf 'first\\n%s\\n' \"$1\" >&2; exit 3", "sh", argument});
  ASSERT_TRUE(outcome.started) << outcome.startError;
  EXPECT_FALSE(outcome.succeeded());
  EXPECT_EQ(outcome.exitStatus, 3);
  EXPECT_EQ(outcome.errorOutput, "first\n" + argument + "\n");
  EXPECT_EQ(outcome.reason(), argument);
}

TEST(ioPlotProcess, SuccessSignalAndStartFailure) {
  EXPECT_TRUE(runProgram({"/bin/true"}).succeeded());
  const ProgramOutcome silent = runProgram({"/bin/false"});
  EXPECT_EQ(silent.exitStatus, 1);
  EXPECT_EQ(silent.reason(), "exit status 1, no message");
  const ProgramOutcome killed = runProgram({"/bin/sh", "-c", "kill -TERM $$"});
  EXPECT_EQ(killed.exitStatus, 128 + 15);
  EXPECT_EQ(killed.reason().rfind("ended by signal 15", 0), 0u) << killed.reason();
  const ProgramOutcome missing = runProgram({"/nonexistent/program", "x"});
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(missing.reason(), "cannot start /nonexistent/program: No such file or directory");
}

TEST(ioPlotProcess, ScriptsNextToTheExecutableOrInTheEnvironmentVariable) {
  ::unsetenv("POLYCRACK_SCRIPTS_DIR");
  const ScriptLookup built = findScript("plot_run.py");
  ASSERT_FALSE(built.script.empty()) << built.error;
  EXPECT_TRUE(fs::equivalent(built.script, fs::path(POLYCRACK_BINARY_DIR) / "share" / "polycrack" / "plot_run.py"))
      << built.script;
  const ScriptLookup none = findScript("no_such_script.py");
  EXPECT_TRUE(none.script.empty());
  EXPECT_EQ(none.error.rfind("no_such_script.py not found in ", 0), 0u) << none.error;
  EXPECT_NE(none.error.find("/share/polycrack or "), std::string::npos) << none.error;
  EXPECT_NE(none.error.find("; set POLYCRACK_SCRIPTS_DIR"), std::string::npos) << none.error;

  const testing::TempDir scratch("io_plot_process", "override");
  std::ofstream(scratch.path() / "plot_run.py") << "import sys\nsys.exit(0)\n";
  ::setenv("POLYCRACK_SCRIPTS_DIR", scratch.path().c_str(), 1);
  EXPECT_EQ(findScript("plot_run.py").script, scratch.path() / "plot_run.py");
  const ScriptLookup elsewhere = findScript("plot_ensemble.py");  // only there, not next to the executable
  EXPECT_EQ(elsewhere.error, "plot_ensemble.py not found in " + scratch.path().string() + " (POLYCRACK_SCRIPTS_DIR)");
  ::unsetenv("POLYCRACK_SCRIPTS_DIR");
}

}  // namespace
}  // namespace polycrack
