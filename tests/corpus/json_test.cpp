#include "corpus/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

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
  // Issue 27, item 13: counts are integers in JSON, not "1e+05".
  EXPECT_EQ(format_number(100000), "100000");
  EXPECT_EQ(format_number(989454), "989454");
  EXPECT_EQ(format_number(-3e6), "-3000000");
  EXPECT_EQ(format_number(1e20), "1e+20");
  EXPECT_EQ(format_number(1e-4), "1e-04");
}

// ---------------------------------------------------------------------------
// Lines on top of nlohmann's SAX parser.

TEST(Json, LinesOfValuesAtLineEnds) {
  // Every kind of value last on its line: the lexer reads one character past a
  // number, here the '\n', which must not move the number to the next line.
  std::string text =
      "{\n"                    // 1
      "  \"int\": 12,\n"       // 2
      "  \"last_int\": 7\n"    // 3: a number, then '\n'
      "  ,\n"                  // 4
      "  \"float\": -2.5e3\n"  // 5
      ",\"str\": \"s\"\n"      // 6
      ",\"t\": true\n"         // 7
      ",\"f\": false\n"        // 8
      ",\"n\": null\n"         // 9
      ",\"arr\": [\n"          // 10
      "1,\n"                   // 11
      "2\n"                    // 12
      "]\n"                    // 13
      ",\"obj\": {\n"          // 14
      "\"k\":\n"               // 15: the key here, its value below
      "3\r\n"                  // 16: CRLF
      "},\n"                   // 17
      "\"empty\": [\n"         // 18
      "]\n"                    // 19
      ", \"last\": 9}\n";      // 20
  Value v = parse_json(text);
  EXPECT_EQ(v.line(), 1);
  EXPECT_EQ(v.get("int")->line(), 2);
  EXPECT_EQ(v.get("last_int")->line(), 3);
  EXPECT_EQ(v.get("float")->line(), 5);
  EXPECT_EQ(v.get("float")->as_number(), -2500);
  EXPECT_EQ(v.get("str")->line(), 6);
  EXPECT_EQ(v.get("t")->line(), 7);
  EXPECT_EQ(v.get("f")->line(), 8);
  EXPECT_EQ(v.get("n")->line(), 9);
  EXPECT_EQ(v.get("arr")->line(), 10);
  EXPECT_EQ(v.get("arr")->items()[0].line(), 11);
  EXPECT_EQ(v.get("arr")->items()[1].line(), 12);
  EXPECT_EQ(v.get("obj")->line(), 14);
  EXPECT_EQ(v.get("obj")->get("k")->line(), 16);
  EXPECT_EQ(v.get("empty")->line(), 18);
  EXPECT_EQ(v.get("last")->line(), 20);

  EXPECT_EQ(parse_json("42\n").line(), 1);
  EXPECT_EQ(parse_json("\n\n42").line(), 3);
  EXPECT_EQ(parse_json("\n\n-0.5e-2\n\n").line(), 3);
  Value a = parse_json("[\n1\n,\n2.5\n,\n\"x\"\n,\ntrue\n,\n[]\n,\n{}\n]");
  for (size_t k = 0; k < a.items().size(); ++k) EXPECT_EQ(a.items()[k].line(), 2 + 2 * int(k)) << k;
}

TEST(Json, KeysNameTheirLine) {
  try {
    parse_json("{\n\"a\": 1,\n\"b\": {\n\"a\": 2,\n\"c\": 3\n,\n\"a\": 4}}");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line, 7);
    EXPECT_STREQ(e.what(), "duplicate key \"a\"");
  }
  try {  // the duplicate right after a number at the end of a line
    parse_json("{\"x\": 1\n,\n\"x\"\n: 2}");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line, 3);
    EXPECT_STREQ(e.what(), "duplicate key \"x\"");
  }
  // The same key in different objects is fine.
  EXPECT_NO_THROW(parse_json("[{\"a\": 1}, {\"a\": 2}, {\"b\": {\"a\": 3}}]"));
}

TEST(Json, SyntaxErrorsNameTheLineWithNlohmannsMessage) {
  auto error = [](const std::string& text) {
    try {
      parse_json(text);
    } catch (const ParseError& e) {
      return std::to_string(e.line) + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("[\ntru"),
            "2: syntax error while parsing value - invalid literal; last read: 'tru'");
  EXPECT_EQ(error("[1,\n2\n"),
            "3: syntax error while parsing array - unexpected end of input; expected ']'");
  EXPECT_EQ(error("{\"a\": 1\n\"b\": 2}"),
            "2: syntax error while parsing object - unexpected string literal; expected '}'");
  EXPECT_EQ(error("\n[1] x"),
            "2: syntax error while parsing value - invalid literal; last read: '1] x'; expected "
            "end of input");
  // A raw newline inside a string is reported on the string's line.
  EXPECT_EQ(error("[\n\"abc\n\"]").substr(0, 2), "2:");
  EXPECT_EQ(error("").substr(0, 13), "1: empty file");
  EXPECT_EQ(error(" \n\t\r\n").substr(0, 13), "1: empty file");
  // No nlohmann prefix, and a long token is cut.
  std::string long_token = error("[\"" + std::string(500, 'a') + "\\q\"]");
  EXPECT_EQ(long_token.find("json.exception"), std::string::npos) << long_token;
  EXPECT_EQ(long_token.find("parse error at"), std::string::npos) << long_token;
  EXPECT_LT(long_token.size(), 150u) << long_token;
  EXPECT_NE(long_token.find("last read: '...aaaa"), std::string::npos) << long_token;
}

TEST(Json, Utf8BomIsSkipped) {
  Value v = parse_json("\xEF\xBB\xBF{\n\"a\": [1, 2]\n}\n");
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v.get("a")->line(), 2);
  EXPECT_EQ(v.get("a")->items()[1].as_number(), 2);
  EXPECT_EQ(write_json(v), "{\n  \"a\": [1, 2]\n}\n");     // written without a BOM
  EXPECT_THROW(parse_json("\xEF\xBB{}"), ParseError);      // half a BOM
  EXPECT_THROW(parse_json("{}\xEF\xBB\xBF"), ParseError);  // only at the start
}

TEST(Json, NumbersOutOfDoubleRangeAreRefused) {
  for (const char* bad : {"1e999", "-1e999", "1.8e308", "1e-999", "-2.5e-400"}) {
    try {
      parse_json(std::string("[\n0,\n") + bad + "\n]");
      ADD_FAILURE() << bad;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line, 3) << bad;
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parse_json("1.7976931348623157e308").as_number(), 1.7976931348623157e308);
  EXPECT_GT(parse_json("4.9e-324").as_number(), 0);  // the smallest subnormal
  EXPECT_EQ(parse_json("0e-999").as_number(), 0);
  // Integers beyond 64 bits become doubles.
  EXPECT_EQ(parse_json("18446744073709551615").as_number(), 18446744073709551615.0);
  EXPECT_EQ(parse_json("-9223372036854775808").as_number(), -9223372036854775808.0);
  EXPECT_EQ(parse_json("123456789012345678901234567890").as_number(), 1.2345678901234568e29);
  EXPECT_THROW(parse_json("01"), ParseError);
  EXPECT_THROW(parse_json("1."), ParseError);
  EXPECT_THROW(parse_json("NaN"), ParseError);
  EXPECT_THROW(parse_json("Infinity"), ParseError);
}

TEST(Json, DeepNestingIsAParseErrorNotACrash) {
  try {
    parse_json(std::string(100000, '['));
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line, 1);
    EXPECT_STREQ(e.what(), "JSON nested deeper than 512 levels");
  }
  try {
    parse_json("{\"a\":\n" + std::string(300, '['), 10);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line, 2);
    EXPECT_STREQ(e.what(), "JSON nested deeper than 10 levels");
  }
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"k\":";
  EXPECT_THROW(parse_json(objects), ParseError);
  // nlohmann's parser itself is iterative: 100,000 open arrays within the
  // limit reach the end of the text (no stack overflow).
  try {
    parse_json(std::string(100000, '['), 1000000);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("unexpected end of input"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_json(std::string(512, '[') + std::string(512, ']')));
  EXPECT_THROW(parse_json(std::string(513, '[') + std::string(513, ']')), ParseError);
}

TEST(Json, InvalidUtf8InStringsIsRefused) {
  for (const char* bad : {"\"abc\xff\"", "\"\xc3\"", "\"\xc0\xaf\"", "\"\xed\xa0\x80\"",
                          "{\"k\xfe\": 1}", "\"\\ud800\"", "\"\\udc00\""}) {
    try {
      parse_json(std::string("[\n") + bad + "]");
      ADD_FAILURE() << bad;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line, 2) << bad;
      std::string m = e.what();
      EXPECT_NE(m.find("invalid string"), std::string::npos) << m;
      for (char c : m) EXPECT_NE(static_cast<unsigned char>(c), 0xff) << m;  // shown as \xff
    }
  }
  EXPECT_EQ(parse_json("\"\xc3\xa9\xe2\x98\x83\xf0\x9f\x98\x80\"").as_string(),
            "\xc3\xa9\xe2\x98\x83\xf0\x9f\x98\x80");
  EXPECT_EQ(parse_json("\"\\ud83d\\ude00\"").as_string(), "\xf0\x9f\x98\x80");
}

// ---------------------------------------------------------------------------
// Writing: byte for byte as the files were written.

TEST(Json, WriterFormatIsUnchanged) {
  Value v = Value::object();
  v.set("z", 1e5);
  v.set("a", 1e-4);
  v.set("n", -0.0);
  v.set("big", 123456789.0);
  v.set("third", 1.0 / 3);
  v.set("esc", std::string("q\"b\\s/\b\f\n\r\t\x01 \xc3\xa9"));
  Value scalars = Value::array();
  for (Value x : {Value(1), Value("x"), Value(true), Value()}) scalars.push(x);
  v.set("scalars", scalars);
  Value mixed = Value::array();
  mixed.push(1);
  mixed.push(Value::array());
  Value k2 = Value::object();
  k2.set("k", 2);
  mixed.push(k2);
  v.set("mixed", mixed);
  v.set("empty", Value::object());
  EXPECT_EQ(write_json(v),
            "{\n"
            "  \"z\": 100000,\n"
            "  \"a\": 1e-04,\n"
            "  \"n\": 0,\n"
            "  \"big\": 123456789,\n"
            "  \"third\": 0.3333333333333333,\n"
            "  \"esc\": \"q\\\"b\\\\s/\\u0008\\u000c\\n\\r\\t\\u0001 \xc3\xa9\",\n"
            "  \"scalars\": [1, \"x\", true, null],\n"
            "  \"mixed\": [\n"
            "    1,\n"
            "    [],\n"
            "    {\n"
            "      \"k\": 2\n"
            "    }\n"
            "  ],\n"
            "  \"empty\": {}\n"
            "}\n");
}

TEST(Json, AssetsRoundTripByteForByte) {
  namespace fs = std::filesystem;
  int identical = 0, hand_formatted = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(HDCG_SOURCE_DIR) / "assets")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string written = write_json(parse_json(text));
    // The schemas are written by hand (small objects on one line): the
    // writer's form of them is stable. Everything else was written by write_json.
    if (entry.path().parent_path().filename() == "schemas") {
      EXPECT_EQ(write_json(parse_json(written)), written) << entry.path();
      ++hand_formatted;
    } else {
      EXPECT_EQ(written, text) << entry.path();
      ++identical;
    }
  }
  EXPECT_GE(identical, 80);
  EXPECT_EQ(hand_formatted, 2);
}

TEST(Json, WriterRefusesNonFiniteNumbers) {
  auto message = [](const Value& v) {
    try {
      write_json(v);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Value v = Value::object();
  Value list = Value::array();
  list.push(1);
  list.push(2);
  Value inner = Value::object();
  inner.set("x", std::nan(""));
  list.push(inner);
  v.set("weights", Value::object()).set("list", list);
  std::string m = message(v);
  EXPECT_NE(m.find("\"weights.list[2].x\""), std::string::npos) << m;
  EXPECT_NE(m.find("nan"), std::string::npos) << m;
  Value scalars = Value::array();
  scalars.push(0.5);
  scalars.push(-std::numeric_limits<double>::infinity());
  EXPECT_NE(message(scalars).find("[1]"), std::string::npos) << message(scalars);
  EXPECT_NE(message(Value(std::numeric_limits<double>::infinity())).find("the top-level value"),
            std::string::npos);
}
