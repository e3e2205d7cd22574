#include "corpus/json.h"

#include <gtest/gtest.h>

using namespace hdcg::json;

TEST(Json, ParsesAndKeepsLines) {
  Value v = parse_json("{\n  \"a\": 1,\n  \"b\": [true, null, \"x\\u00e9\"]\n}\n");
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v.get("a")->as_number(), 1);
  EXPECT_EQ(v.get("a")->line(), 2);
  EXPECT_EQ(v.get("b")->line(), 3);
  EXPECT_EQ(v.get("b")->items()[2].as_string(), "x\xc3\xa9");
}

TEST(Json, WriterIsDeterministicAndRoundTrips) {
  std::string text = "{\n  \"n\": 0.1,\n  \"list\": [1, 2.5, -3e+20],\n  \"o\": {\n    \"k\": \"v\\n\"\n  }\n}\n";
  Value v = parse_json(text);
  EXPECT_EQ(write_json(v), text);
  EXPECT_EQ(write_json(parse_json(write_json(v))), text);
}

TEST(Json, ErrorsNameTheLine) {
  try {
    parse_json("{\n\"a\": 1,\n\"a\": 2}");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line, 3);
    EXPECT_NE(std::string(e.what()).find("duplicate key"), std::string::npos);
  }
  EXPECT_THROW(parse_json(""), ParseError);
  EXPECT_THROW(parse_json("{\"a\": }"), ParseError);
  EXPECT_THROW(parse_json("[1, 2"), ParseError);
  EXPECT_THROW(parse_json("\"abc"), ParseError);
  EXPECT_THROW(parse_json("01x"), ParseError);
  EXPECT_THROW(parse_json("1e999"), ParseError);
  EXPECT_THROW(parse_json("{} {}"), ParseError);
  EXPECT_THROW(parse_json(std::string(100000, '[')), ParseError);
}

TEST(Json, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(format_number(1), "1");
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(4.69759), "4.69759");
}
