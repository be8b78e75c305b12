// The JSON reader's errors name the file, the line and the field (docs/architecture.md):
// a wrong type or a missing key found after parsing gets its line from the file again,
// and a key written twice is an error before parsing.
#include "lc3sim/json/reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/input_error_text.h"

namespace lc3sim::json {
namespace {

namespace fs = std::filesystem;
using test::ErrorOf;

std::string WriteFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(JsonReaderTest, AWrongTypeNamesItsLineAndField) {
  const std::string file = WriteFile("types.json",
                                     "{\n"
                                     "  \"runs\": [\n"
                                     "    {\"seed\": 1},\n"
                                     "    {\"seed\": \"x\"}\n"
                                     "  ],\n"
                                     "  \"m\": [[1, 2],\n"
                                     "        [3, \"y\"]]\n"
                                     "}\n");
  const Document document = ReadFile(file);
  const Value root(document, file);
  EXPECT_EQ(ErrorOf([&] { root["runs"].Items()[1]["seed"].Integer(); }),
            file + ":4: runs[1].seed: expected an integer, got \"x\"");
  EXPECT_EQ(ErrorOf([&] { root["m"].Items()[1].Items()[1].Number(); }),
            file + ":7: m[1][1]: expected a number, got \"y\"");
  // a missing key: the line of the object that lacks it
  EXPECT_EQ(ErrorOf([&] { root["runs"].Items()[0]["name"]; }), file + ":3: runs[0].name: missing");
  EXPECT_EQ(root["runs"].Items()[0]["seed"].Integer(), 1);
}

TEST(JsonReaderTest, AKeyWrittenTwiceIsAnErrorWithBothLines) {
  const std::string file = WriteFile("twice.json",
                                     "{\"a\": 1,\n"
                                     " \"b\": {\"c\": 2,\n"
                                     "        \"c\": 3}}\n");
  EXPECT_EQ(ErrorOf([&] { ReadFile(file); }),
            file + ":3: b.c: duplicate key (also on line 2): write each key once");
  // the same key in two objects, and keys that look like syntax, are not duplicates
  const std::string fine = WriteFile("fine.json",
                                     "{\"x\": {\"c\": 1}, \"y\": {\"c\": 2},\n"
                                     " \"q\\\"{\": [\"c\", {\"c\": 3}], \"r\": \"}]\"}\n");
  const Document document = ReadFile(fine);
  EXPECT_EQ(Value(document, fine)["y"]["c"].Integer(), 2);
  EXPECT_EQ(ErrorOf([&] { Value(document, fine)["r"].Number(); }),
            fine + ":2: r: expected a number, got \"}]\"");
}

TEST(JsonReaderTest, ADocumentThatIsNotAFileNamesTheFieldAlone) {
  const Document document = Parse("{\"a\": \"x\"}", "<built-in defaults>");
  EXPECT_EQ(ErrorOf([&] { Value(document, "<built-in defaults>")["a"].Number(); }),
            "<built-in defaults>: a: expected a number, got \"x\"");
}

}  // namespace
}  // namespace lc3sim::json
