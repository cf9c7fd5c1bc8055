#pragma once
// The outcome of a run as every front end reports it: the command line's exit status, the
// ensemble's `status` column, the Python module's result (docs/reliability.md).
namespace polycrack {

inline constexpr int kRunDone = 0;
inline constexpr int kRunOutputError = 1;   // an output could not be written (disk full, permissions)
inline constexpr int kRunBadInput = 2;      // the config, the specimen or the run directory is unusable
inline constexpr int kRunUnstable = 3;      // the simulation became unstable; the last good state is written
inline constexpr int kRunInterrupted = 130; // stopped by the front end's flag; a checkpoint is written

}  // namespace polycrack
