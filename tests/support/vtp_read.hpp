#pragma once
// Reading the VTK XML PolyData files that formats/vtk_writer writes (inline binary: base64 of a
// UInt64 byte count and the raw values, the machine's byte order), in tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace polycrack::testing {

// RFC 4648 base64 without line breaks, as the VTK writer encodes inline binary data.
inline std::vector<unsigned char> decodeBase64(const std::string& text) {
  std::vector<unsigned char> bytes;
  std::uint32_t buffer = 0;
  int bits = 0;
  for (char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    if (v < 0) continue;  // padding, white space
    buffer = (buffer << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<unsigned char>((buffer >> bits) & 0xff));
    }
  }
  return bytes;
}

// The values of the binary DataArray named `name` in a .vtp's text (UInt64 byte count, then the
// values); a failure when there is none or its byte count is not its length.
template <class T>
std::vector<T> vtpDataArray(const std::string& vtp, const std::string& name) {
  const std::size_t tag = vtp.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) {
    ADD_FAILURE() << "no array " << name;
    return {};
  }
  const std::size_t begin = vtp.find('>', tag) + 1, end = vtp.find("</DataArray>", begin);
  const std::vector<unsigned char> bytes = decodeBase64(vtp.substr(begin, end - begin));
  std::uint64_t byteCount = 0;
  if (bytes.size() < sizeof byteCount) {
    ADD_FAILURE() << name << ": no byte count";
    return {};
  }
  std::memcpy(&byteCount, bytes.data(), sizeof byteCount);
  EXPECT_EQ(byteCount + sizeof byteCount, bytes.size()) << name;
  std::vector<T> values(byteCount / sizeof(T));
  if (byteCount > 0) std::memcpy(values.data(), bytes.data() + sizeof byteCount, byteCount);
  return values;
}

// The number in the first attribute `name="..."` of a .vtp's text (NumberOfLines, ...).
inline std::size_t vtpAttribute(const std::string& vtp, const std::string& name) {
  const std::size_t at = vtp.find(name + "=\"");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return 0;
  return std::stoul(vtp.substr(at + name.size() + 2));
}

}  // namespace polycrack::testing
