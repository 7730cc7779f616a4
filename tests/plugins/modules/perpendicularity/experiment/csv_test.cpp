#include <gtest/gtest.h>

#include <cmath>

#include <mint/experiment/csv.hpp>
#include <mint/experiment/json.hpp>

using namespace mint::experiment;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_csv(text, "run.csv");
  } catch (const CsvError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(CsvReader, HeaderNumbersAndEmptyFieldsAsNaN) {
  const auto t = parse_csv("time_s,a,b\n0,1.5,\n0.012,-2e-3,7\r\n\n0.024, 3 ,nan\n");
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

TEST(CsvReader, ErrorsAreLocated) {
  EXPECT_EQ(error_of("t,a\n0,1\n1,x2\n"), "run.csv:3:3: expected a number, got 'x2'");
  EXPECT_EQ(error_of("t,a\n0,1,2\n1,2\n"), "run.csv:2:1: expected 2 fields, got 3");
  EXPECT_EQ(error_of("t,,a\n"), "run.csv:1:3: empty column name in the header");
  EXPECT_EQ(error_of("t,a,a\n"), "run.csv:1:5: duplicate column 'a'");
  EXPECT_EQ(error_of(""), "run.csv: empty file (no header row)");
  const auto t = parse_csv("time_s,a\n0,1\n");
  try {
    t.column("b");
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_STREQ(e.what(), "no column 'b' (columns: time_s, a)");
  }
  EXPECT_THROW(read_csv("/nonexistent/run.csv"), CsvError);
}

TEST(CsvReader, APartialLastLineIsDroppedNotAnError) {
  const auto t = parse_csv("t,a,b\n0,1,2\n1,2");  // writer stopped mid-row
  EXPECT_EQ(t.rows(), 1u);
  EXPECT_TRUE(t.dropped_partial_last_row);
  EXPECT_EQ(error_of("t,a,b\n0,1\n1,2,3\n"), "run.csv:2:1: expected 3 fields, got 2");
}

TEST(Json, OrderedKeysNullForNaNAndEscapes) {
  JsonObject o;
  o.number("x", 0.25).number("nan", std::nan("")).text("s", "a\"b\\c\n").object("o", JsonObject().integer("i", -3));
  o.texts("l", {"p", "q"});
  EXPECT_EQ(o.dump(), "{\n  \"x\": 0.25,\n  \"nan\": null,\n  \"s\": \"a\\\"b\\\\c\\n\",\n  \"o\": {\n    \"i\": -3\n  },\n"
                      "  \"l\": [\"p\", \"q\"]\n}\n");
  EXPECT_EQ(json_number(0.1), "0.1");  // shortest round trip
}
