#include "text_tokens.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace imutk::io::detail {

std::string_view unquoted(std::string_view field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"' &&
      field.substr(1, field.size() - 2).find('"') == std::string_view::npos)
    return field.substr(1, field.size() - 2);
  return field;
}

std::vector<std::string_view> split_fields(std::string_view line, char delimiter) {
  std::vector<std::string_view> fields;
  const char* p = line.data();
  const char* const stop = p + line.size();
  const auto trim = [](std::string_view f) {
    while (!f.empty() && is_blank(f.front())) f.remove_prefix(1);
    while (!f.empty() && is_blank(f.back())) f.remove_suffix(1);
    return f;
  };
  const auto splits = [&](char c) { return delimiter == whitespace ? is_blank(c) : c == delimiter; };
  for (;;) {
    while (p < stop && is_blank(*p) && (delimiter == whitespace || !splits(*p))) ++p;
    if (p == stop && delimiter == whitespace) break;
    const char* start = p;
    int depth = 0;
    while (p < stop && (depth > 0 || !splits(*p))) {
      if (*p == '"' && p == start) {
        const char* end = quoted_end(p, stop);
        p = end != nullptr ? end : stop;  // an unterminated quote runs to the line's end
        continue;
      }
      depth += *p == '[' ? 1 : *p == ']' ? -1 : 0;
      ++p;
    }
    fields.push_back(trim(std::string_view(start, static_cast<std::size_t>(p - start))));
    if (p == stop) break;
    ++p;  // the delimiter
    if (delimiter == whitespace && p == stop) break;
  }
  return fields;
}

char detect_delimiter(std::string_view line) {
  for (const char candidate : {'\t', ';', ','})
    if (line.find(candidate) != std::string_view::npos) return candidate;
  return whitespace;
}

std::string default_name(std::size_t index) {
  std::string name(1, 'c');
  return name.append(std::to_string(index + 1));
}

std::string quoted(std::string_view text) {
  constexpr std::size_t longest = 40;
  std::string out(1, '"');
  out.append(text.substr(0, longest)).append(text.size() > longest ? "...\"" : "\"");
  return out;
}

std::size_t count_newlines(const char* p, std::size_t n) {
  using Bytes = unsigned char __attribute__((vector_size(16)));
  std::size_t count = 0, i = 0;
  while (n - i >= 16) {
    Bytes sums{};
    for (int block = 0; block < 255 && n - i >= 16; ++block, i += 16) {
      Bytes bytes;
      std::memcpy(&bytes, p + i, 16);
      sums -= reinterpret_cast<Bytes>(bytes == '\n');  // true lanes are all ones, i.e. -1
    }
    for (int lane = 0; lane < 16; ++lane) count += sums[lane];
  }
  for (; i < n; ++i) count += p[i] == '\n';
  return count;
}

std::size_t count_empty_lines(const char* p, std::size_t n) {
  if (n == 0) return 0;
  using Bytes = unsigned char __attribute__((vector_size(16)));
  std::size_t count = p[0] == '\n' || p[0] == '\r' ? 1 : 0, i = 0;
  while (n - i >= 17) {
    Bytes sums{};
    for (int block = 0; block < 255 && n - i >= 17; ++block, i += 16) {
      Bytes here, next;
      std::memcpy(&here, p + i, 16);
      std::memcpy(&next, p + i + 1, 16);
      sums -= reinterpret_cast<Bytes>((here == '\n') & ((next == '\n') | (next == '\r')));
    }
    for (int lane = 0; lane < 16; ++lane) count += sums[lane];
  }
  for (; i + 1 < n; ++i) count += p[i] == '\n' && (p[i + 1] == '\n' || p[i + 1] == '\r');
  return count;
}

}  // namespace imutk::io::detail
