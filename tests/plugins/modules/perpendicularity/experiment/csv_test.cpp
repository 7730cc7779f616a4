// The experiment's JSON writer (the CSV reader it uses is the SDK's: tests/sdk/csv_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include <mint/experiment/json.hpp>

using namespace mint::experiment;

TEST(Json, OrderedKeysNullForNaNAndEscapes) {
  JsonObject o;
  o.number("x", 0.25).number("nan", std::nan("")).text("s", "a\"b\\c\n").object("o", JsonObject().integer("i", -3));
  o.texts("l", {"p", "q"});
  EXPECT_EQ(o.dump(),
            "{\n  \"x\": 0.25,\n  \"nan\": null,\n  \"s\": \"a\\\"b\\\\c\\n\",\n  \"o\": {\n    \"i\": -3\n  },\n"
            "  \"l\": [\"p\", \"q\"]\n}\n");
  EXPECT_EQ(json_number(0.1), "0.1");  // shortest round trip
}
