#pragma once
// The tokenizer of delimited text: lines, blank and comment lines, fields (quoted per RFC 4180, bracketed units),
// the delimiter, and the vectorised line counts that size the columns. The per-character helpers are inline: the
// row parser calls them in its loop.
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace imutk::io::detail {

constexpr char whitespace = ' ';  // the delimiter value meaning "runs of spaces or tabs"

struct Line {
  std::string_view text;  // without the line break
  std::size_t number = 0;  // 1-based
};

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

// End of the line starting at p (the '\n' or stop) and its content end (without a trailing '\r').
inline const char* line_end(const char* p, const char* stop) {
  const void* newline = std::memchr(p, '\n', static_cast<std::size_t>(stop - p));
  return newline != nullptr ? static_cast<const char*>(newline) : stop;
}
inline const char* content_end(const char* p, const char* end) { return end > p && end[-1] == '\r' ? end - 1 : end; }

// A data row is any line that is neither blank nor a '#' comment.
inline bool is_data_line(const char* p, const char* end) {
  while (p < end && is_blank(*p)) ++p;
  return p < end && *p != '#' && *p != '\r';
}

// The end of the quoted field opening at `open` (just past its closing quote; "" inside is one quote), or nullptr
// when the line ends first (a quoted line break is not supported: rows are counted by lines).
inline const char* quoted_end(const char* open, const char* stop) {
  for (const char* p = open + 1; p < stop && *p != '\n'; ++p)
    if (*p == '"') {
      if (p + 1 < stop && p[1] == '"') ++p;
      else return p + 1;
    }
  return nullptr;
}

// A field quoted per RFC 4180 ("..." with "" for a quote inside) without its quotes when it holds no doubled quote
// (a quoted number, "1.5"); otherwise the field as it is.
std::string_view unquoted(std::string_view field);

// Splits a preamble line into trimmed fields; delimiters inside [...] (units with spaces) or inside a quoted field
// (RFC 4180) do not split. Quotes stay in the field (split_column_name and unquoted() remove them).
std::vector<std::string_view> split_fields(std::string_view line, char delimiter);

// Tab, then semicolon, then comma, when present in the reference line; otherwise runs of whitespace.
char detect_delimiter(std::string_view line);

// c1, c2, ... for columns without a name.
std::string default_name(std::size_t index);

// The text in double quotes for a message, cut after 40 characters.
std::string quoted(std::string_view text);

// '\n' in [p, p + n), 16 bytes at a time (GCC vector extensions: SSE2 on x86-64, NEON on ARM).
std::size_t count_newlines(const char* p, std::size_t n);

// Lines of [p, p + n) (which starts at a line start) that begin with '\n' or '\r': blank lines, never data rows.
// Counted 16 bytes at a time like count_newlines, so that a file of blank lines reserves no rows for them.
std::size_t count_empty_lines(const char* p, std::size_t n);

}  // namespace imutk::io::detail
