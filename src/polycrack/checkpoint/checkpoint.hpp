#pragma once
// Checkpoints of a run of any test, plane or 3D (DIR/checkpoint.bin, docs/reliability.md):
// everything needed to continue the run bit for bit, in a versioned binary format with a checksum, written
// to a temporary name and renamed.
//
// File layout, little-endian:
//   offset  size  field
//        0     8  magic "PCRKCKPT"
//        8     4  format version (kCheckpointFormatVersion)
//       12     4  reserved, 0
//       16     8  payload length P [bytes]
//       24     8  FNV-1a 64 of the payload
//       32     P  payload:
//                   string  writer ("polycrack 0.1.0")
//                   string  config: the resolved parameters as TOML (parametersToToml)
//                   section "SPEC": particle count, bond count, TestRun::modelFingerprint
//                   section "TEST" (a plane test: LabTest::saveState, the System inside,
//                           "SYST") or "TS3D" (the 3D compression: Compression3DTest::saveState)
//                   section "RUN ": wall seconds so far, the frames of vtk/run.pvd
// A string is a u64 length and the bytes; a section a u32 tag, a u64 length and the content.
//
// Resuming: parse the config, regenerate the specimen (bit-reproducible; its dimension is the
// config's specimen.dimensions), construct the test, then restoreCheckpoint() loads the state
// over it; the fingerprint proves that
// the regenerated specimen is the one the checkpoint was written from.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "polycrack/formats/pvd_collection.hpp"
#include "polycrack/experiments/test_run.hpp"
#include "polycrack/model/parameters.hpp"

namespace polycrack {

inline constexpr char kCheckpointMagic[9] = "PCRKCKPT";
// Format versions: 1 (per-particle separation-cache records), 2 (pair memory per candidate of
// the neighbour list), 3 (the platens' tangential springs), 4 (series rows with the upper platen's
// interval-mean load), 5 (the rig's bodies: control kind, servo state, gripped particles), 6 (a
// body's prescribed velocity as state), 7 (an overlapped pair's crossing edges), 8 (a separated
// pair's clearance, the neighbour list's build angles), 9 (a servo's filtered leader force), 10 (a break's released energy,
// force and chord; the series' acoustic-emission channels; the segment of the loading path). Only the current version is read.
inline constexpr std::uint32_t kCheckpointFormatVersion = 10;
inline constexpr std::size_t kCheckpointHeaderBytes = 32;
inline constexpr const char* kCheckpointFileName = "checkpoint.bin";

// A checkpoint that cannot be used. what() is one line that names the file and the problem:
// missing, truncated, not a checkpoint (magic), a newer format version, a checksum mismatch
// (corrupted), or state that does not fit the regenerated specimen.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the command line keeps across a resume besides the simulation state.
struct CheckpointRunInfo {
  double wallSeconds = 0.0;       // wall time of the run up to the checkpoint [s]
  std::vector<PvdEntry> frames;   // the entries of vtk/run.pvd at the checkpoint
};

// The payload of a checkpoint of `test` (cheap enough to take at every output row: the command
// line keeps the last good state this way and writes it when the run becomes unstable).
// `out` is cleared first and its capacity reused.
void encodeCheckpointPayload(const TestRun& test, const SimulationParameters& parameters,
                             const CheckpointRunInfo& info, std::string* out);
// The same with the specimen's fingerprint (TestRun::modelFingerprint) given: it covers only
// data fixed for a run and is about two thirds of an encoding's
// time (2 of 3 ms for the paper's cube), so a run that encodes its state at every row computes
// it once.
void encodeCheckpointPayload(const TestRun& test, const SimulationParameters& parameters,
                             const CheckpointRunInfo& info, std::uint64_t specimenFingerprint, std::string* out);
// Header + payload: the bytes of checkpoint.bin.
std::string sealCheckpoint(std::string_view payload);
// Writes sealed bytes atomically to `file` (formats/atomic_file). Throws std::runtime_error.
void writeCheckpointFile(const std::filesystem::path& file, std::string_view sealed);

// A checked checkpoint: header, checksum and the leading strings read.
struct Checkpoint {
  std::string source;      // file name for messages
  std::uint32_t version = 0;
  std::string writer;      // "polycrack 0.1.0"
  std::string configToml;  // the resolved parameters
  std::string payload;     // the whole payload (the state follows the two strings)
  std::size_t stateOffset = 0;
};

// Checks the header (length, magic, version), the payload length and the checksum, and reads
// the writer and config strings. `source` names the bytes in messages. Throws CheckpointError.
Checkpoint decodeCheckpoint(std::string bytes, const std::string& source);
// Reads and decodes `file`. Throws CheckpointError (also when the file is missing).
Checkpoint readCheckpointFile(const std::filesystem::path& file);

// Loads the state of `checkpoint` into `test`, which must have been constructed from the
// parameters of checkpoint.configToml and the specimen they generate. Returns the run info.
// Throws CheckpointError (the test is then partly overwritten and must be discarded).
CheckpointRunInfo restoreCheckpoint(const Checkpoint& checkpoint, TestRun& test);
// The same from a payload of encodeCheckpointPayload.
CheckpointRunInfo restoreCheckpointPayload(std::string_view payload, const std::string& source,
                                           TestRun& test);

}  // namespace polycrack
