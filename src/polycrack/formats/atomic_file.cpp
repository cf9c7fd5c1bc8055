#include "polycrack/formats/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace polycrack {
namespace {

// A name that no other writer in this process (counter) or another process (pid) uses.
std::filesystem::path temporaryPathFor(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  const std::string name = std::string(".") + target.filename().string() + ".tmp." + std::to_string(::getpid()) +
                           "." + std::to_string(counter.fetch_add(1));
  return target.parent_path() / name;
}

// Best effort: make the rename itself durable. Failure here does not undo the write.
void syncDirectory(const std::filesystem::path& directory) {
  const std::filesystem::path dir = directory.empty() ? std::filesystem::path(".") : directory;
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path)
    : path_(std::move(path)), temporary_(temporaryPathFor(path_)) {
  if (path_.filename().empty()) throw std::runtime_error("cannot write '" + path_.string() + "': not a file name");
  descriptor_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (descriptor_ < 0) fail("cannot create a temporary file", errno);
  temporaryExists_ = true;
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) discard();
}

void AtomicFileWriter::write(std::string_view chunk) {
  if (descriptor_ < 0) throw std::runtime_error("cannot write '" + path_.string() + "': writer is closed");
  const char* data = chunk.data();
  std::size_t left = chunk.size();
  while (left > 0) {
    const ssize_t written = ::write(descriptor_, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

void AtomicFileWriter::commit() {
  if (descriptor_ < 0) throw std::runtime_error("cannot write '" + path_.string() + "': writer is closed");
  if (::fsync(descriptor_) != 0) fail("fsync failed", errno);
  const int fd = descriptor_;
  descriptor_ = -1;
  if (::close(fd) != 0) fail("close failed", errno);
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail("rename failed", errno);
  committed_ = true;
  temporaryExists_ = false;
  syncDirectory(path_.parent_path());
}

void AtomicFileWriter::fail(const char* what, int error) {
  discard();
  throw std::runtime_error("cannot write '" + path_.string() + "': " + what + ": " + std::strerror(error));
}

void AtomicFileWriter::discard() noexcept {
  if (descriptor_ >= 0) {
    ::close(descriptor_);
    descriptor_ = -1;
  }
  if (temporaryExists_) ::unlink(temporary_.c_str());
  temporaryExists_ = false;
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFileWriter writer(path);
  writer.write(content);
  writer.commit();
}

}  // namespace polycrack
