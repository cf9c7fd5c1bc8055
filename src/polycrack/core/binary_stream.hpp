#pragma once
// Little-endian binary encoding of plain values into a byte string, and its checked reader
// (no files here: checkpoint/checkpoint puts the bytes into a file). Doubles are stored as their 64 raw
// bits, so a value read back is bit-identical to the one written (NaN payloads included).
//
// The reader never trusts the bytes: every read checks the remaining length, and a count read
// from the bytes is checked against what is left (count * smallest item size) before anything
// is allocated. A violation throws BinaryFormatError; it never crashes.
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "polycrack/core/quaternion.hpp"
#include "polycrack/core/vec2.hpp"
#include "polycrack/core/vec3.hpp"

namespace polycrack {

class BinaryFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Four-character tag of a section, e.g. sectionTag("SYST").
constexpr std::uint32_t sectionTag(const char (&name)[5]) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(name[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[3])) << 24;
}

namespace detail {
template <class T>
inline constexpr bool kBulkCopyable =
    std::endian::native == std::endian::little && std::is_trivially_copyable_v<T> &&
    (std::is_same_v<T, double> || std::is_same_v<T, Vec2> || std::is_same_v<T, std::uint8_t> ||
     std::is_same_v<T, std::uint32_t> || std::is_same_v<T, std::int64_t>);
}  // namespace detail

class BinaryWriter {
 public:
  explicit BinaryWriter(std::string* out) : out_(out) {}

  void u8(std::uint8_t v) { out_->push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { little(v, 4); }
  void u64(std::uint64_t v) { little(v, 8); }
  void i64(std::int64_t v) { little(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) { little(std::bit_cast<std::uint64_t>(v), 8); }
  void vec2(Vec2 v) { f64(v.x); f64(v.y); }
  void vec3(Vec3 v) { f64(v.x); f64(v.y); f64(v.z); }
  void quaternion(const Quaternion& q) { f64(q.w); f64(q.x); f64(q.y); f64(q.z); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void size(std::size_t v) { u64(static_cast<std::uint64_t>(v)); }
  void string(std::string_view s) {
    size(s.size());
    out_->append(s);
  }

  // A vector of doubles, Vec2, Vec3, Quaternion, uint8, uint32 or int64: the count, then the items.
  template <class T>
  void array(const std::vector<T>& v) {
    size(v.size());
    if constexpr (detail::kBulkCopyable<T>) {
      if (!v.empty()) out_->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const T& x : v) item(x);
    }
  }

  // A section: tag, byte length (patched by endSection), content.
  std::size_t beginSection(std::uint32_t tag) {
    u32(tag);
    const std::size_t at = out_->size();
    u64(0);
    return at;
  }
  void endSection(std::size_t at) {
    const std::uint64_t length = out_->size() - at - 8;
    for (int b = 0; b < 8; ++b) (*out_)[at + static_cast<std::size_t>(b)] = static_cast<char>((length >> (8 * b)) & 0xff);
  }

  std::size_t bytesWritten() const { return out_->size(); }

 private:
  void little(std::uint64_t v, int bytes) {
    char b[8];
    for (int k = 0; k < bytes; ++k) b[k] = static_cast<char>((v >> (8 * k)) & 0xff);
    out_->append(b, static_cast<std::size_t>(bytes));
  }
  void item(double v) { f64(v); }
  void item(Vec2 v) { vec2(v); }
  void item(Vec3 v) { vec3(v); }
  void item(const Quaternion& v) { quaternion(v); }
  void item(std::uint8_t v) { u8(v); }
  void item(std::uint32_t v) { u32(v); }
  void item(std::int64_t v) { i64(v); }

  std::string* out_;
};

class BinaryReader {
 public:
  // `what` names the bytes in error messages ("checkpoint payload").
  explicit BinaryReader(std::string_view bytes, std::string what = "data") : bytes_(bytes), what_(std::move(what)) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(little(1)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little(4)); }
  std::uint64_t u64() { return little(8); }
  std::int64_t i64() { return static_cast<std::int64_t>(little(8)); }
  double f64() { return std::bit_cast<double>(little(8)); }
  Vec2 vec2() {
    const double x = f64();
    return {x, f64()};
  }
  Vec3 vec3() {
    const double x = f64();
    const double y = f64();
    return {x, y, f64()};
  }
  Quaternion quaternion() {
    const double w = f64();
    const double x = f64();
    const double y = f64();
    return {w, x, y, f64()};
  }
  bool boolean() {
    const std::uint8_t v = u8();
    if (v > 1) fail("a flag is neither 0 nor 1");
    return v == 1;
  }
  // A count of items of at least `minimumItemBytes` each, checked against the remaining bytes.
  std::size_t count(std::size_t minimumItemBytes) {
    const std::uint64_t n = u64();
    if (minimumItemBytes > 0 && n > remaining() / minimumItemBytes) fail("a count exceeds the remaining bytes");
    if (minimumItemBytes == 0 && n > (1u << 20)) fail("a count is implausibly large");
    return static_cast<std::size_t>(n);
  }
  std::string string() {
    const std::size_t n = count(1);
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  // A vector written by BinaryWriter::array, read into v's own storage: a vector that already
  // has the count keeps its buffer (pointers into it stay valid), another is resized.
  template <class T>
  void array(std::vector<T>* v) {
    items(v, count(itemBytes<T>()));
  }
  // Like array(), but the count must be `expected` (a per-particle or per-bond array); checked
  // before anything is read, so a refused array leaves v as it was. A System's arrays have their
  // count already: a restore writes into them in place, and a view of them (the Python module's
  // numpy arrays) shows the restored state.
  template <class T>
  void arrayOfSize(std::vector<T>* v, std::size_t expected, const char* name) {
    const std::size_t n = count(itemBytes<T>());
    if (n != expected) {
      fail(std::string(name) + " has " + std::to_string(n) + " entries, expected " + std::to_string(expected));
    }
    items(v, n);
  }

  // Enters a section with the given tag; returns a reader over its content and skips it here.
  BinaryReader section(std::uint32_t tag, const char* name) {
    if (u32() != tag) fail(std::string("section ") + name + " missing");
    const std::uint64_t length = u64();
    if (length > remaining()) fail(std::string("section ") + name + " is cut short");
    BinaryReader inner(bytes_.substr(at_, static_cast<std::size_t>(length)), what_ + " section " + name);
    at_ += static_cast<std::size_t>(length);
    return inner;
  }
  // Every byte read (a section that is longer than its content is malformed).
  void expectEnd() const {
    if (remaining() != 0) fail(std::to_string(remaining()) + " unexpected trailing bytes");
  }

  std::size_t remaining() const { return bytes_.size() - at_; }
  [[noreturn]] void fail(const std::string& problem) const { throw BinaryFormatError(what_ + ": " + problem); }

 private:
  std::uint64_t little(int bytes) {
    if (remaining() < static_cast<std::size_t>(bytes)) fail("ends early");
    std::uint64_t v = 0;
    for (int k = 0; k < bytes; ++k) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + static_cast<std::size_t>(k)])) << (8 * k);
    at_ += static_cast<std::size_t>(bytes);
    return v;
  }
  template <class T>
  static constexpr std::size_t itemBytes() {
    if constexpr (std::is_same_v<T, Vec2>) return 16;
    else if constexpr (std::is_same_v<T, Vec3>) return 24;
    else if constexpr (std::is_same_v<T, Quaternion>) return 32;
    else return sizeof(T);
  }
  // n items (their count checked against the remaining bytes) into v, resized to n.
  template <class T>
  void items(std::vector<T>* v, std::size_t n) {
    v->resize(n);  // keeps the buffer when the size is n already
    if constexpr (detail::kBulkCopyable<T>) {
      if (n > 0) std::memcpy(v->data(), bytes_.data() + at_, n * sizeof(T));  // data() may be null when empty
      at_ += n * sizeof(T);
    } else {
      for (T& x : *v) x = item<T>();
    }
  }
  template <class T>
  T item() {
    if constexpr (std::is_same_v<T, double>) return f64();
    else if constexpr (std::is_same_v<T, Vec2>) return vec2();
    else if constexpr (std::is_same_v<T, Vec3>) return vec3();
    else if constexpr (std::is_same_v<T, Quaternion>) return quaternion();
    else if constexpr (std::is_same_v<T, std::uint8_t>) return u8();
    else if constexpr (std::is_same_v<T, std::uint32_t>) return u32();
    else return i64();
  }

  std::string_view bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

// FNV-1a, 64 bits (Fowler, Noll, Vo): h = (h ^ byte) * 1099511628211, from 14695981039346656037.
// Detects any single flipped bit or byte and almost every other corruption; not cryptographic.
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 14695981039346656037ull) {
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

}  // namespace polycrack
