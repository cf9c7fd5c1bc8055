#include "polycrack/reports/plot_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

// The scripts' directory relative to the program's (CMake: from CMAKE_INSTALL_BINDIR to
// CMAKE_INSTALL_DATADIR/polycrack); a relative path, never one of the source tree.
#ifndef POLYCRACK_SCRIPTS_RELATIVE_DIR
#define POLYCRACK_SCRIPTS_RELATIVE_DIR "../share/polycrack"
#endif

extern char** environ;

namespace polycrack {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kKeptErrorBytes = 64 * 1024;
constexpr const char* kPython = "/usr/bin/python3";

// Reads `fd` to its end, keeping the last kKeptErrorBytes.
std::string readToEnd(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > 2 * kKeptErrorBytes) text.erase(0, text.size() - kKeptErrorBytes);
  }
  if (text.size() > kKeptErrorBytes) text.erase(0, text.size() - kKeptErrorBytes);
  return text;
}

// Exit status as a shell reports it: the exit code, or 128 + the signal that ended it.
int statusOf(int waitStatus) {
  if (WIFEXITED(waitStatus)) return WEXITSTATUS(waitStatus);
  if (WIFSIGNALED(waitStatus)) return 128 + WTERMSIG(waitStatus);
  return -1;
}

// The directory of the running program, links resolved; empty when /proc is not there.
fs::path programDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string ProgramOutcome::reason() const {
  if (!started) return startError;
  const std::size_t end = errorOutput.find_last_not_of(" \t\r\n");
  if (end != std::string::npos) {
    const std::size_t newline = errorOutput.find_last_of('\n', end);
    const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
    const std::size_t length = end + 1 - begin;
    return length > 500 ? errorOutput.substr(begin, 500) + "..." : errorOutput.substr(begin, length);
  }
  if (exitStatus > 128) return "ended by signal " + std::to_string(exitStatus - 128) + " (" + strsignal(exitStatus - 128) + ")";
  return "exit status " + std::to_string(exitStatus) + ", no message";
}

ProgramOutcome runProgram(const std::vector<std::string>& argv) {
  ProgramOutcome outcome;
  const auto failed = [&](const char* what, int error) {
    outcome.startError = std::string(what) + " " + argv.at(0) + ": " + std::strerror(error);
    return outcome;
  };
  std::vector<char*> raw;
  raw.reserve(argv.size() + 1);
  for (const std::string& a : argv) raw.push_back(const_cast<char*>(a.c_str()));
  raw.push_back(nullptr);

  // Both ends close on exec; the child's stderr is a dup2 of the write end (dup2 clears the flag).
  int pipeEnds[2];
  if (::pipe2(pipeEnds, O_CLOEXEC) != 0) return failed("cannot make a pipe for", errno);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], STDERR_FILENO);
  pid_t pid = 0;
  const int spawnError = ::posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipeEnds[1]);
  if (spawnError != 0) {
    ::close(pipeEnds[0]);
    return failed("cannot start", spawnError);
  }
  outcome.started = true;
  outcome.errorOutput = readToEnd(pipeEnds[0]);
  ::close(pipeEnds[0]);
  int waitStatus = 0;
  while (::waitpid(pid, &waitStatus, 0) < 0) {
    if (errno != EINTR) {
      outcome.exitStatus = -1;
      outcome.errorOutput += std::string("waitpid: ") + std::strerror(errno) + "\n";
      return outcome;
    }
  }
  outcome.exitStatus = statusOf(waitStatus);
  return outcome;
}

namespace {
fs::path& frontEndScriptsDirectory() {
  static fs::path directory;
  return directory;
}
}  // namespace

void setScriptsDirectory(const fs::path& directory) { frontEndScriptsDirectory() = directory; }

ScriptLookup findScript(const std::string& name) {
  ScriptLookup lookup;
  std::error_code ec;
  const char* override = std::getenv("POLYCRACK_SCRIPTS_DIR");
  std::vector<fs::path> places;
  if (override != nullptr && *override != '\0') {
    places.push_back(override);
  } else {
    if (!frontEndScriptsDirectory().empty()) places.push_back(frontEndScriptsDirectory());
    if (const fs::path exe = programDirectory(); !exe.empty()) {
      places.push_back(exe / POLYCRACK_SCRIPTS_RELATIVE_DIR);
      places.push_back(exe.parent_path() / POLYCRACK_SCRIPTS_RELATIVE_DIR);
    }
  }
  for (const fs::path& place : places) {
    if (fs::is_regular_file(place / name, ec)) {
      lookup.script = (place / name).lexically_normal();
      return lookup;
    }
  }
  lookup.error = name + " not found in ";
  if (places.empty()) lookup.error += "any place (/proc/self/exe unreadable)";
  for (std::size_t i = 0; i < places.size(); ++i) {
    lookup.error += (i > 0 ? " or " : "") + places[i].lexically_normal().string();
  }
  lookup.error += override != nullptr && *override != '\0' ? " (POLYCRACK_SCRIPTS_DIR)"
                                                           : "; set POLYCRACK_SCRIPTS_DIR to the folder that holds it";
  return lookup;
}

std::optional<std::string> runPlotScript(const std::string& script, const fs::path& dir) {
  const ScriptLookup lookup = findScript(script);
  if (lookup.script.empty()) return lookup.error;
  // An absolute directory: no argument that starts with '-', none relative to another directory.
  std::error_code ec;
  const fs::path absolute = fs::absolute(dir, ec);
  const ProgramOutcome outcome = runProgram({kPython, lookup.script.string(), (ec ? dir : absolute).string()});
  if (outcome.succeeded()) return std::nullopt;
  return outcome.reason();
}

}  // namespace polycrack
