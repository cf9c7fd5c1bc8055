#pragma once
// The run policy, shared by every front end (the command line, an ensemble's realisations, a
// Python module): run a test to its end in its run directory, keeping the last good state of
// every output row, rolling back to it on an instability, writing VTK frames and checkpoints at
// their cadence (output.vtk_every, output.checkpoint_every rows), stopping cleanly when the
// front end raises its stop flag, and writing every output at the end (io/reports/run_directory,
// io/reports/run_visuals). The front end parses, starts, shows progress (RunControl::onRow) and prints.
#include <csignal>
#include <filesystem>
#include <functional>

#include "polycrack/io/reports/run_directory.hpp"
#include "polycrack/io/reports/run_visuals.hpp"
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
  std::function<void(const LabTest&)> onRow;
  bool plots = true;               // draw the matplotlib plots at the end
  int threads = 1;                 // reported in summary.json
  double wallSecondsBefore = 0.0;  // wall time of the runs before a resume [s]
};

struct RunOutcome {
  int status = kRunDone;  // kRunDone, kRunUnstable or kRunInterrupted
  RunFigures figures;     // as written to summary.json
};

// Runs `test` (fresh, or restored from DIR/checkpoint.bin) to its end, an instability or the stop
// flag, and writes every output into `dir` (which prepareOutputDirectory made). On an
// instability the test is restored to the last good state, whose outputs and checkpoint are
// written. Throws what the writers throw (std::runtime_error: an output could not be written).
RunOutcome runToEnd(const std::filesystem::path& dir, const SimulationParameters& parameters,
                    const Specimen& specimen, LabTest& test, RunVisuals& visuals, const RunControl& control);

// Peak resident memory of this process so far [MiB]: getrusage's ru_maxrss (KiB on Linux).
double peakResidentMemoryMib();

}  // namespace polycrack
