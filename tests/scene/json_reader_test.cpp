// The JSON error machinery: positions, typo suggestions, and the one-line messages.
#include "scene/json_reader.h"

#include <gtest/gtest.h>

namespace rtr::scene::json {
namespace {

TEST(JsonReader, LineColumnOfByteOffsets) {
  const std::string text = "ab\ncd\n\nx";
  auto at = [&](size_t offset) {
    LineColumn lc = lineColumnAt(text, offset);
    return std::to_string(lc.line) + ":" + std::to_string(lc.column);
  };
  EXPECT_EQ(at(0), "1:1");  // 'a'
  EXPECT_EQ(at(2), "1:3");  // the newline ending line 1 belongs to line 1
  EXPECT_EQ(at(3), "2:1");  // 'c'
  EXPECT_EQ(at(6), "3:1");  // the empty line
  EXPECT_EQ(at(7), "4:1");  // 'x'
  EXPECT_EQ(at(99), "4:2"); // past the end: just after the last character
}

TEST(JsonReader, EditDistance) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("matrial", "material"), 1u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("same", "same"), 0u);
  EXPECT_EQ(editDistance("nmae", "name"), 1u); // a swap of neighbours is one edit
}

TEST(JsonReader, NearestSuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> keys = {"name", "mesh", "material", "transform", "instances"};
  EXPECT_EQ(nearest("matrial", keys), "material");
  EXPECT_EQ(nearest("Mesh", keys), "mesh");
  EXPECT_EQ(nearest("instance", keys), "instances");
  EXPECT_EQ(nearest("trans", keys), "transform"); // a truncated name
  EXPECT_EQ(nearest("colour", keys), "");         // nothing close: no suggestion
}

TEST(JsonReader, SyntaxErrorsCarryLineAndColumn) {
  // The bad token 'tru' ends at the newline (offset 22): reported on line 3 just after it, not as column 0 of
  // line 4 (nlohmann's own count).
  auto r = parse("{\n  \"a\": 1,\n  \"b\": tru\n}", "f.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("f.json:3:11: syntax error while parsing value - invalid literal", 0), 0u)
      << r.error().message;
  auto eof = parse("{\"a\": [1, 2", "f.json");
  ASSERT_FALSE(eof.ok());
  EXPECT_EQ(eof.error().message.rfind("f.json:1:12: ", 0), 0u) << eof.error().message;
  EXPECT_NE(eof.error().message.find("unexpected end of input"), std::string::npos);
}

TEST(JsonReader, NumberOverflowIsASyntaxError) {
  auto r = parse("[1,\n 1e400]", "f.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("f.json:2:", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find("number overflow parsing '1e400'"), std::string::npos)
      << r.error().message;
}

TEST(JsonReader, CommentsAreAllowed) {
  auto r = parse("// a scene\n{ /* inline */ \"a\": 1 }", "f.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ((*r)["a"], 1);
}

TEST(JsonReader, FirstErrorWins) {
  Document doc("f.json");
  EXPECT_FALSE(doc.fail("$.a", "first"));
  EXPECT_FALSE(doc.fail("$.b", "second"));
  EXPECT_EQ(doc.error().message, "f.json: $.a: first");
}

TEST(JsonReader, TypedReadsAndRanges) {
  Document doc("f.json");
  Json j = Json::parse(R"({"n": 2.5, "i": 3.0, "s": "x", "v": [1, 2], "weird key": 1})");
  ObjectReader o = *ObjectReader::open(Value(doc, j, "$"), {"n", "i", "s", "v", "weird key"});
  float f = 0;
  int i = 0;
  EXPECT_TRUE(o.opt("n", f, positive()));
  EXPECT_EQ(f, 2.5f);
  EXPECT_TRUE(o.opt("i", i)); // 3.0 is an integer value
  EXPECT_EQ(i, 3);
  EXPECT_FALSE(o.opt("n", i));
  EXPECT_EQ(doc.error().message, "f.json: $.n: expected an integer, got 2.5");

  Document d2("f.json");
  ObjectReader o2 = *ObjectReader::open(Value(d2, j, "$"), {"n", "i", "s", "v", "weird key"});
  float v3[3];
  EXPECT_FALSE(o2.optFloats("v", v3, 3));
  EXPECT_EQ(d2.error().message, "f.json: $.v: expected an array of 3 numbers, got an array of 2");

  Document d3("f.json");
  ObjectReader o3 = *ObjectReader::open(Value(d3, j, "$"), {"n", "i", "s", "v", "weird key"});
  EXPECT_FALSE(o3.opt("n", f, closed(0, 1)));
  EXPECT_EQ(d3.error().message, "f.json: $.n: must be in [0, 1] (got 2.5)");

  Document d4("f.json");
  ObjectReader o4 = *ObjectReader::open(Value(d4, j, "$"), {"n", "i", "s", "v", "weird key"});
  EXPECT_FALSE(o4.opt("weird key", f, open(5, 10)));
  EXPECT_EQ(d4.error().message, "f.json: $[\"weird key\"]: must be in (5, 10) (got 1)");
}

TEST(JsonReader, UnknownKeyNamesTheObjectAndTheNearestKey) {
  Document doc("f.json");
  Json j = Json::parse(R"({"nmae": 1})");
  EXPECT_FALSE(ObjectReader::open(Value(doc, j, "$.objects[3]"), {"name", "mesh"}).has_value());
  EXPECT_EQ(doc.error().message, "f.json: $.objects[3]: unknown key 'nmae' (did you mean 'name'?)");

  Document d2("f.json");
  Json far = Json::parse(R"({"zzz": 1})");
  EXPECT_FALSE(ObjectReader::open(Value(d2, far, "$"), {"name", "mesh"}).has_value());
  EXPECT_EQ(d2.error().message, "f.json: $: unknown key 'zzz' (valid: name, mesh)");
}

} // namespace
} // namespace rtr::scene::json
