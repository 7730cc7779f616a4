#pragma once
// Reads run.csv: one header row of column names, then numeric rows; an empty field is NaN.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mint::experiment {

// A read error with its place: "run.csv:12:5: expected a number, got 'abc'".
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::vector<std::string> names;             // header, in file order
  std::vector<std::vector<double>> columns;   // columns[i] holds names[i]'s values
  bool dropped_partial_last_row = false;      // a last line cut short (a run stopped mid-write)

  std::size_t rows() const noexcept { return columns.empty() ? 0 : columns.front().size(); }
  // nullptr when absent
  const std::vector<double>* find(std::string_view name) const noexcept;
  // Throws CsvError naming the column and the columns that exist.
  const std::vector<double>& column(std::string_view name) const;
};

CsvTable parse_csv(std::string_view text, const std::string& file_name = "<string>");
CsvTable read_csv(const std::filesystem::path& file);  // throws CsvError (also when unreadable)

}  // namespace mint::experiment
