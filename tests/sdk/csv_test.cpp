// The SDK's one CSV reader (mint/sdk/csv.hpp): numeric columns for recorded runs, text cells for
// calibration data and replay files, and the located errors of both.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include <mint/sdk/csv.hpp>

using mint::sdk::CsvError;
using mint::sdk::parse_csv;
using mint::sdk::parse_csv_columns;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CsvError& e) {
    return e.what();
  }
  return "no error";
}
std::string columns_error(const std::string& text) {
  return error_of([&] { parse_csv_columns(text, "run.csv"); });
}
}  // namespace

TEST(CsvColumns, HeaderNumbersAndEmptyFieldsAsNaN) {
  const auto t = parse_csv_columns("time_s,a,b\n0,1.5,\n0.012,-2e-3,7\r\n\n0.024, 3 ,nan\n");
  ASSERT_EQ(t.names, (std::vector<std::string>{"time_s", "a", "b"}));
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("a")[1], -0.002);
  EXPECT_TRUE(std::isnan(t.column("b")[0]));
  EXPECT_DOUBLE_EQ(t.column("b")[1], 7.0);
  EXPECT_DOUBLE_EQ(t.column("a")[2], 3.0);
  EXPECT_TRUE(std::isnan(t.column("b")[2]));
  EXPECT_EQ(t.find("c"), nullptr);
  EXPECT_FALSE(t.dropped_partial_last_row);
}

TEST(CsvColumns, ErrorsAreLocated) {
  EXPECT_EQ(columns_error("t,a\n0,1\n1,x2\n"), "run.csv:3:3: column 'a': expected a number, got 'x2'");
  EXPECT_EQ(columns_error("t,a\n0,1\n1, 1e999\n"), "run.csv:3:4: column 'a': number out of range: '1e999'");
  EXPECT_EQ(columns_error("t,a\n0,1,2\n1,2\n"), "run.csv:2:1: expected 2 fields (as the header), got 3");
  EXPECT_EQ(columns_error("t,,a\n"), "run.csv:1:3: empty column name in the header");
  EXPECT_EQ(columns_error("t,a,a\n"), "run.csv:1:5: duplicate column 'a'");
  EXPECT_EQ(columns_error(""), "run.csv: empty file (no header row)");
  const auto t = parse_csv_columns("time_s,a\n0,1\n", "run.csv");
  EXPECT_EQ(error_of([&] { t.column("b"); }), "run.csv:1: no column 'b' (columns: time_s, a)");
  EXPECT_THROW(mint::sdk::read_csv_columns("/nonexistent/run.csv"), CsvError);
  EXPECT_EQ(error_of([] { mint::sdk::read_csv_columns("/nonexistent/run.csv"); }),
            "/nonexistent/run.csv: cannot open for reading");
}

TEST(CsvColumns, APartialLastLineIsDroppedNotAnError) {
  const auto t = parse_csv_columns("t,a,b\n0,1,2\n1,2");  // writer stopped mid-row
  EXPECT_EQ(t.rows(), 1u);
  EXPECT_TRUE(t.dropped_partial_last_row);
  EXPECT_EQ(columns_error("t,a,b\n0,1\n1,2,3\n"), "run.csv:2:1: expected 3 fields (as the header), got 2");
}

TEST(CsvTable, CellsAreTrimmedCommentsSkippedAndPlacesKept) {
  const auto t =
      parse_csv("# gauge blocks\nsensor, \"reference_mm\",reading_mm\n\nS1,60,60.1\n  S2 ,70,\nS1,80,NaN\n", "g.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"sensor", "reference_mm", "reading_mm"}));
  ASSERT_EQ(t.row_count(), 3u);
  EXPECT_EQ(t.line_numbers, (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(t.rows[1][0], "S2");
  EXPECT_EQ(t.where(1, 0), "g.csv:5:3");
  EXPECT_EQ(t.where(2), "g.csv:6");
  EXPECT_EQ(t.column("reading_mm"), 2u);
  EXPECT_EQ(t.find("x"), 3u);
  EXPECT_DOUBLE_EQ(t.number(0, 2), 60.1);
  EXPECT_TRUE(t.missing(1, 2));
  EXPECT_TRUE(t.missing(2, 2));
  EXPECT_TRUE(std::isnan(t.number_or_nan(1, 2)));
  EXPECT_DOUBLE_EQ(t.number_or_nan(0, 1), 60.0);
}

TEST(CsvTable, ErrorsNameFileLineColumnAndColumnName) {
  const auto t = parse_csv("sensor,reference_mm,reading_mm\nS1,60,6o.1\nS1,70,\n", "g.csv");
  EXPECT_EQ(error_of([&] { t.number(0, 2); }), "g.csv:2:7: column 'reading_mm': expected a finite number, got '6o.1'");
  EXPECT_EQ(error_of([&] { t.number(1, 2); }), "g.csv:3:7: column 'reading_mm': expected a finite number, got ''");
  EXPECT_EQ(error_of([&] { t.number_or_nan(0, 2); }),
            "g.csv:2:7: column 'reading_mm': expected a finite number, got '6o.1'");
  EXPECT_EQ(error_of([&] { t.column("distance"); }),
            "g.csv:1: no column 'distance' (columns: sensor, reference_mm, reading_mm)");
  EXPECT_EQ(error_of([] { parse_csv("a,b\n1,2,3\n", "x.csv"); }),
            "x.csv:2:1: expected 2 fields (as the header), got 3");
  EXPECT_EQ(error_of([] { parse_csv("# only a comment\n", "x.csv"); }), "x.csv: empty file (no header row)");
  try {
    t.fail(0, 1, "must increase");
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.file(), "g.csv");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 4);
    EXPECT_EQ(e.problem(), "column 'reference_mm': must increase");
  }
}
