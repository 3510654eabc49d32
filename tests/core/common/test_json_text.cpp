#include "core/common/json_text.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace floorcue {
namespace {

TEST(JsonLineIndex, FindsTheLineOfEveryPointer) {
  const std::string text =
      "{\n"                         // 1
      "  \"a\": 1,\n"               // 2
      "  \"b\": [\n"                // 3
      "    {\"c\": \"x\\\"y\"},\n"  // 4
      "    {\n"                     // 5
      "      \"d/e\": [1,\n"        // 6
      "        2]\n"                // 7
      "    }\n"
      "  ]\n"
      "}\n";
  const JsonLineIndex idx(text);
  EXPECT_EQ(idx.line_of(""), 1);
  EXPECT_EQ(idx.line_of("/a"), 2);
  EXPECT_EQ(idx.line_of("/b"), 3);
  EXPECT_EQ(idx.line_of("/b/0/c"), 4);
  EXPECT_EQ(idx.line_of("/b/1"), 5);
  EXPECT_EQ(idx.line_of("/b/1/d~1e"), 6);
  EXPECT_EQ(idx.line_of("/b/1/d~1e/1"), 7);
  // Absent pointers fall back to their nearest present ancestor.
  EXPECT_EQ(idx.line_of("/b/1/zzz"), 5);
}

TEST(JsonLineIndex, ToleratesMalformedText) {
  const JsonLineIndex idx("{\n \"a\": [1,\n");
  EXPECT_EQ(idx.line_of("/a/0"), 2);
  EXPECT_EQ(JsonLineIndex("").line_of("/x"), 0);
}

TEST(ParseJson, SyntaxErrorsNameLineAndColumn) {
  try {
    (void)parse_json("{\n  \"a\": 1,\n  \"b\" 2\n}", "f.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "f.json");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 7);
  }
}

// Found by fuzz_configs (tests/fuzz/regressions/fuzz_configs/lint-number-overflow-1e400):
// nlohmann reports a number too large for a double as out_of_range, not parse_error, and it
// escaped every reader as an unexpected exception.
TEST(ParseJson, ANumberTooLargeForADoubleIsAnErrorAtItsPlace) {
  try {
    (void)parse_json("{\n  \"a\": [1,\n    -1e400]\n}", "f.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.json:3:5: invalid JSON: number -1e400 is out of range (a double holds at most about 1.8e308)");
  }
}

TEST(ParseJson, RejectsDuplicateKeysAtAnyDepth) {
  EXPECT_THROW((void)parse_json(R"({"a": {"b": 1, "b": 2}})", "f"), Error);
  EXPECT_NO_THROW((void)parse_json(R"({"a": {"b": 1}, "c": {"b": 2}})", "f"));
}

TEST(DumpCanonical, KeepsScalarArraysOnOneLine) {
  nlohmann::ordered_json j;
  j["z"] = 1;
  j["a"] = nlohmann::ordered_json::array({1.5, 2});
  j["p"] = nlohmann::ordered_json::array(
      {nlohmann::ordered_json::array({0, 1}), nlohmann::ordered_json::array({2, 3})});
  j["e"] = nlohmann::ordered_json::object();
  EXPECT_EQ(
      dump_canonical(j),
      "{\n  \"z\": 1,\n  \"a\": [1.5, 2],\n  \"p\": [\n    [0, 1],\n    [2, 3]\n  ],\n  \"e\": {}\n}\n");
}

TEST(RoundTo, RoundsHalfAwayAndNeverGivesNegativeZero) {
  EXPECT_DOUBLE_EQ(round_to(1.2345675, 6), 1.234568);
  EXPECT_EQ(std::signbit(round_to(-0.0000001, 6)), false);
}

TEST(JsonPointer, EscapesTildeAndSlash) {
  EXPECT_EQ(json_pointer_append("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(json_pointer_append("", size_t{3}), "/3");
}

}  // namespace
}  // namespace floorcue
