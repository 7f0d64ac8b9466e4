#include "imutk/core/json_input.hpp"

#include <gtest/gtest.h>

#include "imutk/core/error.hpp"

namespace imutk::json_input {
namespace {

TEST(JsonInput, SyntaxErrorsCarryLineAndColumn) {
  try {
    (void)parse("{\n  \"a\": [1,\n  }", "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.json");
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 1u);
  }
}

TEST(JsonInput, DuplicateKeysAreRefusedAtAnyDepth) {
  EXPECT_THROW((void)parse(R"({"a": 1, "a": 2})", "f.json"), InputError);
  EXPECT_THROW((void)parse(R"({"a": [{"b": 1, "b": 1}]})", "f.json"), InputError);
  EXPECT_NO_THROW((void)parse(R"({"a": {"b": 1}, "c": {"b": 2}})", "f.json"));
}

TEST(JsonInput, ContentErrorsNameTheKeyPath) {
  const nlohmann::json document = parse(R"({"groups": [{"x": "text"}]})", "f.json");
  const Node root(document, "f.json");
  try {
    (void)root.at("groups")[0].at("x").number();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("groups[0].x"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)root.at("groups")[1], InputError);
  EXPECT_THROW((void)root.at("missing"), InputError);
  EXPECT_THROW((void)root.at("groups")[0].get<int>(), InputError);  // nlohmann type_error mapped
}

TEST(JsonInput, ReadMapsEscapingNlohmannExceptions) {
  try {
    (void)read(R"({"a": "text"})", "f.json", [](const Node& root) { return root.value().at("a").get<int>(); });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.json");
  }
  EXPECT_THROW((void)read(R"({"a": 1})", "f.json", [](const Node& root) { return root.value().at("b").get<int>(); }),
               InputError);  // out_of_range
}

TEST(JsonInput, SchemaVersionRule) {
  const auto version = [](const char* text) {
    const nlohmann::json document = parse(text, "f.json");
    return schema_version(Node(document, "f.json"), 2, "test");
  };
  EXPECT_EQ(version("{}"), 1);  // written before versions were recorded
  EXPECT_EQ(version(R"({"schema_version": 2})"), 2);
  EXPECT_THROW(version(R"({"schema_version": 3})"), InputError);
  EXPECT_THROW(version(R"({"schema_version": "1"})"), InputError);
  EXPECT_THROW(version(R"({"schema_version": 0})"), InputError);
}

}  // namespace
}  // namespace imutk::json_input
