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
  const Document document = parse(R"({"groups": [{"x": "text"}]})", "f.json");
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

// The message of the InputError that `read_document` throws on `text`, or "" when it reads.
template <typename Read>
std::string refusal(const char* text, Read&& read_document) {
  try {
    (void)read(text, "f.json", read_document);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonInput, UnknownKeysAreRefusedWithTheirFullPath) {
  const auto groups = [](const Node& root) {
    root.only_keys({"groups"});
    const Node list = root.at("groups");
    for (std::size_t i = 0; i < list.size(); ++i) {
      list[i].only_keys({"name", "conditions"});
      if (const auto conditions = list[i].find("conditions")) conditions->only_keys({"motor"});
    }
    return list.size();
  };
  EXPECT_EQ(refusal(R"({"groups": [{"name": "a", "conditions": {"motor": "on"}}]})", groups), "");
  const std::string nested =
      refusal(R"({"groups": [{"name": "a"}, {"name": "b"}, {"name": "c"}, {"conditions": {"motor": "on", "foo": 1}}]})",
              groups);
  EXPECT_NE(nested.find("unknown key 'groups[3].conditions.foo'"), std::string::npos) << nested;
  EXPECT_NE(nested.find("accepted here: motor"), std::string::npos) << nested;
  EXPECT_NE(refusal(R"({"group": []})", groups).find("unknown key 'group'"), std::string::npos);
  EXPECT_NE(refusal(R"({"groups": [{"nme": "a"}]})", groups).find("'groups[0].nme'"), std::string::npos);
  EXPECT_NE(refusal(R"({"groups": [[1]]})", groups).find("'groups[0]' is not an object"), std::string::npos);
}

TEST(JsonInput, ScalarsAndArraysNameThePathOfTheBadValue) {
  const auto read_all = [](const Node& root) {
    (void)root.at("n").count();
    (void)root.at("x").number();
    (void)root.at("flag").boolean();
    (void)root.at("levels").strings();
    return root.at("values").numbers();
  };
  const char* good = R"({"n": 3, "x": 1.5, "flag": true, "levels": ["a", "b"], "values": [1, 2.5]})";
  EXPECT_EQ(refusal(good, read_all), "");
  EXPECT_EQ(read(good, "f.json", read_all), (std::vector<double>{1.0, 2.5}));
  EXPECT_NE(refusal(R"({"n": -1})", read_all).find("'n' must be a whole number >= 0"), std::string::npos);
  EXPECT_NE(refusal(R"({"n": 2.5})", read_all).find("'n' must be a whole number"), std::string::npos);
  EXPECT_NE(refusal(R"({"n": 1, "x": 1e999})", read_all).find("number overflow"), std::string::npos);  // no infinity
  EXPECT_NE(refusal(R"({"n": 1, "x": 1, "flag": 1})", read_all).find("'flag' must be true or false"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"n": 1, "x": 1, "flag": true, "levels": ["a", 2]})", read_all).find("'levels[1]'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"n": 1, "x": 1, "flag": true, "levels": [], "values": {}})", read_all)
                .find("'values' must be an array"),
            std::string::npos);
}

TEST(JsonInput, MembersKeepTheFileOrderWithTheirPaths) {
  const Document document = parse(R"({"at": {"z": "1", "a": "2"}})", "f.json");
  const auto members = Node(document, "f.json").at("at").members();
  ASSERT_EQ(members.size(), 2u);
  EXPECT_EQ(members[0].first, "z");
  EXPECT_EQ(members[0].second.string(), "1");
  EXPECT_EQ(members[1].second.path(), "at.a");
}

TEST(JsonInput, SchemaVersionRule) {
  const auto version = [](const char* text) {
    const Document document = parse(text, "f.json");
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
  const Document document = parse(R"({"a": {"b": 44.00}, "c": [1, 4.4e1], "d": 7})", "f.json", options);
  EXPECT_EQ(document.at("a").at("b").get<double>(), 44.0);
  EXPECT_EQ(text, (std::map<std::string, std::string>{{"a.b", "44.00"}, {"c[1]", "4.4e1"}}));
  EXPECT_EQ(Node(document, "f.json").at("c")[1].path(), "c[1]");  // the same spelling as Node's paths
}

}  // namespace
}  // namespace imutk::json_input
