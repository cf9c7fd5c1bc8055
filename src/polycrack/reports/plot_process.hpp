#pragma once
// Starting the plotting scripts (scripts/plot_run.py, scripts/plot_ensemble.py) without a shell:
// the program and its arguments go to posix_spawn as an argument vector, so no character of a
// directory name (quotes, spaces, $, backslashes, a leading '-', non-ASCII) is ever interpreted;
// the child's stderr comes back through a pipe, so that a failure can be reported in the
// program's own words; the exit status is checked.
//
// Where the scripts are (the first that holds the script, EXE the directory of /proc/self/exe
// with links resolved, SHARE the install's data directory relative to its bin directory,
// "../share/polycrack" by default; no path of the source tree is compiled in):
//   1. $POLYCRACK_SCRIPTS_DIR when it is set and not empty (then only there);
//   1b. the folder a front end that is not a program of its own named (setScriptsDirectory: the
//       Python module, from the place of its shared object);
//   2. EXE/SHARE     an install: PREFIX/bin/polycrack -> PREFIX/share/polycrack/; also the
//                    build tree's test executables (build/tests/ -> build/share/polycrack/)
//   3. EXE/../SHARE  the build tree's program: build/apps/polycrack/ -> build/share/polycrack/
// CMake copies the scripts into build/share/polycrack/ at configure time and installs them to
// PREFIX/share/polycrack/ (docs/architecture.md, "Install").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace polycrack {

// How a program ended.
struct ProgramOutcome {
  bool started = false;     // false: it could not be started (startError says why)
  int exitStatus = -1;      // its exit code, or 128 + the signal that ended it
  std::string startError;   // e.g. "cannot start /usr/bin/python3: No such file or directory"
  std::string errorOutput;  // what it wrote to stderr (the last 64 KiB)

  bool succeeded() const { return started && exitStatus == 0; }
  // One line for a warning: the last non-empty line of its stderr, else its status.
  std::string reason() const;
};

// Runs argv[0] (a path: no PATH search) with the arguments argv[1..], this process's environment
// and working directory, its stdout inherited and its stderr captured; waits for its end. No
// shell is involved. argv must not be empty.
ProgramOutcome runProgram(const std::vector<std::string>& argv);

// The script `name` (e.g. "plot_run.py") by the lookup above; an error message naming the places
// searched (and POLYCRACK_SCRIPTS_DIR) when it is in none of them.
struct ScriptLookup {
  std::filesystem::path script;  // empty when not found
  std::string error;
};
ScriptLookup findScript(const std::string& name);

// The folder of the scripts for a front end whose /proc/self/exe is another program's (the Python
// module inside /usr/bin/python3): searched after $POLYCRACK_SCRIPTS_DIR and before EXE. Set
// once, at start-up, before any run (not synchronised).
void setScriptsDirectory(const std::filesystem::path& directory);

// Runs `/usr/bin/python3 SCRIPT ABSOLUTE_DIR` (Debian's python with matplotlib). Returns nothing
// when it succeeded, else one line that says why not: the script was not found, python could
// not be started, or the script's own last line of error ("plot_run.py: .../series.csv: needs at
// least 2 rows").
std::optional<std::string> runPlotScript(const std::string& script, const std::filesystem::path& dir);

}  // namespace polycrack
