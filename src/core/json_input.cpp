#include "imutk/core/json_input.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::json_input {
namespace {

using json = Document;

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

Node::Node(const Document& value, std::string source, std::string path)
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

std::string Node::child_path(std::string_view key) const {
  return path_ == "(root)" ? std::string(key) : path_ + "." + std::string(key);
}

Node Node::at(std::string_view key) const {
  require_object();
  const auto it = value_->find(key);
  if (it == value_->end()) throw InputError(source_, 0, 0, "missing key '" + child_path(key) + "'");
  return Node(*it, source_, child_path(key));
}

std::vector<std::pair<std::string, Node>> Node::members() const {
  require_object();
  std::vector<std::pair<std::string, Node>> out;
  for (const auto& item : value_->items())
    out.emplace_back(item.key(), Node(item.value(), source_, child_path(item.key())));
  return out;
}

void Node::only_keys(std::initializer_list<std::string_view> keys) const {
  only_keys(std::vector<std::string>(keys.begin(), keys.end()));
}

void Node::only_keys(const std::vector<std::string>& keys, const std::vector<std::string>& prefixes) const {
  require_object();
  for (const auto& item : value_->items()) {
    if (std::find(keys.begin(), keys.end(), item.key()) != keys.end()) continue;
    if (std::any_of(prefixes.begin(), prefixes.end(),
                    [&](const std::string& prefix) { return item.key().rfind(prefix, 0) == 0; }))
      continue;
    std::string accepted;
    for (const auto& key : keys) accepted += (accepted.empty() ? "" : ", ") + key;
    for (const auto& prefix : prefixes) accepted += (accepted.empty() ? "" : ", ") + prefix + "*";
    throw InputError(source_, 0, 0, "unknown key '" + child_path(item.key()) + "' (accepted here: " + accepted + ")");
  }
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

long long Node::integer() const {
  if (!value_->is_number_integer()) fail("must be a whole number");
  if (value_->is_number_unsigned() &&
      value_->get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
    fail("is too large");
  return value_->get<long long>();
}

std::size_t Node::count() const {
  const long long value = integer();
  if (value < 0) fail("must be a whole number >= 0");
  return static_cast<std::size_t>(value);
}

std::string Node::string() const {
  if (!value_->is_string()) fail("must be a string");
  return value_->get<std::string>();
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail("must be true or false");
  return value_->get<bool>();
}

std::vector<double> Node::numbers() const {
  std::vector<double> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back((*this)[i].number());
  return out;
}

std::vector<std::string> Node::strings() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back((*this)[i].string());
  return out;
}

double Node::number_or(std::string_view key, double fallback) const {
  const auto member = find(key);
  return member ? member->number() : fallback;
}

std::string Node::string_or(std::string_view key, const std::string& fallback) const {
  const auto member = find(key);
  return member ? member->string() : fallback;
}

bool Node::boolean_or(std::string_view key, bool fallback) const {
  const auto member = find(key);
  return member ? member->boolean() : fallback;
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
