#pragma once
// Test helpers for files: a fresh temporary directory removed with its content at the end of
// the test, and reading a whole file.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace polycrack::testing {

class TempDir {
 public:
  // prefix_name_pid under the system temp dir, e.g. TempDir("io_csv", "header").
  TempDir(const std::string& prefix, const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("polycrack_" + prefix + "_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace polycrack::testing
