#pragma once
// `polycrack run` and `polycrack check` of a 3D config (specimen.dimensions = 3): the compression
// test of experiments3d/compression3d through the run policy every test shares (run/run_session:
// RunSession over this test's RunArtifacts) and the writers of reports/run_directory and
// reports/compression3d_report, with its checkpoints and `polycrack resume` (checkpoint/checkpoint,
// section "TS3D"); Python's polycrack.Test steps it through the same artifacts, and an
// ensemble's realisations are such runs; calibration runs its own 3D virtual tests
// (studies/calibration3d).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/reports/compression3d_report.hpp"
#include "polycrack/run/run_request.hpp"

namespace polycrack {

// The 3D compression's artifacts for the run policy: its last good state as a checkpoint payload
// (kept in memory, sealed into DIR/checkpoint.bin), its VTK frames, breaks.csv and summary.json;
// the pictures of series.csv by scripts/plot_run.py.
class Compression3DArtifacts final : public RunArtifacts {
 public:
  Compression3DArtifacts(std::filesystem::path dir, const SimulationParameters& parameters, Compression3DTest& test);
  TestRun& test() override { return test_; }
  void keepState(double wallSeconds) override;
  void restoreKeptState() override;
  bool writesCheckpoints() const override { return true; }
  void writeCheckpoint() override;
  std::string checkpointPayload(double wallSeconds) const override;
  void writeFrame() override { frames_.write(test_); }
  // A resume: the frames of vtk/run.pvd at the checkpoint.
  void restoreFrames(std::vector<PvdEntry> frames) { frames_.restore(std::move(frames)); }
  void writeRunningTables() override;
  void writeOutputs(const RunFigures& figures, bool plots) override;

 private:
  std::filesystem::path dir_;
  const SimulationParameters& parameters_;
  Compression3DTest& test_;
  Frames3D frames_;
  std::uint64_t modelFingerprint_;  // of the test's fixed data, for every encoding (computed once)
  std::string lastGood_;            // the state after the last good output row, encoded
};

// Everything `run` does with a 3D request before it writes: the config's parameters (already read
// and checked by the config reader), the specimen generated and the test built. False with
// *error set ("SOURCE: ...") when the specimen cannot be generated.
bool checkRunInput3D(const RunRequest& request, const SimulationParameters& parameters, Specimen3D* specimen,
                     std::optional<Compression3DTest>* test, std::string* error);

// runConfig for specimen.dimensions = 3 (run/run_request.cpp dispatches to it).
RunReport runConfig3D(const RunRequest& request, SimulationParameters parameters, const RunHooks& hooks);

// resumeRun of a checkpoint whose config has specimen.dimensions = 3 (run/run_request.cpp
// dispatches to it, with the checkpoint read and its config parsed): the specimen regenerated,
// the test built and restored, the run continued in `dir` to its end. `threads` as resumeRun's.
RunReport resumeRun3D(const std::filesystem::path& dir, const Checkpoint& checkpoint, SimulationParameters parameters,
                      int threads, const RunHooks& hooks);

}  // namespace polycrack
