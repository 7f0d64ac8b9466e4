#pragma once
// Reading the JSON files passed between commands. Every reader goes through here so that a malformed file, a
// missing or mistyped key, a duplicate key or any nlohmann exception becomes one InputError naming the file, and
// the line/column (syntax) or the key path (content).
//
// Versions: each file format has a schema_version (an integer at the root). A file without one was written before
// versions were recorded and is read as version 1; a version above the reader's is refused (written by a newer
// imutk). Formats add fields compatibly within a version; a change that old readers would misread bumps it.
//
// Unknown keys: every reader lists the keys each object may hold (Node::only_keys), so a misspelt or misplaced key
// is refused with its full path ("groups[3].conditions.foo") instead of being ignored.
#include <cstddef>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace imutk::json_input {

// Objects keep the file's order of keys, so that a reader can restore the order a writer gave (conditions in the
// design's factor order, named measures) and report problems in reading order.
using Document = nlohmann::ordered_json;

// Parses `text`; malformed JSON -> InputError(source, line, column, ...); a key given twice in one object ->
// InputError naming it (nlohmann would keep the last silently).
[[nodiscard]] Document parse(std::string_view text, const std::string& source);

// What a reader may ask of parse beyond the values.
struct ParseOptions {
  // Arrays and objects nested deeper are refused naming the path and the limit; 0: no limit.
  std::size_t max_depth = 0;
  // When set, receives the text of every floating-point number as written ("44.00", "4.4e1"), keyed by its Node
  // path, for formats where the printed digits carry meaning.
  std::map<std::string, std::string>* number_text = nullptr;
};
[[nodiscard]] Document parse(std::string_view text, const std::string& source, const ParseOptions& options);

// A value inside a parsed document with the path that leads to it ("results[0].noise.fit.N"), so that each
// problem names the file and the key.
class Node {
 public:
  // `value` must outlive the node (and every node taken from it); `source` is copied.
  Node(const Document& value, std::string source, std::string path = "(root)");

  [[nodiscard]] const Document& value() const noexcept { return *value_; }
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

  // Members of an object in the file's order, each with its path (for objects keyed by name: conditions, measures).
  [[nodiscard]] std::vector<std::pair<std::string, Node>> members() const;
  // Refuses any member not in `keys` and not starting with one of `prefixes` (keys named by their owner, such as
  // "balance_prediction_lqr"): InputError "unknown key 'path.key' (accepted here: a, b, prefix*)". Throws unless an
  // object.
  void only_keys(std::initializer_list<std::string_view> keys) const;
  void only_keys(std::span<const std::string_view> keys) const;
  void only_keys(const std::vector<std::string>& keys, const std::vector<std::string>& prefixes = {}) const;

  [[nodiscard]] double number() const;  // always finite: the parser refuses literals that overflow
  // A whole number >= 0 (a count, an index, a sample number); 3.0 is refused as it is not what a writer writes.
  [[nodiscard]] std::size_t count() const;
  [[nodiscard]] long long integer() const;
  [[nodiscard]] std::string string() const;
  [[nodiscard]] bool boolean() const;
  // Arrays of one type, each element checked as above (the error names the element: "levels[2]").
  [[nodiscard]] std::vector<double> numbers() const;
  [[nodiscard]] std::vector<std::string> strings() const;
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
  [[nodiscard]] bool boolean_or(std::string_view key, bool fallback) const;

  [[noreturn]] void fail(const std::string& problem) const;

 private:
  void require_object() const;
  [[nodiscard]] std::string child_path(std::string_view key) const;
  const Document* value_;
  std::string source_;
  std::string path_;
};

// The document's schema_version under the rule above; `format` names the file kind in the message.
int schema_version(const Node& root, int newest, std::string_view format);

// Parses `text` and calls read(root) with any nlohmann exception that escapes it mapped to InputError naming
// `source`.
template <typename Read>
auto read(std::string_view text, const std::string& source, Read&& read_document) {
  const Document document = parse(text, source);
  try {
    return read_document(Node(document, source));
  } catch (const nlohmann::json::exception& error) {
    Node(document, source).fail(std::string("is unreadable: ") + error.what());
  }
}

}  // namespace imutk::json_input
