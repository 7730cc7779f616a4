#pragma once
// A small CSV reader for calibration data: a header row, then rows of cells. Cells are trimmed of
// blanks and quotes; lines starting with '#' and empty lines are skipped.
#include <stdexcept>
#include <string>
#include <vector>

namespace mint::calibration {

// Bad calibration input: the message names the file and line where it can.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<int> line_numbers;               // the file line of each row (1 = header)

  // The column called `name` (case-sensitive); throws CalibrationError listing the header.
  std::size_t column(const std::string& name) const;
  // The cell as a finite number; throws CalibrationError with file:line and column name.
  double number(std::size_t row, std::size_t col) const;
  // Empty cell or "nan": a missing value.
  bool missing(std::size_t row, std::size_t col) const;
  std::string where(std::size_t row) const;  // "file:line"
};

// Throws CalibrationError (cannot open, no header, a row with the wrong number of cells).
CsvTable read_csv(const std::string& path);
CsvTable parse_csv(const std::string& text, const std::string& file_name);

}  // namespace mint::calibration
