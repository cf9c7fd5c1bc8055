#pragma once
// One description of a struct's data, many uses (Jolt's StateRecorder): a struct's visit
// function names its fields once, in the order of their bytes,
//   template <class Archive, class Self> void visit(Archive& a, Self& s) {
//     a.array("position", s.position, n);  a.value("time", s.time);  ...
//   }
// and the archive decides what a visit does:
//   SaveArchive     writes the fields (core/binary_stream's little-endian encoding);
//   LoadArchive     reads them back into the struct's existing storage: an array whose count is
//                   already right keeps its buffer, so pointers and views into it stay valid;
//   fingerprint     a SaveArchive whose visit leaves out the constants rebuilt from others
//                   (fingerprinting()) and hashes the rest with FNV-1a (fingerprintOf);
//   compare         two SaveArchives that log which field each byte belongs to; the first byte
//                   where two visits differ names the field, and the entry for an array
//                   (firstDifference).
// Self is the struct or its const (a SaveArchive visits a const object; `if constexpr
// (Archive::kLoading)` marks what only a load does: checks of what was read, derived data).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polycrack/core/binary_stream.hpp"

namespace polycrack {

// Where two visits first differ: the field's name ("bodies[1].velocity") and, for an array, the
// entry (-1: not an array entry, or the arrays' counts differ).
struct FieldDifference {
  std::string field;
  std::int64_t entry = -1;
};

class SaveArchive {
 public:
  static constexpr bool kLoading = false;

  enum class Purpose { Save, Fingerprint };
  explicit SaveArchive(BinaryWriter* out, Purpose purpose = Purpose::Save) : out_(out), purpose_(purpose) {}

  // A scalar: double, Vec2, Vec3, Quaternion, int64, uint32, uint64 (counts), bool or string.
  template <class T>
  void value(std::string_view name, const T& v) {
    const std::size_t begin = out_->bytesWritten();
    write(v);
    log(name, begin, 0);
  }
  // A value the reader already has (a count, a kind fixed by the specimen or the test): written
  // here; LoadArchive reads it and throws `mismatch` when it differs from the loaded object's.
  template <class T>
  void fixed(std::string_view name, const T& v, const std::string& /*mismatch*/) {
    value(name, v);
  }
  // An array of plain items: its count, then the items. `expected`: the count a load requires.
  template <class T>
  void array(std::string_view name, const std::vector<T>& v, std::size_t /*expected*/) {
    array(name, v);
  }
  template <class T>
  void array(std::string_view name, const std::vector<T>& v) {
    const std::size_t begin = out_->bytesWritten();
    out_->array(v);
    log(name, begin, sizeof(T));
  }
  // A list of records: its count, then visitItem(archive, item) for each, the item's fields named
  // "name[k].field". `minimumItemBytes` and `expected` (kAnyCount: none) check a load's count.
  static constexpr std::size_t kAnyCount = static_cast<std::size_t>(-1);
  template <class T, class VisitItem>
  void records(std::string_view name, const std::vector<T>& v, std::size_t /*minimumItemBytes*/,
               std::size_t /*expected*/, const std::string& /*mismatch*/, VisitItem&& visitItem) {
    value(name, static_cast<std::uint64_t>(v.size()));
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::size_t outer = push(name, k);
      visitItem(*this, v[k]);
      prefix_.resize(outer);
    }
  }
  // The fields of one nested struct, named "name.field".
  template <class T, class VisitItem>
  void nested(std::string_view name, const T& item, VisitItem&& visitItem) {
    const std::size_t outer = prefix_.size();
    if (fields_ != nullptr) prefix_.append(name).push_back('.');
    visitItem(*this, item);
    prefix_.resize(outer);
  }
  // Every item of a list whose count both sides know already (one per particle, per body), the
  // item's fields named "name[k].field"; no count is written.
  template <class T, class VisitItem>
  void each(std::string_view name, const std::vector<T>& v, VisitItem&& visitItem) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::size_t outer = push(name, k);
      visitItem(*this, v[k]);
      prefix_.resize(outer);
    }
  }
  // True for the fingerprint: a visit leaves out the constants that are rebuilt from others
  // (1 / m from m), so that the hash covers exactly the data that determines a specimen.
  bool fingerprinting() const { return purpose_ == Purpose::Fingerprint; }

  // For a part that keeps its own encoding (model/series).
  BinaryWriter& writer() { return *out_; }

  // Compare mode: each byte range written, with the field it belongs to.
  struct Field {
    std::string name;
    std::size_t begin = 0, end = 0;  // [begin, end) of the bytes written
    std::size_t itemBytes = 0;       // an array's item size in memory (0: a scalar)
  };
  void logFields(std::vector<Field>* fields) { fields_ = fields; }

 private:
  void write(double v) { out_->f64(v); }
  void write(Vec2 v) { out_->vec2(v); }
  void write(Vec3 v) { out_->vec3(v); }
  void write(const Quaternion& v) { out_->quaternion(v); }
  void write(std::int64_t v) { out_->i64(v); }
  void write(std::uint32_t v) { out_->u32(v); }
  void write(std::uint64_t v) { out_->u64(v); }
  void write(bool v) { out_->boolean(v); }
  void write(const std::string& v) { out_->string(v); }

  // The names are built only in compare mode (a checkpoint of many pairs builds none).
  std::size_t push(std::string_view name, std::size_t k) {
    const std::size_t outer = prefix_.size();
    if (fields_ != nullptr) prefix_.append(name).append("[").append(std::to_string(k)).append("].");
    return outer;
  }
  void log(std::string_view name, std::size_t begin, std::size_t itemBytes) {
    if (fields_ == nullptr) return;
    fields_->push_back({prefix_ + std::string(name), begin, out_->bytesWritten(), itemBytes});
  }

  BinaryWriter* out_;
  Purpose purpose_;
  std::string prefix_;
  std::vector<Field>* fields_ = nullptr;
};

class LoadArchive {
 public:
  static constexpr bool kLoading = true;
  static constexpr std::size_t kAnyCount = SaveArchive::kAnyCount;

  explicit LoadArchive(BinaryReader* in) : in_(in) {}

  template <class T>
  void value(std::string_view /*name*/, T& v) {
    v = read<T>();
  }
  template <class T>
  void fixed(std::string_view /*name*/, const T& v, const std::string& mismatch) {
    if (read<T>() != v) in_->fail(mismatch);
  }
  template <class T>
  void array(std::string_view name, std::vector<T>& v, std::size_t expected) {
    in_->arrayOfSize(&v, expected, std::string(name).c_str());
  }
  template <class T>
  void array(std::string_view /*name*/, std::vector<T>& v) {
    in_->array(&v);
  }
  // v keeps its buffer when it has the count already (resize to the same size).
  template <class T, class VisitItem>
  void records(std::string_view /*name*/, std::vector<T>& v, std::size_t minimumItemBytes, std::size_t expected,
               const std::string& mismatch, VisitItem&& visitItem) {
    const std::size_t n = in_->count(minimumItemBytes);
    if (expected != kAnyCount && n != expected) in_->fail(mismatch);
    v.resize(n);
    for (T& item : v) visitItem(*this, item);
  }
  template <class T, class VisitItem>
  void nested(std::string_view /*name*/, T& item, VisitItem&& visitItem) {
    visitItem(*this, item);
  }
  template <class T, class VisitItem>
  void each(std::string_view /*name*/, std::vector<T>& v, VisitItem&& visitItem) {
    for (T& item : v) visitItem(*this, item);
  }
  bool fingerprinting() const { return false; }

  BinaryReader& reader() { return *in_; }
  [[noreturn]] void fail(const std::string& problem) const { in_->fail(problem); }

 private:
  template <class T>
  T read() {
    if constexpr (std::is_same_v<T, double>) return in_->f64();
    else if constexpr (std::is_same_v<T, Vec2>) return in_->vec2();
    else if constexpr (std::is_same_v<T, Vec3>) return in_->vec3();
    else if constexpr (std::is_same_v<T, Quaternion>) return in_->quaternion();
    else if constexpr (std::is_same_v<T, std::int64_t>) return in_->i64();
    else if constexpr (std::is_same_v<T, std::uint32_t>) return in_->u32();
    else if constexpr (std::is_same_v<T, std::uint64_t>) return in_->u64();
    else if constexpr (std::is_same_v<T, bool>) return in_->boolean();
    else {
      static_assert(std::is_same_v<T, std::string>, "an archive reads double, Vec2, Vec3, Quaternion, int64, uint32, uint64, bool, string");
      return in_->string();
    }
  }

  BinaryReader* in_;
};

// The bytes of one visit of `object` by a SaveArchive, and the fields they belong to.
template <class Visit, class T>
std::string archivedBytes(const T& object, Visit&& visit, SaveArchive::Purpose purpose = SaveArchive::Purpose::Save,
                          std::vector<SaveArchive::Field>* fields = nullptr) {
  std::string bytes;
  BinaryWriter out(&bytes);
  SaveArchive archive(&out, purpose);
  archive.logFields(fields);
  visit(archive, object);
  return bytes;
}

// FNV-1a of the bytes of one fingerprinting visit.
template <class Visit, class T>
std::uint64_t fingerprintOf(const T& object, Visit&& visit) {
  return fnv1a64(archivedBytes(object, visit, SaveArchive::Purpose::Fingerprint));
}

// Compare mode: the first field where the visits of `a` and `b` differ, bit for bit (NaN
// payloads included); nullopt when they are equal.
template <class Visit, class T>
std::optional<FieldDifference> firstDifference(const T& a, const T& b, Visit&& visit) {
  std::vector<SaveArchive::Field> fieldsA, fieldsB;
  const std::string bytesA = archivedBytes(a, visit, SaveArchive::Purpose::Save, &fieldsA);
  const std::string bytesB = archivedBytes(b, visit, SaveArchive::Purpose::Save, &fieldsB);
  std::size_t at = 0;
  while (at < bytesA.size() && at < bytesB.size() && bytesA[at] == bytesB[at]) ++at;
  if (at == bytesA.size() && at == bytesB.size()) return std::nullopt;
  // The field of a that holds byte `at` (the last one when b is longer).
  const SaveArchive::Field* field = nullptr;
  for (const SaveArchive::Field& f : fieldsA) {
    if (f.begin <= at && at < f.end) {
      field = &f;
      break;
    }
  }
  if (field == nullptr) {
    if (fieldsB.empty()) return FieldDifference{"(end)", -1};
    for (const SaveArchive::Field& f : fieldsB) {
      if (f.begin <= at && at < f.end) field = &f;
    }
    if (field == nullptr) return FieldDifference{"(end)", -1};
  }
  FieldDifference d{field->name, -1};
  const std::size_t countBytes = 8;  // an array's count (BinaryWriter::array)
  if (field->itemBytes > 0 && at >= field->begin + countBytes) {
    // Vec2 is stored as its 16 bytes, every other item as its own size.
    d.entry = static_cast<std::int64_t>((at - field->begin - countBytes) / field->itemBytes);
  }
  return d;
}

}  // namespace polycrack
