#pragma once
// A run.csv read back for assertions: the header and every row as numbers (an empty cell is
// NaN). Header-only, for tests that check a recorded run column by column.
#include <gtest/gtest.h>

#include <mint/sdk/csv.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace mint::test_support {

struct RunCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  // The index of a column; a missing one is a test failure (and index 0).
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return rows.at(row).at(col(name)); }
};

inline RunCsv read_run_csv(const std::filesystem::path& file) {
  RunCsv t;
  try {
    const sdk::CsvColumns c = sdk::read_csv_columns(file);  // the SDK's reader
    t.header = c.names;
    t.rows.assign(c.rows(), std::vector<double>(c.names.size(), NAN));
    for (std::size_t j = 0; j < c.columns.size(); ++j)
      for (std::size_t i = 0; i < c.rows(); ++i) t.rows[i][j] = c.columns[j][i];
  } catch (const sdk::CsvError& e) {
    ADD_FAILURE() << e.what();
  }
  return t;
}

}  // namespace mint::test_support
