#pragma once
// A ParaView collection (.pvd): the list of frames over time, so that ParaView opens a whole run
// as one time series. The file is rewritten atomically after every added frame.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace polycrack {

struct PvdEntry {
  double time_s = 0.0;  // [s]
  std::string file;     // relative to the directory of the .pvd file, e.g. "vtk/particles_000012.vtp"
  int part = 0;         // ParaView block within one time step (e.g. 0 particles, 1 bars)
};

// Writes the whole collection atomically.
void writePvdFile(const std::filesystem::path& pvdFile, std::span<const PvdEntry> entries);

class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path pvdFile) : path_(std::move(pvdFile)) {}

  // Appends a frame and rewrites the .pvd file.
  void add(double time_s, std::string relativeFile, int part = 0);
  // Replaces all entries (e.g. after a resume) and rewrites the file.
  void reset(std::vector<PvdEntry> entries);

  const std::vector<PvdEntry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

}  // namespace polycrack
