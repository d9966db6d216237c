#include <gtest/gtest.h>

#include "core/error.h"
#include "core/json_io.h"
#include "core/sha256.h"
#include "testing/scratch.h"

namespace gs {
namespace {

using testing::error_of;

TEST(ParseJson, SyntaxErrorNamesLineAndColumn) {
  std::string msg = error_of([] { parse_json("{\n  \"a\": 1,\n  \"b\": ]\n}", "x.json"); });
  EXPECT_EQ(msg.rfind("x.json: line 3, column 8: ", 0), 0u) << msg;
}

TEST(ParseJson, RejectsTrailingGarbageAndDuplicateKeys) {
  EXPECT_NE(error_of([] { parse_json("{\"a\": 1} x", "t.json"); }).find("t.json: line 1"), std::string::npos);
  EXPECT_EQ(error_of([] { parse_json("{\"a\": {\"b\": 1, \"b\": 2}}", "d.json"); }),
            "d.json: duplicate key \"b\"");
  // The same key in two different objects is fine.
  EXPECT_NO_THROW(parse_json("{\"a\": {\"b\": 1}, \"c\": {\"b\": 2}}", "ok.json"));
}

TEST(JsonView, ErrorsCarryAJsonPointer) {
  Json j = parse_json(R"({"resolution": -1, "list": [1, "x"], "a/b": {"c": true}})", "map.json");
  JsonView root(j, "map.json");
  EXPECT_EQ(error_of([&] { root["resolution"].positive(); }), "map.json: /resolution: must be > 0");
  EXPECT_EQ(error_of([&] { root["list"][1].number(); }), "map.json: /list/1: must be a number");
  EXPECT_EQ(error_of([&] { root["a/b"]["c"].string(); }), "map.json: /a~1b/c: must be a string");
  EXPECT_EQ(error_of([&] { root["missing"]; }), "map.json: /: missing required member \"missing\"");
  EXPECT_EQ(error_of([&] { root.only_keys({"resolution", "list"}); }), "map.json: /a~1b: unknown member");
  EXPECT_EQ(error_of([&] { root["list"][0].integer_in(2, 5); }), "map.json: /list/0: must be between 2 and 5");
}

TEST(DumpJson, NumbersRoundTripAndAreLocaleIndependent) {
  Json j = {{"x", 0.1 + 0.2}, {"y", 1e-300}, {"z", 6896.0}};
  std::string text = dump_json(j);
  Json back = parse_json(text, "r");
  EXPECT_EQ(back["x"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(back["y"].get<double>(), 1e-300);
  std::setlocale(LC_NUMERIC, "de_DE.UTF-8");  // may not exist; the output must not depend on it
  EXPECT_EQ(dump_json(j), text);
  std::setlocale(LC_NUMERIC, "C");
}

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace gs
