#include "imutk/core/json_input.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::json_input {
namespace {

using nlohmann::json;

// nlohmann reports the byte offset (1-based) of the character where parsing failed.
[[noreturn]] void malformed(const std::string& source, std::string_view text, const json::parse_error& error) {
  std::size_t line = 1, column = 1;
  const std::size_t end = std::min<std::size_t>(error.byte > 0 ? error.byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  throw InputError(source, line, column, std::string("malformed JSON: ") + error.what());
}

struct DuplicateKey {
  std::string key;
};

}  // namespace

json parse(std::string_view text, const std::string& source) {
  std::vector<std::set<std::string>> open_objects;
  const json::parser_callback_t reject_duplicates = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      open_objects.emplace_back();
    } else if (event == json::parse_event_t::object_end) {
      open_objects.pop_back();
    } else if (event == json::parse_event_t::key && !open_objects.empty()) {
      if (!open_objects.back().insert(parsed.get<std::string>()).second) throw DuplicateKey{parsed.get<std::string>()};
    }
    return true;
  };
  try {
    return json::parse(text, reject_duplicates);
  } catch (const json::parse_error& error) {
    malformed(source, text, error);
  } catch (const DuplicateKey& duplicate) {
    throw InputError(source, 0, 0, "key '" + duplicate.key + "' appears twice in one object");
  } catch (const json::exception& error) {
    throw InputError(source, 0, 0, std::string("unreadable JSON: ") + error.what());
  }
}

Node::Node(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

void Node::fail(const std::string& problem) const {
  throw InputError(source_, 0, 0, "'" + path_ + "' " + problem);
}

void Node::require_object() const {
  if (!value_->is_object()) throw InputError(source_, 0, 0, "'" + path_ + "' is not an object");
}

bool Node::has(std::string_view key) const {
  require_object();
  const auto it = value_->find(key);
  return it != value_->end() && !it->is_null();
}

Node Node::at(std::string_view key) const {
  require_object();
  const std::string child = path_ + "." + std::string(key);
  const auto it = value_->find(key);
  if (it == value_->end()) throw InputError(source_, 0, 0, "missing key '" + child + "'");
  return Node(*it, source_, path_ == "(root)" ? std::string(key) : child);
}

std::optional<Node> Node::find(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::size_t Node::size() const {
  if (!value_->is_array()) fail("must be an array");
  return value_->size();
}

Node Node::operator[](std::size_t index) const {
  if (index >= size()) fail("has no element " + std::to_string(index));
  return Node((*value_)[index], source_, path_ + "[" + std::to_string(index) + "]");
}

double Node::number() const {
  if (!value_->is_number()) fail("must be a number");
  return value_->get<double>();
}

std::string Node::string() const {
  if (!value_->is_string()) fail("must be a string");
  return value_->get<std::string>();
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail("must be true or false");
  return value_->get<bool>();
}

double Node::number_or(std::string_view key, double fallback) const {
  const auto member = find(key);
  return member ? member->number() : fallback;
}

std::string Node::string_or(std::string_view key, const std::string& fallback) const {
  const auto member = find(key);
  return member ? member->string() : fallback;
}

int schema_version(const Node& root, int newest, std::string_view format) {
  const auto version = root.find("schema_version");
  if (!version) return 1;
  const json& value = version->value();
  if (!value.is_number_integer() || value.get<long long>() < 1) version->fail("must be a whole number >= 1");
  if (value.get<long long>() > newest)
    version->fail("is " + std::to_string(value.get<long long>()) + ": this " + std::string(format) +
                  " file is newer than this imutk reads (up to " + std::to_string(newest) + "); update imutk");
  return static_cast<int>(value.get<long long>());
}

}  // namespace imutk::json_input
