#pragma once
// The measurements of a test as named channels (docs/architecture.md section 5): each channel is
// a column with a name that carries its unit ("load_N", "strain_long"), one row per output
// interval. series.csv, the checkpoint, the summary and the pictures read channels by name, so a
// test adds channels without touching the writers. Plain row-major storage; appending a row
// reuses the capacity.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace polycrack {

class BinaryWriter;
class BinaryReader;

struct Channel {
  std::string name;     // column name with its unit suffix, e.g. "load_N"; no comma, quote or newline
  std::string meaning;  // one line: what is measured, its sign and unit
};

class Series {
 public:
  Series() = default;
  explicit Series(std::vector<Channel> channels);

  const std::vector<Channel>& channels() const { return channels_; }
  std::size_t channelCount() const { return channels_.size(); }
  std::size_t rowCount() const { return channels_.empty() ? 0 : values_.size() / channels_.size(); }
  bool empty() const { return values_.empty(); }

  // Index of a channel; throws std::out_of_range naming the channel when the series has none.
  std::size_t channel(std::string_view name) const;
  bool hasChannel(std::string_view name) const;

  double at(std::size_t row, std::size_t channel) const { return values_[row * channels_.size() + channel]; }
  double at(std::size_t row, std::string_view name) const { return at(row, channel(name)); }
  // The last row's value of a channel (the series must not be empty).
  double last(std::string_view name) const { return at(rowCount() - 1, name); }
  std::span<const double> row(std::size_t r) const {
    return {values_.data() + r * channels_.size(), channels_.size()};
  }
  std::vector<double> column(std::string_view name) const;

  // One row, in the order of the channels.
  void append(std::span<const double> values);
  void truncate(std::size_t rowCount);

  // Checkpoints: the channel names and every row; load() expects a series with the same
  // channels (a test built from the same parameters) and throws BinaryFormatError otherwise.
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

 private:
  std::vector<Channel> channels_;
  std::vector<double> values_;  // row-major, rowCount() x channelCount()
};

}  // namespace polycrack
