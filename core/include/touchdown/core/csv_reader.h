#pragma once
/// Whole-file reading of a CSV table with a header line (timeseries.csv in tests, drop-test
/// records), with the error messages of every touchdown input.
#include <cstddef>
#include <string>
#include <vector>

namespace touchdown {

/// Reads a whole CSV file with a header line into column names and numeric rows (for tests and
/// measured drop-test data; not for streaming). Accepts LF or CRLF line ends, a UTF-8 BOM,
/// blanks around fields, a leading '+', and `nan`/`inf`; skips blank lines. Throws InputError
/// naming file, line, column and column name for a malformed or out-of-range number, and file
/// and line for a ragged row, an empty or duplicate header name, or a missing header.
class CsvReader {
 public:
  explicit CsvReader(const std::string& path);

  const std::string& path() const { return path_; }
  /// All header names, in file order (for timeseries.csv the first is `time`).
  const std::vector<std::string>& column_names() const { return names_; }
  /// rows()[r][c]: value of column c in data row r.
  const std::vector<std::vector<double>>& rows() const { return rows_; }

  /// Index of a column; throws InputError naming the file and suggesting a close name.
  size_t ColumnIndex(const std::string& name) const;
  bool HasColumn(const std::string& name) const;
  /// Copy of one column's values over all rows.
  std::vector<double> Column(const std::string& name) const;

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace touchdown
