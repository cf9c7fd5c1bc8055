#pragma once
// Running the polycrack binary (or another program) from a test: in the foreground (status,
// stdout and stderr), or in the background (fork/exec), to be signalled and waited for. No shell.
// POSIX only.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace polycrack::testing {

inline const char* kPolycrackBinary = POLYCRACK_BINARY_DIR "/apps/polycrack/polycrack";

inline std::string readTextFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Exit status as a shell reports it: the exit code, or 128 + the signal that ended it.
inline int statusOf(int waitStatus) {
  if (WIFEXITED(waitStatus)) return WEXITSTATUS(waitStatus);
  if (WIFSIGNALED(waitStatus)) return 128 + WTERMSIG(waitStatus);
  return -1;
}

// Starts the program argv[0] (a path) with argv[1..] in `workDirectory`, stdout and stderr sent to
// the given files. No shell.
inline pid_t startExecutable(std::vector<std::string> argv, const std::filesystem::path& workDirectory,
                             const std::filesystem::path& stdoutFile, const std::filesystem::path& stderrFile) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(workDirectory.c_str()) != 0) ::_exit(126);
    const int out = ::open(stdoutFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(126);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    std::vector<char*> raw;
    for (std::string& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    ::execv(raw[0], raw.data());
    ::_exit(127);
  }
  return pid;
}

// The argument vector of `polycrack args...`.
inline std::vector<std::string> polycrackArgv(const std::vector<std::string>& args) {
  std::vector<std::string> argv{kPolycrackBinary};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

// Starts `polycrack args...` in `workDirectory` with stdout and stderr sent to the given files.
inline pid_t startPolycrack(const std::vector<std::string>& args, const std::filesystem::path& workDirectory,
                            const std::filesystem::path& stdoutFile, const std::filesystem::path& stderrFile) {
  return startExecutable(polycrackArgv(args), workDirectory, stdoutFile, stderrFile);
}

inline int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return statusOf(status);
}

// True when the process has ended (its status then in *status); false while it runs.
inline bool hasEnded(pid_t pid, int* status) {
  int raw = 0;
  const pid_t r = ::waitpid(pid, &raw, WNOHANG);
  if (r == pid) {
    *status = statusOf(raw);
    return true;
  }
  return false;
}

struct ProcessResult {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs the program argv[0] with argv[1..] in `workDirectory` to its end (stdout and stderr go
// through files next to it, removed afterwards).
inline ProcessResult runExecutable(const std::vector<std::string>& argv, const std::filesystem::path& workDirectory) {
  const std::filesystem::path out = workDirectory / ".stdout.txt", err = workDirectory / ".stderr.txt";
  ProcessResult r;
  r.status = waitFor(startExecutable(argv, workDirectory, out, err));
  r.out = readTextFile(out);
  r.err = readTextFile(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// Runs `polycrack args...` in `workDirectory` to its end.
inline ProcessResult runPolycrack(const std::vector<std::string>& args, const std::filesystem::path& workDirectory) {
  return runExecutable(polycrackArgv(args), workDirectory);
}

// Whether /usr/bin/python3 has the plotting modules (run in `workDirectory`, which gets two
// temporary files).
inline bool pythonHasMatplotlib(const std::filesystem::path& workDirectory) {
  return runExecutable({"/usr/bin/python3", "-c", "import matplotlib, numpy"}, workDirectory).status == 0;
}

// Whether /usr/bin/python3 can run `import <modules>` (e.g. "vtk", "matplotlib, numpy"), asked
// once per process and module list in a temporary directory of this process.
inline bool pythonHas(const std::string& modules) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("polycrack_python_probe_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const bool available = runExecutable({"/usr/bin/python3", "-c", "import " + modules}, dir).status == 0;
  std::filesystem::remove_all(dir);
  return available;
}

// Waits until `predicate()` holds or the process ends or `timeout` passes; returns predicate().
template <class Predicate>
bool waitUntil(pid_t pid, Predicate predicate, int* endedStatus, std::chrono::seconds timeout = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  *endedStatus = -1;
  while (!predicate()) {
    if (hasEnded(pid, endedStatus)) return predicate();
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace polycrack::testing
