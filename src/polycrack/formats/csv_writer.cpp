#include "polycrack/formats/csv_writer.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "polycrack/core/assert.hpp"
#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/formats/number_format.hpp"

namespace polycrack {
namespace {

bool isPlainName(const std::string& name) {
  return !name.empty() && name.find_first_of(",\"\r\n") == std::string::npos;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

// "nan", "inf", "-inf" as written by appendRoundTrip, otherwise std::from_chars.
bool parseNumber(std::string_view text, double* value) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (text == "nan" || text == "NaN" || text == "-nan") {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (text == "inf" || text == "+inf") {
    *value = std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == "-inf") {
    *value = -std::numeric_limits<double>::infinity();
    return true;
  }
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && !text.empty();
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  POLYCRACK_ASSERT(!columns_.empty(), "a CSV table needs at least one column");
  for (const std::string& name : columns_) {
    POLYCRACK_ASSERT(isPlainName(name), "CSV column names must be non-empty, without comma, quote or newline");
  }
}

void CsvTable::addRow(std::span<const double> values) {
  POLYCRACK_ASSERT(values.size() == columns_.size(), "CSV row length differs from the number of columns");
  values_.insert(values_.end(), values.begin(), values.end());
}

void CsvTable::truncate(std::size_t rowCount) {
  if (rowCount < this->rowCount()) values_.resize(rowCount * columns_.size());
}

std::size_t CsvTable::columnIndex(std::string_view name) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c] == name) return c;
  }
  return columns_.size();
}

std::string CsvTable::toText() const {
  std::string out;
  out.reserve(64 * (rowCount() + 1));
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c > 0) out += ',';
    out += columns_[c];
  }
  out += '\n';
  for (std::size_t r = 0; r < rowCount(); ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (c > 0) out += ',';
      appendRoundTrip(out, value(r, c));
    }
    out += '\n';
  }
  return out;
}

void CsvTable::writeAtomically(const std::filesystem::path& path) const { writeFileAtomically(path, toText()); }

CsvTable readCsvTable(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the file");
  std::string line;
  auto stripCarriageReturn = [](std::string& s) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
  };
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": empty file, expected a header row");
  stripCarriageReturn(line);
  std::vector<std::string> columns;
  for (std::string_view field : splitFields(line)) {
    if (field.empty()) throw std::runtime_error(path.string() + ":1: empty column name");
    columns.emplace_back(field);
  }
  CsvTable table(std::move(columns));
  std::vector<double> row(table.columnCount());
  std::size_t lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    stripCarriageReturn(line);
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = splitFields(line);
    if (fields.size() != table.columnCount()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(lineNumber) + ": " +
                               std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(table.columnCount()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (!parseNumber(fields[c], &row[c])) {
        throw std::runtime_error(path.string() + ":" + std::to_string(lineNumber) + ": column '" +
                                 table.columns()[c] + "': not a number: '" + std::string(fields[c]) + "'");
      }
    }
    table.addRow(row);
  }
  return table;
}

}  // namespace polycrack
