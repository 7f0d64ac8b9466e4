#include "imutk/core/json_input.hpp"

#include <algorithm>
#include <limits>
#include <unordered_set>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::json_input {
namespace {

using json = Document;

// nlohmann reports the byte offset (1-based) of the character where parsing failed.
[[noreturn]] void malformed(const std::string& source, std::string_view text, std::size_t byte,
                            const std::string& problem) {
  std::size_t line = 1, column = 1;
  const std::size_t end = std::min<std::size_t>(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  throw InputError(source, line, column, "malformed JSON: " + problem);
}

// Builds the document from SAX events so that a duplicate key is an error (nlohmann keeps the last silently), the
// depth can be bounded and a number's text kept. Paths (Node's spelling) are built only when one is needed.
class Builder {
 public:
  Builder(const std::string& source, const ParseOptions& options) : source_(source), options_(options) {}
  json root;

  bool null() { return put(json(nullptr)); }
  bool boolean(bool value) { return put(json(value)); }
  bool number_integer(json::number_integer_t value) { return put(json(value)); }
  bool number_unsigned(json::number_unsigned_t value) { return put(json(value)); }
  bool number_float(json::number_float_t value, const json::string_t& text) {
    if (options_.number_text) (*options_.number_text)[path_of_next()] = text;
    return put(json(value));
  }
  bool string(json::string_t& value) { return put(json(std::move(value))); }
  bool binary(json::binary_t& value) { return put(json::binary(std::move(value))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& name) {
    Level& level = stack_.back();
    level.key = name;
    if (!level.keys.insert(name).second)
      throw InputError(source_, 0, 0, "key '" + name + "' appears twice in one object ('" + path_of_next() + "')");
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const json::exception& problem) {
    error_position = position;
    error = problem.what();
    return false;
  }
  std::size_t error_position = 0;
  std::string error;

 private:
  struct Level {
    json* node;
    std::string key;                       // the member being read, in an object
    std::unordered_set<std::string> keys;  // the object's keys so far: a duplicate found in constant time
  };

  // The path of the value about to be added, as Node spells it: "(root)", "a", "a.b", "a[2]", "(root)[0]".
  [[nodiscard]] std::string path_of_next() const {
    std::string path;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Level& level = stack_[i];
      if (level.node->is_object()) {
        if (!path.empty()) path += '.';
        path += level.key;
        continue;
      }
      // An outer array already holds the open child as its last element; the innermost one is about to get one.
      std::size_t index = level.node->size();
      if (i + 1 < stack_.size()) --index;
      path += '[';
      path += std::to_string(index);
      path += ']';
    }
    if (path.empty() || path.front() == '[') path.insert(0, "(root)");
    return path;
  }
  json* insert(json value) {
    if (stack_.empty()) {
      root = std::move(value);
      return &root;
    }
    json& parent = *stack_.back().node;
    // Appended to the ordered object's storage directly: its own insert searches the keys, which made an object of
    // n keys cost n^2 (the duplicate check above has already run).
    if (parent.is_object()) {
      auto& members = parent.get_ref<json::object_t&>();
      members.emplace_back(stack_.back().key, std::move(value));
      return &members.back().second;
    }
    parent.push_back(std::move(value));
    return &parent.back();
  }
  bool put(json value) {
    insert(std::move(value));
    return true;
  }
  bool open(json container) {
    if (options_.max_depth > 0 && stack_.size() >= options_.max_depth)
      throw InputError(source_, 0, 0,
                       "'" + path_of_next() + "' is nested deeper than " + std::to_string(options_.max_depth) +
                           " levels (the limit for this file)");
    json* node = insert(std::move(container));
    stack_.push_back({node, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  const std::string& source_;
  const ParseOptions& options_;
  std::vector<Level> stack_;
};

}  // namespace

Document parse(std::string_view text, const std::string& source) { return parse(text, source, ParseOptions{}); }

Document parse(std::string_view text, const std::string& source, const ParseOptions& options) {
  Builder builder(source, options);
  if (!json::sax_parse(text.begin(), text.end(), &builder))
    malformed(source, text, builder.error_position, builder.error);
  return std::move(builder.root);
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

void Node::only_keys(std::span<const std::string_view> keys) const {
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
