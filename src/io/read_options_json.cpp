#include "imutk/io/read_options_json.hpp"

#include <algorithm>
#include <set>

#include "imutk/io/mat_contents.hpp"

namespace imutk::io {
namespace {

constexpr std::array<std::string_view, 2> mat_keys = {"variable", "layout"};
constexpr std::array<std::string_view, 3> other_keys = {"time_column", "topic", "message"};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

// "rows:time,value" or "cols:..." into the layout and the channel names; absent: the shorter side, time and value.
void read_layout(const json_input::Node& object, ReadOptions& options) {
  const auto layout = object.find("layout");
  if (!layout) {
    options.mat_layout = MatLayout::detect;
    options.channel_names = {"time", "value"};
    return;
  }
  const std::string text = layout->string();
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos || (kind != "rows" && kind != "cols"))
    layout->fail("expected \"rows:<name>,<name>...\" or \"cols:<name>,...\", got \"" + text + "\"");
  options.mat_layout = kind == "rows" ? MatLayout::rows : MatLayout::cols;
  options.channel_names = split(text.substr(colon + 1), ',');
  std::set<std::string> seen;
  for (const auto& name : options.channel_names) {
    if (name.empty()) layout->fail("has an empty name in \"" + text + "\"");
    if (!seen.insert(name).second) layout->fail("names \"" + name + "\" twice in \"" + text + "\"");
  }
}

template <std::size_t N>
void refuse(const json_input::Node& object, const std::array<std::string_view, N>& keys, const std::string& why) {
  for (const std::string_view key : keys)
    if (object.value().contains(key)) object.at(key).fail(why);
}

}  // namespace

ReadOptions read_options_from_json(const json_input::Node& object, const std::filesystem::path& log) {
  ReadOptions options;
  if (const auto rate = object.find("rate_hz")) {
    options.rate_hz = rate->number();
    if (!(*options.rate_hz > 0.0)) rate->fail("must be positive");
  }
  const std::string file = log.filename().string();
  if (probe_format(log) == LogFormat::mat) {
    refuse(object, other_keys,
           "applies to text and recorded-message logs; " + file +
               " is read as a MAT file, whose rows or columns \"layout\" names");
    options.variable = object.string_or("variable", "");
    read_layout(object, options);
    const bool has_time =
        std::find(options.channel_names.begin(), options.channel_names.end(), "time") != options.channel_names.end();
    options.time_column = has_time ? "time" : "none";
  } else {
    refuse(object, mat_keys, "applies to MAT files; " + file + " is not read as one (its columns are named in it)");
    options.time_column = object.string_or("time_column", "");
    options.topic = object.string_or("topic", "");
    options.message = object.string_or("message", "");
  }
  return options;
}

void read_options_to_json(const ReadOptions& options, nlohmann::ordered_json& object) {
  if (options.rate_hz) object["rate_hz"] = *options.rate_hz;
  if (names_channels(options)) {
    if (!options.variable.empty()) object["variable"] = options.variable;
    const bool default_layout =
        options.mat_layout == MatLayout::detect && options.channel_names == std::vector<std::string>{"time", "value"};
    if (!default_layout) object["layout"] = layout_text(options);
    return;
  }
  if (!options.time_column.empty()) object["time_column"] = options.time_column;
  if (!options.topic.empty()) object["topic"] = options.topic;
  if (!options.message.empty()) object["message"] = options.message;
}

bool names_channels(const ReadOptions& options) { return !options.channel_names.empty(); }

std::string layout_text(const ReadOptions& options) {
  std::string text = options.mat_layout == MatLayout::rows   ? "rows:"
                     : options.mat_layout == MatLayout::cols ? "cols:"
                                                             : "detect:";
  for (std::size_t i = 0; i < options.channel_names.size(); ++i) text += (i ? "," : "") + options.channel_names[i];
  return text;
}

std::optional<ReadOptionsMismatch> check_read_options(const ReadOptions& options, const std::filesystem::path& log) {
  if (probe_format(log) != LogFormat::mat) return std::nullopt;
  const auto problem = check_mat_options(log, options);
  if (!problem) return std::nullopt;
  using Option = MatOptionProblem::Option;
  const char* key = problem->option == Option::file       ? "file"
                    : problem->option == Option::variable ? "variable"
                                                          : "layout";
  return ReadOptionsMismatch{key, problem->problem};
}

}  // namespace imutk::io
