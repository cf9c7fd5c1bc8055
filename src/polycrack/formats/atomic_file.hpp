#pragma once
// Writing a file so that its final path never holds a half-written file (write, then rename). The content goes to a temporary file in the same directory, is flushed and fsync'ed,
// and then renamed over the target; POSIX rename within one file system is atomic, so a reader
// (or a job killed mid-write) sees either the old file or the complete new one.
#include <filesystem>
#include <string_view>

namespace polycrack {

// Writes `content` to `path` atomically. On failure the temporary file is removed and a
// std::runtime_error names the path and the reason ("cannot write 'run/series.csv': No space
// left on device"). The parent directory must exist.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// Streaming variant for large files (VTK frames): append chunks with write(), then commit().
// A writer destroyed without commit() removes its temporary file and leaves the target as it was.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);  // creates the temporary file
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  void write(std::string_view chunk);
  // Flush, fsync, close and rename onto the target; fsync the directory so the rename persists.
  void commit();

  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void fail(const char* what, int error);
  void discard() noexcept;

  std::filesystem::path path_;       // the target
  std::filesystem::path temporary_;  // ".<name>.tmp.<pid>.<n>" next to the target
  int descriptor_ = -1;
  bool temporaryExists_ = false;     // created by us, not yet renamed or removed
  bool committed_ = false;
};

}  // namespace polycrack
