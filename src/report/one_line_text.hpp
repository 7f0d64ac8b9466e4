#pragma once
// User text (channel, group and file names from a manifest or a log's header) made safe for one line of a report.
#include <string>
#include <string_view>

namespace imutk::report {

// Valid UTF-8 on one line that shows what it holds: every character a reader takes as a line break (LF, CR, VT, FF,
// U+0085 NEL, U+2028 LINE SEPARATOR, U+2029 PARAGRAPH SEPARATOR) becomes a space; the other control characters,
// which HTML parsers report as errors and Markdown tools refuse or drop (NUL, C0, DEL, C1), become the visible text
// \xNN (C0, DEL) or \u00NN (C1); a byte that is not part of valid UTF-8 becomes U+FFFD. Tab stays.
[[nodiscard]] std::string one_line_text(std::string_view text);

}  // namespace imutk::report
