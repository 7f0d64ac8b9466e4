#pragma once
// Reading the JSON files passed between commands. Every reader goes through here so that a malformed file, a
// missing or mistyped key, a duplicate key or any nlohmann exception becomes one InputError naming the file, and
// the line/column (syntax) or the key path (content).
//
// Versions: each file format has a schema_version (an integer at the root). A file without one was written before
// versions were recorded and is read as version 1; a version above the reader's is refused (written by a newer
// imutk). Formats add fields compatibly within a version; a change that old readers would misread bumps it.
#include <cstddef>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace imutk::json_input {

// Parses `text`; malformed JSON -> InputError(source, line, column, ...); a key given twice in one object ->
// InputError naming it (nlohmann would keep the last silently).
[[nodiscard]] nlohmann::json parse(std::string_view text, const std::string& source);

// What a reader may ask of parse beyond the values.
struct ParseOptions {
  // Arrays and objects nested deeper are refused naming the path and the limit; 0: no limit.
  std::size_t max_depth = 0;
  // When set, receives the text of every floating-point number as written ("44.00", "4.4e1"), keyed by its Node
  // path, for formats where the printed digits carry meaning.
  std::map<std::string, std::string>* number_text = nullptr;
};
[[nodiscard]] nlohmann::json parse(std::string_view text, const std::string& source, const ParseOptions& options);

// A value inside a parsed document with the path that leads to it ("results[0].noise.fit.N"), so that each
// problem names the file and the key.
class Node {
 public:
  // `value` must outlive the node (and every node taken from it); `source` is copied.
  Node(const nlohmann::json& value, std::string source, std::string path = "(root)");

  [[nodiscard]] const nlohmann::json& value() const noexcept { return *value_; }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }

  // Present and not null.
  [[nodiscard]] bool has(std::string_view key) const;
  // The member `key`; missing -> InputError "missing key 'path.key'".
  [[nodiscard]] Node at(std::string_view key) const;
  // The member `key`, or nullopt when absent or null.
  [[nodiscard]] std::optional<Node> find(std::string_view key) const;
  // Elements of an array.
  [[nodiscard]] std::size_t size() const;  // throws unless an array
  [[nodiscard]] Node operator[](std::size_t index) const;

  [[nodiscard]] double number() const;
  [[nodiscard]] std::string string() const;
  [[nodiscard]] bool boolean() const;
  // Any type nlohmann converts to; its exceptions become InputError naming this path.
  template <typename T>
  [[nodiscard]] T get() const {
    try {
      return value_->get<T>();
    } catch (const nlohmann::json::exception& error) {
      fail(std::string("is unreadable: ") + error.what());
    }
  }
  // member(key).number() etc. with a default when the key is absent or null.
  [[nodiscard]] double number_or(std::string_view key, double fallback) const;
  [[nodiscard]] std::string string_or(std::string_view key, const std::string& fallback) const;

  [[noreturn]] void fail(const std::string& problem) const;

 private:
  void require_object() const;
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

// Refuses a member of the object `node` whose name is not in `keys`: "'path.key' is an unknown key (accepted
// here: ...)", so that a misspelt key is an error instead of being ignored.
void only_keys(const Node& node, std::span<const std::string_view> keys);
inline void only_keys(const Node& node, std::initializer_list<std::string_view> keys) {
  only_keys(node, std::span<const std::string_view>(keys.begin(), keys.size()));
}

// The document's schema_version under the rule above; `format` names the file kind in the message.
int schema_version(const Node& root, int newest, std::string_view format);

// Parses `text` and calls read(root) with any nlohmann exception that escapes it mapped to InputError naming
// `source`.
template <typename Read>
auto read(std::string_view text, const std::string& source, Read&& read_document) {
  const nlohmann::json document = parse(text, source);
  try {
    return read_document(Node(document, source));
  } catch (const nlohmann::json::exception& error) {
    Node(document, source).fail(std::string("is unreadable: ") + error.what());
  }
}

}  // namespace imutk::json_input
