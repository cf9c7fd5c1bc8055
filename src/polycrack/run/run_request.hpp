#pragma once
// A run of a config into its run directory, whole: what `polycrack run CONFIG --out DIR --set ...`
// and `polycrack resume DIR` do, for every front end (the command line, an ensemble's
// realisations, a Python module). Bad input is reported, not printed: RunReport::error is the one
// line the front end shows (status kRunBadInput); nothing is written before the input is valid.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/run/run_session.hpp"

namespace polycrack {

struct RunRequest {
  std::filesystem::path config;        // the TOML config file (docs/config.md)
  std::filesystem::path out;           // the run directory
  std::vector<std::string> overrides;  // "section.key=value", as --set
  int threads = 0;                     // the run's threads; 0: run.threads of the config, else OpenMP's default
  bool force = false;                  // overwrite a directory that holds another run
  std::string configText;              // when not empty: the config's TOML itself (a Python dict);
                                       // `config` then only names it in messages
};

struct RunHooks {
  RunControl control;  // the stop flag, onRow and plots (threads and wallSecondsBefore are set here)
  // After the run directory is ready and the test is built, before the first step (the command
  // line installs its signal handlers and prints the specimen and the time step); the plane
  // specimen, or null for a 3D one. May be empty.
  std::function<void(const TestRun&, const Specimen*, int threads)> onStart;
  // After the run has ended and its outputs are written (the command line prints its summary).
  std::function<void(const TestRun&, const RunOutcome&)> onEnd;
};

struct RunReport {
  int status = kRunDone;
  std::string error;   // one line for kRunBadInput (and an output error), without a program prefix
  std::string notice;  // one line for a resume with nothing to do (status kRunDone)
  RunFigures figures;  // of a run that ran
};

// Validates the request, prepares the run directory, writes config.toml and the specimen, and runs
// the test to its end with the run policy (run_session). Throws what the writers throw.
RunReport runConfig(const RunRequest& request, const RunHooks& hooks);

// Continues the interrupted run in `dir` from its checkpoint, bit for bit.
RunReport resumeRun(const std::filesystem::path& dir, int threads, const RunHooks& hooks);

// What a step that needs a plane specimen answers for a valid config of specimen.dimensions = 3
// (status 2). Every front end takes a 3D config to its own 3D path before it: runConfig (`polycrack
// run`, Python's polycrack.run), `polycrack check`, resumeRun (`polycrack resume`), ensembles and
// Python's polycrack.Test run the 3D tests (run/run3d), calibration its 3D virtual tests
// (studies/calibration3d).
inline constexpr std::string_view kNo3DFrontEndMessage =
    "specimen.dimensions = 3: this step needs a plane specimen (specimen.dimensions = 2); the front ends take "
    "a 3D config to their 3D path (`polycrack run`, `check`, `resume`, `ensemble`, `calibrate`, polycrack.run, "
    "polycrack.Test, polycrack.calibrate)";

// The parameters of a config (a file, or request.configText) with overrides, of either dimension.
// Returns false with *error set (the config's own message).
bool loadRunParameters(const RunRequest& request, SimulationParameters* parameters, std::string* error);

// The parameters and the specimen of a config (a file, or request.configText) with overrides. A 3D
// config is refused with kNo3DFrontEndMessage.
bool loadRunInput(const RunRequest& request, SimulationParameters* parameters, Specimen* specimen, std::string* error);

// The parameters and the specimen of a config file with overrides. Returns false with *error set (the
// config's own message, or "CONFIG: <what the generator refused>").
bool loadRunInput(const std::filesystem::path& config, const std::vector<std::string>& overrides,
                  SimulationParameters* parameters, Specimen* specimen, std::string* error);

// The test of valid parameters and their specimen, built as `run` builds it: false with *error set
// ("SOURCE: <key>: ...") when the specimen cannot hold the test (an experiment's SpecimenError, e.g. a
// grip that holds no particle). Nothing is written.
bool buildLabTest(const std::filesystem::path& source, const SimulationParameters& parameters, const Specimen& specimen,
                  std::optional<LabTest>* test, std::string* error);

// Everything `run` does with a request of a plane config before it writes: reads and validates the
// config, generates the specimen and builds the test. What `polycrack check` answers (a 3D config:
// run/run3d checkRunInput3D after loadRunParameters): a request it accepts runs (status 0 or 3);
// one it refuses is refused by `run` with the same one line (status 2).
bool checkRunInput(const RunRequest& request, SimulationParameters* parameters, Specimen* specimen,
                   std::string* error);

// Makes `dir` the run directory of a new run (prepareOutputDirectory: refuses a directory that
// holds another run unless `force`) and writes config.toml of `parameters`. Returns false with
// *error set (the one line, with a hint to `polycrack resume` when the directory holds an
// interrupted run).
bool prepareRunDirectory(const std::filesystem::path& dir, bool force, const SimulationParameters& parameters,
                         std::string* error);

// Reads a checkpoint file, its config and (when `specimen` is not null) the plane specimen it
// regenerates; a 3D checkpoint with a specimen asked for is refused (kNo3DFrontEndMessage: the
// front ends of the plane test only). Returns false with *error set.
bool loadCheckpointInput(const std::filesystem::path& file, Checkpoint* checkpoint, SimulationParameters* parameters,
                         Specimen* specimen, std::string* error);

// What `resume` does with a constructed test of either dimension before it runs on: the
// checkpoint's state loaded into it (*info: the wall time and frames), and the run directory's
// vtk/ and pictures/ made again. A report to return at once (status 2 for a checkpoint that does
// not fit or a directory that cannot be made; the notice of a run that has already ended), or
// none when the run goes on.
std::optional<RunReport> restoreForResume(const std::filesystem::path& dir, const Checkpoint& checkpoint,
                                         TestRun& test, CheckpointRunInfo* info);

// Puts a thread count into the parameters (over run.threads when positive; the test built from
// them runs with it, System::threadCount) and returns the count the run uses
// (core/parallel.hpp runThreadCount). OpenMP's process-wide settings are left as they are.
int applyThreads(SimulationParameters& parameters, int threads);

}  // namespace polycrack
