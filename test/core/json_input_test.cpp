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

// The message of the InputError `f` throws ("" when none).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonInput, DuplicateKeyNamesItsPath) {
  const std::string message = error_of([] { (void)parse(R"({"a": [{"b": 1, "b": 1}]})", "f.json"); });
  EXPECT_NE(message.find("key 'b' appears twice in one object ('a[0].b')"), std::string::npos) << message;
}

TEST(JsonInput, DepthLimitNamesThePath) {
  ParseOptions options;
  options.max_depth = 3;
  EXPECT_NO_THROW((void)parse(R"({"a": [[1]]})", "f.json", options));
  const std::string message = error_of([&] { (void)parse(R"({"a": [[[1]]]})", "f.json", options); });
  EXPECT_NE(message.find("'a[0][0]' is nested deeper than 3 levels"), std::string::npos) << message;
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NO_THROW((void)parse(deep, "f.json"));  // no limit unless asked
  options.max_depth = 32;
  EXPECT_NE(error_of([&] { (void)parse(deep, "f.json", options); }).find("deeper than 32"), std::string::npos);
}

TEST(JsonInput, NumberTextIsKeptByPath) {
  std::map<std::string, std::string> text;
  ParseOptions options;
  options.number_text = &text;
  const nlohmann::json document = parse(R"({"a": {"b": 44.00}, "c": [1, 4.4e1], "d": 7})", "f.json", options);
  EXPECT_EQ(document.at("a").at("b").get<double>(), 44.0);
  EXPECT_EQ(text, (std::map<std::string, std::string>{{"a.b", "44.00"}, {"c[1]", "4.4e1"}}));
  EXPECT_EQ(Node(document, "f.json").at("c")[1].path(), "c[1]");  // the same spelling as Node's paths
}

TEST(JsonInput, OnlyKeysRefusesOthersNamingTheirPath) {
  const nlohmann::json document = parse(R"({"a": {"b": 1, "colour": 2}})", "f.json");
  const Node a = Node(document, "f.json").at("a");
  EXPECT_NO_THROW(only_keys(a, {"b", "colour"}));
  const std::string message = error_of([&] { only_keys(a, {"b", "c"}); });
  EXPECT_NE(message.find("'a.colour' is an unknown key (accepted here: b, c)"), std::string::npos) << message;
  EXPECT_NE(error_of([&] { only_keys(a.at("b"), {}); }).find("'a.b' is not an object"), std::string::npos);
}

}  // namespace
}  // namespace imutk::json_input
