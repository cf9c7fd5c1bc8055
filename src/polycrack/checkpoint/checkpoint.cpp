#include "polycrack/checkpoint/checkpoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "polycrack/core/binary_stream.hpp"
#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/config/config.hpp"

namespace polycrack {
namespace {

constexpr const char* kWriter = "polycrack 0.1.0";
constexpr std::uint32_t kSpecimenTag = sectionTag("SPEC");
constexpr std::uint32_t kRunTag = sectionTag("RUN ");
// A checkpoint of the paper's cube is a few MiB; anything above this is not one of ours.
constexpr std::uint64_t kMaxPayloadBytes = std::uint64_t{1} << 36;

// Unsigned little-endian integer of `bytes` bytes at `at` (the caller checked the length).
std::uint64_t little(std::string_view data, std::size_t at, std::size_t bytes) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < bytes; ++k) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(data[at + k])) << (8 * k);
  return v;
}

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw CheckpointError(source + ": " + problem);
}

}  // namespace

void encodeCheckpointPayload(const TestRun& test, const SimulationParameters& parameters,
                             const CheckpointRunInfo& info, std::string* out) {
  encodeCheckpointPayload(test, parameters, info, test.modelFingerprint(), out);
}

void encodeCheckpointPayload(const TestRun& test, const SimulationParameters& parameters,
                             const CheckpointRunInfo& info, std::uint64_t specimenFingerprint, std::string* out) {
  out->clear();
  BinaryWriter w(out);
  w.string(kWriter);
  w.string(parametersToToml(parameters));
  const std::size_t specimen = w.beginSection(kSpecimenTag);
  const TestCounts counts = test.counts();
  w.size(counts.particles);
  w.size(counts.bonds);
  w.u64(specimenFingerprint);
  w.endSection(specimen);
  test.saveState(w);
  const std::size_t run = w.beginSection(kRunTag);
  w.f64(info.wallSeconds);
  w.size(info.frames.size());
  for (const PvdEntry& e : info.frames) {
    w.f64(e.time_s);
    w.string(e.file);
    w.i64(e.part);
  }
  w.endSection(run);
}

std::string sealCheckpoint(std::string_view payload) {
  std::string bytes;
  bytes.reserve(kCheckpointHeaderBytes + payload.size());
  bytes.append(kCheckpointMagic, 8);
  BinaryWriter w(&bytes);
  w.u32(kCheckpointFormatVersion);
  w.u32(0);
  w.u64(payload.size());
  w.u64(fnv1a64(payload));
  bytes.append(payload);
  return bytes;
}

void writeCheckpointFile(const std::filesystem::path& file, std::string_view sealed) {
  writeFileAtomically(file, sealed);
}

Checkpoint decodeCheckpoint(std::string bytes, const std::string& source) {
  Checkpoint c;
  c.source = source;
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kCheckpointMagic, 8) != 0) {
    if (bytes.empty()) fail(source, "empty file, not a polycrack checkpoint");
    // A prefix of the magic is a checkpoint cut short; anything else is a foreign file.
    if (bytes.size() < 8 && std::memcmp(bytes.data(), kCheckpointMagic, bytes.size()) == 0) {
      fail(source, "truncated checkpoint (" + std::to_string(bytes.size()) + " bytes)");
    }
    fail(source, "not a polycrack checkpoint (wrong magic bytes)");
  }
  if (bytes.size() < kCheckpointHeaderBytes) {
    fail(source, "truncated checkpoint (" + std::to_string(bytes.size()) + " bytes, the header alone has " +
                     std::to_string(kCheckpointHeaderBytes) + ")");
  }
  c.version = static_cast<std::uint32_t>(little(bytes, 8, 4));
  if (c.version > kCheckpointFormatVersion) {
    fail(source, "written by a newer polycrack (checkpoint format version " + std::to_string(c.version) +
                     ", this one reads up to " + std::to_string(kCheckpointFormatVersion) + ")");
  }
  if (c.version == 0) fail(source, "invalid checkpoint format version 0");
  if (c.version < kCheckpointFormatVersion) {
    fail(source, "written by an older polycrack (checkpoint format version " + std::to_string(c.version) +
                     ", this one reads version " + std::to_string(kCheckpointFormatVersion) +
                     "): rerun from the start");
  }
  const std::uint64_t length = little(bytes, 16, 8);
  const std::uint64_t checksum = little(bytes, 24, 8);
  const std::uint64_t have = bytes.size() - kCheckpointHeaderBytes;
  if (length > kMaxPayloadBytes) fail(source, "corrupted checkpoint (implausible payload length)");
  if (have < length) {
    fail(source, "truncated checkpoint (" + std::to_string(bytes.size()) + " bytes of " +
                     std::to_string(length + kCheckpointHeaderBytes) + ")");
  }
  if (have > length) fail(source, "corrupted checkpoint (" + std::to_string(have - length) + " trailing bytes)");
  c.payload = bytes.substr(kCheckpointHeaderBytes);
  if (fnv1a64(c.payload) != checksum) fail(source, "corrupted checkpoint (checksum mismatch)");
  try {
    BinaryReader r(c.payload, "checkpoint");
    c.writer = r.string();
    c.configToml = r.string();
    c.stateOffset = c.payload.size() - r.remaining();
  } catch (const BinaryFormatError& e) {
    fail(source, std::string("malformed checkpoint: ") + e.what());
  }
  return c;
}

Checkpoint readCheckpointFile(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) fail(source, "is a directory, expected a checkpoint file");
  std::FILE* stream = std::fopen(file.c_str(), "rb");
  if (stream == nullptr) fail(source, std::string("cannot open the checkpoint: ") + std::strerror(errno));
  std::string bytes;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, stream)) > 0) {
    bytes.append(buffer, got);
    if (bytes.size() > kMaxPayloadBytes + kCheckpointHeaderBytes) {
      std::fclose(stream);
      fail(source, "too large for a polycrack checkpoint");
    }
  }
  const bool readError = std::ferror(stream) != 0;
  std::fclose(stream);
  if (readError) fail(source, "cannot read the checkpoint");
  return decodeCheckpoint(std::move(bytes), source);
}

CheckpointRunInfo restoreCheckpointPayload(std::string_view payload, const std::string& source,
                                           TestRun& test) {
  CheckpointRunInfo info;
  try {
    BinaryReader r(payload, "checkpoint");
    (void)r.string();  // writer
    (void)r.string();  // config
    BinaryReader specimen = r.section(kSpecimenTag, "SPEC");
    const std::uint64_t particles = specimen.u64(), bonds = specimen.u64(), fingerprint = specimen.u64();
    specimen.expectEnd();
    const TestCounts counts = test.counts();
    if (particles != counts.particles || bonds != counts.bonds || fingerprint != test.modelFingerprint()) {
      fail(source, "the specimen regenerated from the checkpoint's config (" + std::to_string(counts.particles) +
                       " particles, " + std::to_string(counts.bonds) + " bonds) differs from the one it was " +
                       "written from (" + std::to_string(particles) + " particles, " + std::to_string(bonds) +
                       " bars): written by another polycrack build? cannot resume");
    }
    test.loadState(r);
    BinaryReader run = r.section(kRunTag, "RUN ");
    info.wallSeconds = run.f64();
    const std::size_t frames = run.count(8 + 8 + 8);
    info.frames.resize(frames);
    for (PvdEntry& e : info.frames) {
      e.time_s = run.f64();
      e.file = run.string();
      const std::int64_t part = run.i64();
      if (part < 0 || part > 1000) run.fail("a frame's part is out of range");
      e.part = static_cast<int>(part);
    }
    run.expectEnd();
    r.expectEnd();
  } catch (const BinaryFormatError& e) {
    fail(source, std::string("malformed checkpoint: ") + e.what());
  }
  return info;
}

CheckpointRunInfo restoreCheckpoint(const Checkpoint& checkpoint, TestRun& test) {
  return restoreCheckpointPayload(checkpoint.payload, checkpoint.source, test);
}

}  // namespace polycrack
