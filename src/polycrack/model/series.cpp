#include "polycrack/model/series.hpp"

#include <stdexcept>

#include "polycrack/core/assert.hpp"
#include "polycrack/core/binary_stream.hpp"

namespace polycrack {

Series::Series(std::vector<Channel> channels) : channels_(std::move(channels)) {
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    POLYCRACK_ASSERT(!channels_[c].name.empty() && channels_[c].name.find_first_of(",\"\r\n") == std::string::npos,
                     "a channel name must be non-empty, without comma, quote or newline");
    for (std::size_t d = 0; d < c; ++d) POLYCRACK_ASSERT(channels_[d].name != channels_[c].name, "channel names must differ");
  }
}

std::size_t Series::channel(std::string_view name) const {
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    if (channels_[c].name == name) return c;
  }
  throw std::out_of_range("the series has no channel '" + std::string(name) + "'");
}

bool Series::hasChannel(std::string_view name) const {
  for (const Channel& c : channels_) {
    if (c.name == name) return true;
  }
  return false;
}

std::vector<double> Series::column(std::string_view name) const {
  const std::size_t c = channel(name);
  std::vector<double> v(rowCount());
  for (std::size_t r = 0; r < v.size(); ++r) v[r] = at(r, c);
  return v;
}

void Series::append(std::span<const double> values) {
  POLYCRACK_ASSERT(values.size() == channels_.size(), "a series row needs one value per channel");
  values_.insert(values_.end(), values.begin(), values.end());
}

void Series::truncate(std::size_t rows) {
  if (rows < rowCount()) values_.resize(rows * channels_.size());
}

void Series::save(BinaryWriter& out) const {
  out.size(channels_.size());
  for (const Channel& c : channels_) out.string(c.name);
  out.array(values_);
}

void Series::load(BinaryReader& in) {
  if (in.u64() != channels_.size()) in.fail("the series has another number of channels than the test's");
  for (const Channel& c : channels_) {
    if (in.string() != c.name) in.fail("the series' channels differ from the test's (expected '" + c.name + "')");
  }
  in.array(&values_);
  if (!channels_.empty() && values_.size() % channels_.size() != 0) in.fail("the series holds a partial row");
}

}  // namespace polycrack
