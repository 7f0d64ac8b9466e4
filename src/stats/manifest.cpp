#include "imutk/stats/manifest.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/contained_path.hpp"

namespace imutk::stats {
namespace {

// std::map objects: key look-ups and the duplicate check stay logarithmic for objects with 100k keys.
using Json = nlohmann::json;

// A manifest nests four levels (groups, recordings, published); deeper documents are refused before their path
// strings (one per level) could grow with the square of the depth.
constexpr std::size_t max_depth = 32;

// Builds the document from SAX events so that (a) duplicate keys are errors instead of silently overwritten and
// (b) every floating-point number keeps its text, from which a published figure's printed decimals are known.
class StrictBuilder {
 public:
  Json root;
  std::map<std::string, std::string> float_text;  // entry path -> number as written
  std::string error;
  std::size_t error_position = 0;

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool value) { return put(Json(value)); }
  bool number_integer(Json::number_integer_t value) { return put(Json(value)); }
  bool number_unsigned(Json::number_unsigned_t value) { return put(Json(value)); }
  bool number_float(Json::number_float_t value, const Json::string_t& text) {
    float_text[path_of_next()] = text;
    return put(Json(value));
  }
  bool string(Json::string_t& value) { return put(Json(value)); }
  bool binary(Json::binary_t& value) { return put(Json::binary(value)); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(Json::string_t& name) {
    Level& level = stack_.back();
    if (level.node->contains(name)) {
      error = path_with(name) + ": duplicate key";
      return false;
    }
    level.key = name;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::json::exception& problem) {
    error = problem.what();
    error_position = position;
    return false;
  }

 private:
  struct Level {
    Json* node;
    std::string path;
    std::string key;
  };
  std::vector<Level> stack_;

  [[nodiscard]] std::string path_with(const std::string& name) const {
    const std::string& base = stack_.back().path;
    return base.empty() ? name : base + "." + name;
  }
  [[nodiscard]] std::string path_of_next() const {
    if (stack_.empty()) return "";
    const Level& level = stack_.back();
    if (level.node->is_object()) return path_with(level.key);
    return level.path + "[" + std::to_string(level.node->size()) + "]";
  }
  Json* insert(Json value) {
    if (stack_.empty()) {
      root = std::move(value);
      return &root;
    }
    Level& level = stack_.back();
    if (level.node->is_object()) {
      (*level.node)[level.key] = std::move(value);
      return &(*level.node)[level.key];
    }
    level.node->push_back(std::move(value));
    return &level.node->back();
  }
  bool put(Json value) {
    insert(std::move(value));
    return true;
  }
  bool open(Json container) {
    if (stack_.size() >= max_depth) {
      error = path_of_next() + ": nested deeper than " + std::to_string(max_depth) +
              " levels (a manifest needs 4; the limit is fixed)";
      return false;
    }
    std::string path = path_of_next();
    Json* node = insert(std::move(container));
    stack_.push_back({node, std::move(path), {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
};

// Bounds the exponent so that the decimal count cannot overflow (JSON has no limit on it).
constexpr long long max_exponent = 1'000'000'000;

// The most decimals a published figure may be printed with and still be checked: a double holds ~16 digits.
constexpr long long max_published_decimals = 16;

// Decimals as printed: "44.00" -> 2, "0.9" -> 1, "4.4e1" -> 0, "44" -> 0. The exponent may be any size
// ("0.5e-2147483648"): it saturates instead of overflowing, and the caller refuses what no double can hold.
long long printed_decimals(const std::string& text) {
  const auto exponent_at = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, exponent_at);
  const auto dot = mantissa.find('.');
  long long decimals = dot == std::string::npos ? 0 : static_cast<long long>(mantissa.size() - dot - 1);
  if (exponent_at != std::string::npos) {
    const char* first = text.data() + exponent_at + 1;
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') ++first;
    long long exponent = 0;
    const auto [end, error] = std::from_chars(first, last, exponent);
    if (error == std::errc::result_out_of_range) exponent = *first == '-' ? -max_exponent : max_exponent;
    else if (error != std::errc() || end != last) return 0;  // the JSON parser accepted it, so not reached
    decimals -= std::clamp(exponent, -max_exponent, max_exponent);
  }
  return std::max(decimals, 0LL);
}

// Reads one JSON object strictly: every key must be consumed, so an unknown (misspelt) key is an error.
class Entry {
 public:
  Entry(const Json& node, std::string where, const std::string& manifest) : node_(node), where_(std::move(where)),
                                                                             manifest_(manifest) {
    if (!node_.is_object()) fail(where_, "expected a JSON object");
  }

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw InputError(manifest_, 0, 0, (where.empty() ? std::string("manifest") : where) + ": " + problem);
  }
  [[nodiscard]] std::string at(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  [[nodiscard]] const std::string& where() const { return where_; }
  [[nodiscard]] const std::string& manifest() const { return manifest_; }

  [[nodiscard]] bool has(const std::string& key) {
    used_.insert(key);
    return node_.contains(key);
  }
  // Whether a key that does not belong here is present (without accepting it).
  [[nodiscard]] bool present(const std::string& key) const { return node_.contains(key); }
  const Json& get(const std::string& key) {
    if (!has(key)) fail(at(key), "missing (required)");
    return node_.at(key);
  }
  std::string string(const std::string& key, bool required) {
    if (!has(key)) {
      if (required) fail(at(key), "missing (required)");
      return {};
    }
    const Json& value = node_.at(key);
    if (!value.is_string()) fail(at(key), "expected a string");
    return value.get<std::string>();
  }
  std::optional<double> number(const std::string& key) {
    if (!has(key)) return std::nullopt;
    const Json& value = node_.at(key);
    if (!value.is_number()) fail(at(key), "expected a number");
    return value.get<double>();
  }
  // A string or an array of strings.
  std::vector<std::string> names(const std::string& key) {
    if (!has(key)) return {};
    const Json& value = node_.at(key);
    if (value.is_string()) return {value.get<std::string>()};
    if (!value.is_array()) fail(at(key), "expected a string or an array of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_string()) fail(at(key) + "[" + std::to_string(i) + "]", "expected a string");
      out.push_back(value[i].get<std::string>());
    }
    return out;
  }
  void finish() const {
    for (const auto& item : node_.items())
      if (!used_.contains(item.key())) {
        std::string accepted;
        for (const auto& key : used_) accepted += (accepted.empty() ? "" : ", ") + key;
        fail(at(item.key()), "unknown key (accepted here: " + accepted + ")");
      }
  }

 private:
  const Json& node_;
  std::string where_;
  const std::string& manifest_;
  std::set<std::string> used_;
};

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

bool has_mat_extension(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".mat";
}

void parse_layout(Entry& entry, RecordingEntry& recording) {
  const std::string where = entry.at("layout");
  if (!entry.has("layout")) {
    recording.layout = io::MatLayout::detect;  // the longer side holds the samples
    recording.layout_names = {"time", "value"};
    return;
  }
  const std::string text = entry.string("layout", true);
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos || (kind != "rows" && kind != "cols"))
    entry.fail(where, "expected \"rows:<name>,<name>...\" or \"cols:<name>,...\", got \"" + text + "\"");
  recording.layout = kind == "rows" ? io::MatLayout::rows : io::MatLayout::cols;
  recording.layout_names = split(text.substr(colon + 1), ',');
  std::set<std::string> seen;
  for (const auto& name : recording.layout_names) {
    if (name.empty()) entry.fail(where, "empty name in \"" + text + "\"");
    if (!seen.insert(name).second) entry.fail(where, "name \"" + name + "\" appears twice in \"" + text + "\"");
  }
}

RecordingEntry parse_recording(Entry entry, const std::filesystem::path& base) {
  RecordingEntry recording;
  recording.where = entry.where();
  recording.file = entry.string("file", true);
  if (recording.file.empty()) entry.fail(entry.at("file"), "empty file name");
  recording.path = std::filesystem::path(recording.file).is_absolute() ? std::filesystem::path(recording.file)
                                                                       : base / recording.file;
  recording.is_mat = has_mat_extension(recording.file);
  recording.gyro = entry.names("gyro");
  recording.accel = entry.names("accel");
  recording.rate_hz = entry.number("rate_hz");
  recording.excluded = entry.string("exclude", false);
  if (entry.present("exclude") && recording.excluded.empty())
    entry.fail(entry.at("exclude"), "give the reason the recording is left out");
  if (recording.rate_hz && !(*recording.rate_hz > 0.0)) entry.fail(entry.at("rate_hz"), "must be positive");
  if (recording.is_mat) {
    recording.variable = entry.string("variable", false);
    parse_layout(entry, recording);
    for (const char* key : {"time_column", "value_column"})
      if (entry.present(key)) entry.fail(entry.at(key), "applies to text recordings; a .mat recording uses \"layout\"");
  } else {
    for (const char* key : {"variable", "layout"})
      if (entry.present(key)) entry.fail(entry.at(key), "applies to .mat recordings; a text recording names columns");
    recording.time_column = entry.string("time_column", false);
    recording.value_column = entry.string("value_column", false);
    recording.topic = entry.string("topic", false);
    recording.message = entry.string("message", false);
  }
  if (!recording.has_value() && recording.gyro.empty() && recording.accel.empty())
    entry.fail(entry.where(), recording.is_mat ? "the layout names no \"value\" row or column and no gyro/accel"
                                               : "names neither a value_column nor gyro/accel channels");
  entry.finish();
  return recording;
}

std::optional<Published> parse_published(Entry entry, const std::map<std::string, std::string>& float_text) {
  Published published;
  for (const char* key : {"std", "mean"}) {
    const auto value = entry.number(key);
    if (!value) continue;
    const auto text = float_text.find(entry.at(key));
    const long long decimals = text == float_text.end() ? 0 : printed_decimals(text->second);
    if (decimals > max_published_decimals)
      entry.fail(entry.at(key), "printed with " + std::to_string(decimals) + " decimals; a published figure can be " +
                                    "checked to at most " + std::to_string(max_published_decimals) +
                                    " (what a double holds)");
    const PublishedFigure figure{*value, static_cast<int>(decimals)};
    (std::string(key) == "std" ? published.std : published.mean) = figure;
  }
  entry.finish();
  return published;
}


// The level's text: a string as written, a number as printed in the file, a boolean as true/false.
std::string level_text(Entry& entry, const std::string& key, const Json& value,
                       const std::map<std::string, std::string>& float_text) {
  if (value.is_string()) {
    if (value.get<std::string>().empty()) entry.fail(entry.at(key), "empty level");
    return value.get<std::string>();
  }
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_float()) {
    const auto text = float_text.find(entry.at(key));
    return text != float_text.end() ? text->second : value.dump();
  }
  if (value.is_number()) return value.dump();
  entry.fail(entry.at(key), "expected a string, number or boolean level");
}

// The group's identity: placement, position, description and conditions, new keys or legacy ones (recorded in
// `legacy` so the manifest can say what it migrated).
GroupEntry parse_group(Entry& entry, const std::map<std::string, std::string>& float_text,
                       std::set<std::string>& legacy) {
  GroupEntry group;
  group.where = entry.where();
  group.placement = entry.string("placement", false);
  if (entry.has("position")) {
    const Json& position = entry.get("position");
    if (position.is_string()) {
      if (!group.placement.empty())
        entry.fail(entry.at("position"), "a name, but the group already has a placement; give [x, y, z] in metres");
      group.placement = position.get<std::string>();
      legacy.insert("position (a name) -> placement");
    } else {
      if (!position.is_array() || position.size() != 3)
        entry.fail(entry.at("position"), "expected [x, y, z] in metres (three numbers), got " +
                                             (position.is_array() ? std::to_string(position.size()) + " values"
                                                                  : std::string(position.type_name())));
      std::array<double, 3> xyz{};
      for (std::size_t i = 0; i < 3; ++i) {
        if (!position[i].is_number() || !std::isfinite(position[i].get<double>()))
          entry.fail(entry.at("position") + "[" + std::to_string(i) + "]", "expected a finite number (metres)");
        xyz[i] = position[i].get<double>();
      }
      group.position_m = xyz;
    }
  }
  if (group.placement.empty()) entry.fail(entry.at("placement"), "missing (required): the placement's name");
  group.description = entry.string("description", false);
  if (entry.present("label")) {
    if (!group.description.empty()) entry.fail(entry.at("label"), "give either description or label, not both");
    group.description = entry.string("label", false);
    legacy.insert("label -> description");
  }
  if (entry.has("conditions")) {
    const Json& conditions = entry.get("conditions");
    if (!conditions.is_object()) entry.fail(entry.at("conditions"), "expected an object of factor: level");
    Entry levels(conditions, entry.at("conditions"), entry.manifest());
    for (const auto& item : conditions.items()) {
      const std::string& factor = item.key();
      (void)levels.has(factor);
      group.conditions.push_back({factor, level_text(levels, factor, item.value(), float_text)});
    }
  }
  if (entry.present("motor")) {
    const std::string level = entry.string("motor", false);
    for (const auto& c : group.conditions)
      if (c.factor == "motor") entry.fail(entry.at("motor"), "also given in conditions");
    if (level.empty()) entry.fail(entry.at("motor"), "empty level");
    group.conditions.push_back({"motor", level});
    legacy.insert("motor -> conditions.motor");
  }
  return group;
}

void check_replicates(const Entry& entry, const GroupEntry& group) {
  const std::size_t analysed = group.analysed_recordings();
  const std::size_t excluded = group.recordings.size() - analysed;
  if (analysed < 2)
    entry.fail(entry.at("recordings"), "has " + std::to_string(analysed) + " recording(s)" +
                                           (excluded ? " once " + std::to_string(excluded) + " excluded are left out" : "") +
                                           "; a group needs at least two (recordings are the replicates its spread is "
                                           "estimated from)");
}

// Factors and their levels across groups, the same factors in every group (sorted into one order), no two
// groups alike, and the paired factors: named ones must have two levels at one placement.
// One function: the design checks depend on each other in this order (factors, then groups, then pairing).
void settle_design(Manifest& manifest, Entry& top) {
  const GroupEntry& first = manifest.groups.front();
  for (const auto& c : first.conditions) manifest.factors.push_back({c.factor, {}});
  for (auto& group : manifest.groups) {
    std::vector<Condition> ordered;
    for (const auto& factor : manifest.factors) {
      const auto found = std::find_if(group.conditions.begin(), group.conditions.end(),
                                      [&](const Condition& c) { return c.factor == factor.name; });
      if (found == group.conditions.end())
        top.fail(group.where + ".conditions", "does not name \"" + factor.name + "\", which " + first.where +
                                                  " does (every group names the same conditions)");
      ordered.push_back(*found);
    }
    if (ordered.size() != group.conditions.size())
      for (const auto& c : group.conditions)
        if (std::none_of(ordered.begin(), ordered.end(), [&](const Condition& o) { return o.factor == c.factor; }))
          top.fail(group.where + ".conditions." + c.factor,
                   "not named by " + first.where + " (every group names the same conditions)");
    group.conditions = std::move(ordered);
    for (std::size_t f = 0; f < manifest.factors.size(); ++f) {
      auto& levels = manifest.factors[f].levels;
      if (std::find(levels.begin(), levels.end(), group.conditions[f].level) == levels.end())
        levels.push_back(group.conditions[f].level);
    }
  }
  for (std::size_t g = 0; g < manifest.groups.size(); ++g)
    for (std::size_t h = 0; h < g; ++h)
      if (manifest.groups[g].placement == manifest.groups[h].placement &&
          manifest.groups[g].conditions == manifest.groups[h].conditions)
        top.fail(manifest.groups[g].where, "the same placement and conditions as " + manifest.groups[h].where +
                                               " (merge their recordings into one group)");

  // Whether some placement is measured at two levels of factor f with every other condition equal.
  const auto pairable = [&](std::size_t f) {
    for (const auto& a : manifest.groups)
      for (const auto& b : manifest.groups) {
        if (&a == &b || a.placement != b.placement || a.conditions[f].level == b.conditions[f].level) continue;
        bool others_equal = true;
        for (std::size_t k = 0; k < manifest.factors.size(); ++k)
          others_equal = others_equal && (k == f || a.conditions[k] == b.conditions[k]);
        if (others_equal) return true;
      }
    return false;
  };
  if (top.has("paired")) {
    for (const auto& name : top.names("paired")) {
      const std::string where = "paired";
      const auto found = std::find_if(manifest.factors.begin(), manifest.factors.end(),
                                      [&](const Factor& f) { return f.name == name; });
      if (found == manifest.factors.end()) top.fail(where, "no group names the condition \"" + name + "\"");
      if (found->levels.size() < 2)
        top.fail(where, "the condition \"" + name + "\" has one level (\"" + found->levels.front() +
                            "\"); a paired comparison needs two levels at the same placement");
      if (!pairable(static_cast<std::size_t>(found - manifest.factors.begin())))
        top.fail(where, "no placement is measured at two levels of \"" + name +
                            "\" with the other conditions equal");
      manifest.paired.push_back(name);
    }
  } else {
    for (std::size_t f = 0; f < manifest.factors.size(); ++f)
      if (pairable(f)) manifest.paired.push_back(manifest.factors[f].name);
  }
}

}  // namespace

std::size_t GroupEntry::analysed_recordings() const {
  return static_cast<std::size_t>(
      std::count_if(recordings.begin(), recordings.end(), [](const RecordingEntry& r) { return r.excluded.empty(); }));
}

bool RecordingEntry::has_value() const {
  if (is_mat) return std::find(layout_names.begin(), layout_names.end(), "value") != layout_names.end();
  return !value_column.empty();
}

namespace {

// The study's optional texts: its source, and the robot and gyro noise a --simulate takes (manifest.hpp).
void read_study_entries(Manifest& manifest, Entry& top) {
  manifest.source = top.string("source", false);
  manifest.plant = top.string("plant", false);
  manifest.gyro_noise = top.string("gyro_noise", false);
}

}  // namespace

Manifest parse_manifest(std::string_view json_text, const std::filesystem::path& path) {
  const std::string file = path.string();
  StrictBuilder builder;
  const bool parsed = nlohmann::json::sax_parse(json_text.begin(), json_text.end(), &builder);
  if (!parsed) {
    std::size_t line = 0, column = 0;
    if (builder.error_position > 0) {
      line = 1;
      column = 1;
      for (std::size_t i = 0; i + 1 < builder.error_position && i < json_text.size(); ++i) {
        if (json_text[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
    }
    throw InputError(file, line, column, builder.error.empty() ? "not valid JSON" : builder.error);
  }

  Manifest manifest;
  manifest.path = path;
  const std::filesystem::path base = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  Entry top(builder.root, "", file);
  manifest.name = top.string("name", true);
  read_study_entries(manifest, top);
  if (top.has("signal")) {
    Entry signal(top.get("signal"), "signal", file);
    manifest.signal_name = signal.string("name", false);
    if (manifest.signal_name.empty()) manifest.signal_name = "value";
    manifest.signal_units = signal.string("units", false);
    signal.finish();
  }
  const Json& groups = top.get("groups");
  if (!groups.is_array() || groups.empty()) top.fail("groups", "expected a non-empty array of groups");
  std::set<std::string> legacy;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    Entry entry(groups[g], "groups[" + std::to_string(g) + "]", file);
    GroupEntry group = parse_group(entry, builder.float_text, legacy);
    const Json& recordings = entry.get("recordings");
    if (!recordings.is_array()) entry.fail(entry.at("recordings"), "expected an array of recordings");
    for (std::size_t r = 0; r < recordings.size(); ++r)
      group.recordings.push_back(
          parse_recording(Entry(recordings[r], entry.at("recordings") + "[" + std::to_string(r) + "]", file), base));
    check_replicates(entry, group);
    if (entry.has("published"))
      group.published = parse_published(Entry(entry.get("published"), entry.at("published"), file),
                                        builder.float_text);
    entry.finish();
    manifest.groups.push_back(std::move(group));
  }
  settle_design(manifest, top);
  if (!legacy.empty()) {
    for (const auto& key : legacy) manifest.migration += (manifest.migration.empty() ? "" : ", ") + key;
    manifest.migration = "legacy keys read as " + manifest.migration;
  }
  top.finish();
  return manifest;
}

Manifest read_manifest(const std::filesystem::path& path, bool allow_outside_paths) {
  if (!std::filesystem::is_regular_file(path)) throw IoError("cannot open manifest " + path.string());
  Manifest manifest = parse_manifest(read_file(path), path);
  manifest.allow_outside_paths = allow_outside_paths;
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  for (const auto& group : manifest.groups)
    for (const auto& recording : group.recordings) {
      // Checked before the file is touched: a manifest from elsewhere must not read what lies outside its folder.
      if (!allow_outside_paths && !io::lies_inside(recording.path, folder))
        throw InputError(path.string(), 0, 0,
                         recording.where + ".file: \"" + recording.file + "\" lies outside the manifest's folder " +
                             "(pass --allow-outside-paths to read it)");
      const bool bag_folder = std::filesystem::is_directory(recording.path) &&
                              std::filesystem::exists(recording.path / "metadata.yaml");
      if (!bag_folder && !std::filesystem::is_regular_file(recording.path))
        throw InputError(path.string(), 0, 0,
                         recording.where + ".file: no such file " + recording.path.string());
    }
  return manifest;
}

void exclude_recordings(Manifest& manifest, const std::vector<std::string>& items) {
  for (const auto& item : items) {
    const auto equals = item.find('=');
    const std::string target = item.substr(0, equals);
    const std::string reason = equals == std::string::npos ? "excluded with --exclude" : item.substr(equals + 1);
    bool found = false;
    for (auto& group : manifest.groups) {
      for (auto& r : group.recordings) {
        const std::string source = r.file + ":" + (r.is_mat ? r.variable : r.value_column);
        if (target != r.where && target != source) continue;
        r.excluded = reason.empty() ? "excluded with --exclude" : reason;
        found = true;
      }
      if (group.analysed_recordings() < 2)
        throw UsageError("--exclude " + item + ": leaves " + group.where + " (" + group.placement + ") with " +
                         std::to_string(group.analysed_recordings()) + " recording(s); a group needs two");
    }
    if (!found)
      throw UsageError("--exclude " + item + ": no recording is that entry (groups[g].recordings[r]) or source "
                       "(file:variable or file:column)");
  }
}

std::string slug(std::string_view name) {
  std::string out;
  bool dash = false;
  for (const char raw : name) {
    const auto c = static_cast<unsigned char>(raw);
    if (std::isalnum(c) && c < 128) {
      if (dash && !out.empty()) out += '-';
      out += static_cast<char>(std::tolower(c));
      dash = false;
    } else {
      dash = true;
    }
  }
  if (out.size() > 60) out.resize(out.find_last_of('-', 60) == std::string::npos ? 60 : out.find_last_of('-', 60));
  return out.empty() ? "placements" : out;
}

}  // namespace imutk::stats
