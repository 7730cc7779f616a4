#pragma once
// The one CSV reader of mint: recorded runs (run.csv), replayed sensor sources, calibration data.
//
// The format: one header row of column names, then rows with as many comma-separated fields.
// Fields are trimmed of blanks, '\r' and enclosing double quotes (no quoted commas). Empty lines
// and lines whose first non-blank character is '#' are skipped. An empty field or "nan" is a
// missing value.
//
// Every error names its place, "file:line:column: column 'name': problem", e.g.
//   runs/p/run.csv:12:31: column 'perp.S1.raw_mm': expected a number, got 'abc'
// Reading happens off the cycle (at configuration or in offline tools): it allocates and throws.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mint::sdk {

// A read error with its place; line and column are 1-based, 0 when they do not apply.
class CsvError : public std::runtime_error {
 public:
  CsvError(std::string file, int line, int column, std::string problem);
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_, problem_;
  int line_, column_;
};

// A table of text cells, each with its place in the file (calibration data, replay files).
struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<int> header_columns;             // 1-based column of each name in the header line
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<int> line_numbers;               // the file line of each row
  std::vector<std::vector<int>> cell_columns;  // the 1-based column where each cell starts

  std::size_t row_count() const noexcept { return rows.size(); }
  // The index of column `name` (case-sensitive), or header.size() when there is none.
  std::size_t find(std::string_view name) const noexcept;
  // The index of column `name`; throws CsvError listing the header.
  std::size_t column(std::string_view name) const;
  // Empty cell or "nan" (any case): a missing value.
  bool missing(std::size_t row, std::size_t col) const;
  // The cell as a finite number; throws CsvError located at the cell, naming its column.
  double number(std::size_t row, std::size_t col) const;
  // A finite number, or NaN when the cell is missing; throws CsvError for anything else.
  double number_or_nan(std::size_t row, std::size_t col) const;
  std::string where(std::size_t row) const;                   // "file:line"
  std::string where(std::size_t row, std::size_t col) const;  // "file:line:column"
  // Throws CsvError located at the cell: "file:line:column: column 'name': problem".
  [[noreturn]] void fail(std::size_t row, std::size_t col, const std::string& problem) const;
};

// Throws CsvError: cannot open, no header, an empty or duplicate column name, a row with another
// number of fields than the header.
CsvTable parse_csv(std::string_view text, const std::string& file_name = "<string>");
CsvTable read_csv(const std::filesystem::path& file);

// A table of numbers by column (recorded runs). A missing value is NaN; "inf" is infinity.
struct CsvColumns {
  std::string file;
  std::vector<std::string> names;            // header, in file order
  std::vector<std::vector<double>> columns;  // columns[i] holds names[i]'s values
  bool dropped_partial_last_row = false;     // a last line cut short (a run stopped mid-write)

  std::size_t rows() const noexcept { return columns.empty() ? 0 : columns.front().size(); }
  // nullptr when absent
  const std::vector<double>* find(std::string_view name) const noexcept;
  // Throws CsvError naming the column and the columns that exist.
  const std::vector<double>& column(std::string_view name) const;
};

// As parse_csv, every field a number; a last line without its '\n' and with fewer fields than
// the header is dropped (dropped_partial_last_row), not an error.
CsvColumns parse_csv_columns(std::string_view text, const std::string& file_name = "<string>");
CsvColumns read_csv_columns(const std::filesystem::path& file);

}  // namespace mint::sdk
