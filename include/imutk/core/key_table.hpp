#pragma once
// One table of key names per JSON object, shared by the object's writer and its reader, so that a key the writer
// adds cannot be forgotten by the reader. The table is a constexpr array of names; the reader passes it to
// json_input::Node::only_keys, the writer builds the object with `keyed<table>({{"key", value}, ...})`, where a key
// that is not in the table does not compile (TableKey's constructor is consteval). The writer keeps its own order
// of keys, so files stay as they were.
#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace imutk::json_keys {

template <std::size_t N>
using KeyTable = std::array<std::string_view, N>;

// A key of `Table`, checked at compile time.
template <const auto& Table>
struct TableKey {
  // NOLINTNEXTLINE(google-explicit-constructor): taking a string literal is the point
  consteval TableKey(const char* key) : name(key) {
    if (std::find(Table.begin(), Table.end(), name) == Table.end()) throw "a key that is not in its object's table";
  }
  std::string_view name;
};

template <const auto& Table, class Json = nlohmann::ordered_json>
struct Member {
  TableKey<Table> key;
  Json value;
};

// The object of `members`, in their order. A value that is `absent` leaves its key out (optional keys). `Json` is
// the writer's type (nlohmann::ordered_json keeps the writer's order, nlohmann::json sorts the keys).
template <const auto& Table, class Json = nlohmann::ordered_json>
[[nodiscard]] Json keyed(std::initializer_list<Member<Table, Json>> members) {
  Json out = Json::object();
  for (const Member<Table, Json>& m : members)
    if (!m.value.is_discarded()) out[std::string(m.key.name)] = m.value;
  return out;
}
// keyed() for writers of nlohmann::json, whose objects sort their keys.
template <const auto& Table>
[[nodiscard]] nlohmann::json keyed_sorted(std::initializer_list<Member<Table, nlohmann::json>> members) {
  return keyed<Table, nlohmann::json>(members);
}
// The value that keyed() leaves out.
template <class Json = nlohmann::ordered_json>
[[nodiscard]] Json absent() {
  return Json(Json::value_t::discarded);
}

// Sets one key of `Table` on an object built elsewhere (a key written after a loop, an optional one).
template <const auto& Table, class Json>
void set(Json& object, TableKey<Table> key, std::type_identity_t<Json> value) {
  object[std::string(key.name)] = std::move(value);
}

// A table with more keys (a reader of an older version accepts what that version wrote besides the current keys).
template <std::size_t N, std::size_t M>
[[nodiscard]] std::vector<std::string_view> with(const KeyTable<N>& table, const KeyTable<M>& more) {
  std::vector<std::string_view> out(table.begin(), table.end());
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

// The names as strings, for Node::only_keys with prefixes.
template <std::size_t N>
[[nodiscard]] std::vector<std::string> names(const KeyTable<N>& table) {
  return {table.begin(), table.end()};
}

}  // namespace imutk::json_keys
