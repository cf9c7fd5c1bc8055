#pragma once
// The run policy, shared by every front end (the command line, an ensemble's realisations, a
// Python module): run a test to its end in its run directory, keeping the last good state of
// every output row, rolling back to it on an instability, writing VTK frames and checkpoints at
// their cadence (output.vtk_every, output.checkpoint_every rows), stopping cleanly when the
// front end raises its stop flag, and writing every output at the end (reports/run_directory,
// reports/run_visuals). The front end parses, starts, shows progress (RunControl::onRow) and prints.
// The policy drives a TestRun (experiments/test_run.hpp) through RunArtifacts, what each kind of
// test keeps and writes: the plane test on the rig here (its checkpoints and frames), the 3D
// compression in run/run3d.
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "polycrack/reports/emission_report.hpp"
#include "polycrack/reports/run_directory.hpp"
#include "polycrack/reports/run_visuals.hpp"
#include "polycrack/run/run_status.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

struct RunControl {
  // Raised by the front end (a signal handler, a Python KeyboardInterrupt): the run stops after
  // the current output interval with kRunInterrupted and a checkpoint. May be null.
  const volatile std::sig_atomic_t* stop = nullptr;
  // Called after every series row (a progress bar). May be empty.
  std::function<void(const TestRun&)> onRow;
  bool plots = true;               // draw the matplotlib plots at the end
  int threads = 1;                 // reported in summary.json
  double wallSecondsBefore = 0.0;  // wall time of the runs before a resume [s]
};

struct RunOutcome {
  int status = kRunDone;  // kRunDone, kRunUnstable or kRunInterrupted
  RunFigures figures;     // as written to summary.json
};

// What the run policy does with a test besides stepping it, for one kind of test (the seam
// between the dimensions, docs/architecture.md section 6): keep the state after a good output row
// and go back to it, the checkpoint of the kept state, the current state as a checkpoint payload
// (a front end's save), a VTK frame of the current row, the tables of the run so far beside
// series.csv (breaks, events), and every output but series.csv at the end.
class RunArtifacts {
 public:
  virtual ~RunArtifacts() = default;
  virtual TestRun& test() = 0;
  virtual void keepState(double wallSeconds) = 0;
  virtual void restoreKeptState() = 0;
  // Whether the test has a checkpoint file (DIR/checkpoint.bin, `polycrack resume`).
  virtual bool writesCheckpoints() const = 0;
  virtual void writeCheckpoint() = 0;
  // The current state with the frames so far and `wallSeconds` [s], as checkpoint.bin's payload.
  virtual std::string checkpointPayload(double wallSeconds) const = 0;
  virtual void writeFrame() = 0;
  virtual void writeRunningTables() = 0;
  virtual void writeOutputs(const RunFigures& figures, bool plots) = 0;
};

// The run policy one output row at a time, for a front end that steps the test itself (the
// Python module's Test with a run directory); runToEnd is its loop. `dir` was made by
// prepareOutputDirectory (or holds the interrupted run being resumed); every reference must
// outlive the session.
class RunSession {
 public:
  RunSession(std::filesystem::path dir, const SimulationParameters& parameters, const Specimen& specimen,
             LabTest& test, RunVisuals& visuals, RunControl control);
  // The policy over a test's own artifacts (the 3D compression: run/run3d).
  RunSession(std::filesystem::path dir, const SimulationParameters& parameters, RunArtifacts& artifacts,
             RunControl control);
  ~RunSession();

  // One output row of the test, then the VTK frame, the series and the checkpoint at their
  // cadence, and the state kept as the last good one. Returns whether the test still runs (false
  // after its end or an instability). RunControl::stop and onRow are the caller's business here.
  bool advanceRow();

  // Ends the session: on an instability the test goes back to the last good state; the
  // checkpoint is written (removed after a completed run with checkpoints off), and every output
  // of the run as it stands (a test still running reads as interrupted). Call it once.
  RunOutcome finish();

  // The test's state as a checkpoint file's payload, with the session's frames and wall time.
  std::string checkpointPayload() const;

  const std::filesystem::path& directory() const { return dir_; }

 private:
  class PlaneArtifacts;
  double wallSeconds() const;

  std::filesystem::path dir_;
  const SimulationParameters& parameters_;
  std::unique_ptr<PlaneArtifacts> plane_;  // the plane test's artifacts, when constructed with a LabTest
  RunArtifacts& artifacts_;
  TestRun& test_;
  RunControl control_;
  std::chrono::steady_clock::time_point start_;
};

// Runs `test` (fresh, or restored from DIR/checkpoint.bin) to its end, an instability or the stop
// flag, and writes every output into `dir` (which prepareOutputDirectory made). On an
// instability the test is restored to the last good state, whose outputs and checkpoint are
// written. Throws what the writers throw (std::runtime_error: an output could not be written).
RunOutcome runToEnd(const std::filesystem::path& dir, const SimulationParameters& parameters,
                    const Specimen& specimen, LabTest& test, RunVisuals& visuals, const RunControl& control);

// The same for a test's own artifacts (the 3D compression: run/run3d).
RunOutcome runToEnd(const std::filesystem::path& dir, const SimulationParameters& parameters, RunArtifacts& artifacts,
                    const RunControl& control);

// Peak resident memory of this process so far [MiB]: getrusage's ru_maxrss (KiB on Linux).
double peakResidentMemoryMib();

}  // namespace polycrack
