#pragma once
// Numeric tables as CSV (series.csv, breaks.csv): one header row of column names, then one row
// of numbers per record, comma separated, numbers printed round-trip exact (number_format.hpp),
// '\n' line ends. The table is kept in memory and written whole through writeFileAtomically, so
// the file on disk is always a complete table (the caller chooses how often to write it).
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace polycrack {

class CsvTable {
 public:
  // Column names must be non-empty and contain no comma, quote or line break.
  explicit CsvTable(std::vector<std::string> columns);

  // One record; values.size() must equal the number of columns.
  void addRow(std::span<const double> values);
  void addRow(std::initializer_list<double> values) { addRow(std::span<const double>(values.begin(), values.size())); }
  // Drops the rows from `rowCount` on (e.g. to go back to a checkpoint).
  void truncate(std::size_t rowCount);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t columnCount() const { return columns_.size(); }
  std::size_t rowCount() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  double value(std::size_t row, std::size_t column) const { return values_[row * columns_.size() + column]; }
  // Index of a column by name, or columnCount() when there is none.
  std::size_t columnIndex(std::string_view name) const;

  std::string toText() const;
  void writeAtomically(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row-major, rowCount() x columnCount()
};

// Reads a table written by CsvTable (or any CSV of numbers with one header row). Throws
// std::runtime_error naming the file, the line and the problem.
CsvTable readCsvTable(const std::filesystem::path& path);

}  // namespace polycrack
