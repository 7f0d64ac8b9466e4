#include "imutk/stats/manifest.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/json_input.hpp"
#include "imutk/io/contained_path.hpp"
#include "imutk/io/read_options_json.hpp"

namespace imutk::stats {
namespace {

using json_input::Node;
using NumberText = std::map<std::string, std::string>;  // Node path -> a floating-point number as written

// A manifest nests four levels (groups, recordings, published); deeper documents are refused.
constexpr std::size_t max_depth = 32;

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

// A string or an array of strings.
std::vector<std::string> names(const Node& object, std::string_view key) {
  const auto value = object.find(key);
  if (!value) return {};
  if (value->value().is_string()) return {value->string()};
  if (!value->value().is_array()) value->fail("must be a string or an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value->size(); ++i) out.push_back((*value)[i].string());
  return out;
}

// The recording's keys: its own and io's reading keys.
std::vector<std::string_view> recording_keys() {
  std::vector<std::string_view> keys = {"file", "value_column", "gyro", "accel", "exclude"};
  keys.insert(keys.end(), io::read_option_keys.begin(), io::read_option_keys.end());
  return keys;
}

// The recording's file must lie inside the manifest's folder unless allowed, checked before io's format probe reads
// its first bytes.
RecordingEntry read_recording(const Node& object, const std::filesystem::path& base, bool allow_outside_paths) {
  static const std::vector<std::string_view> keys = recording_keys();
  object.only_keys(keys);
  RecordingEntry recording;
  recording.where = object.path();
  recording.file = object.at("file").string();
  if (recording.file.empty()) object.at("file").fail("is empty: name the recording's file");
  recording.path = std::filesystem::path(recording.file).is_absolute() ? std::filesystem::path(recording.file)
                                                                       : base / recording.file;
  if (!allow_outside_paths && !io::lies_inside(recording.path, base))
    object.at("file").fail("\"" + recording.file + "\" lies outside the manifest's folder (pass " +
                           "--allow-outside-paths to read it)");
  recording.read = io::read_options_from_json(object, recording.path);
  recording.read.allow_outside_paths = allow_outside_paths;  // a bag folder's metadata.yaml may name other files
  if (object.value().contains("value_column") && io::names_channels(recording.read))
    object.at("value_column")
        .fail(
            "applies to logs that name their own columns; this recording's \"layout\" "
            "names its channels (the signal is the one called \"value\")");
  recording.value_column = object.string_or("value_column", "");
  recording.gyro = names(object, "gyro");
  recording.accel = names(object, "accel");
  if (object.value().contains("exclude")) {
    recording.excluded = object.at("exclude").string();
    if (recording.excluded.empty()) object.at("exclude").fail("is empty: give the reason the recording is left out");
  }
  if (!recording.has_value() && recording.gyro.empty() && recording.accel.empty())
    object.fail(io::names_channels(recording.read) ? "has a layout that names no \"value\" row or column and no "
                                                     "gyro/accel channels"
                                                   : "names neither a value_column nor gyro/accel channels");
  return recording;
}

std::optional<Published> read_published(const Node& object, const NumberText& number_text) {
  object.only_keys({"std", "mean"});
  Published published;
  for (const char* key : {"std", "mean"}) {
    const auto value = object.find(key);
    if (!value) continue;
    const auto text = number_text.find(value->path());
    const long long decimals = text == number_text.end() ? 0 : printed_decimals(text->second);
    if (decimals > max_published_decimals)
      value->fail("is printed with " + std::to_string(decimals) + " decimals; a published figure can be checked to " +
                  "at most " + std::to_string(max_published_decimals) + " (what a double holds)");
    const PublishedFigure figure{value->number(), static_cast<int>(decimals)};
    (std::string(key) == "std" ? published.std : published.mean) = figure;
  }
  return published;
}

// The level's text: a string as written, a number as printed in the file, a boolean as true/false.
std::string level_text(const Node& level, const NumberText& number_text) {
  const auto& value = level.value();
  if (value.is_string()) {
    if (value.get<std::string>().empty()) level.fail("is an empty level");
    return value.get<std::string>();
  }
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_float()) {
    const auto text = number_text.find(level.path());
    return text != number_text.end() ? text->second : value.dump();
  }
  if (value.is_number()) return value.dump();
  level.fail("must be a string, number or boolean level");
}

void read_position(const Node& position, GroupEntry& group, std::set<std::string>& legacy) {
  if (position.value().is_string()) {
    if (!group.placement.empty())
      position.fail("is a name, but the group already has a placement; give [x, y, z] in metres");
    group.placement = position.string();
    legacy.insert("position (a name) -> placement");
    return;
  }
  const auto& value = position.value();
  if (!value.is_array() || value.size() != 3)
    position.fail("must be [x, y, z] in metres (three numbers), not " +
                  (value.is_array() ? std::to_string(value.size()) + " values" : std::string(value.type_name())));
  std::array<double, 3> xyz{};
  for (std::size_t i = 0; i < 3; ++i) {
    xyz[i] = position[i].number();
    if (!std::isfinite(xyz[i])) position[i].fail("must be a finite number (metres)");
  }
  group.position_m = xyz;
}

// The group's identity: placement, position, description and conditions, new keys or legacy ones (recorded in
// `legacy` so the manifest can say what it migrated).
GroupEntry read_group(const Node& object, const NumberText& number_text, std::set<std::string>& legacy) {
  object.only_keys({"placement", "position", "description", "label", "conditions", "motor", "recordings", "published"});
  GroupEntry group;
  group.where = object.path();
  group.placement = object.string_or("placement", "");
  if (const auto position = object.find("position")) read_position(*position, group, legacy);
  if (group.placement.empty()) object.fail("has no \"placement\" (required): the placement's name");
  group.description = object.string_or("description", "");
  if (const auto label = object.find("label")) {
    if (!group.description.empty()) label->fail("and description are both given: give one");
    group.description = label->string();
    legacy.insert("label -> description");
  }
  if (const auto conditions = object.find("conditions")) {
    if (!conditions->value().is_object()) conditions->fail("must be an object of factor: level");
    for (const auto& item : conditions->value().items())
      group.conditions.push_back({item.key(), level_text(conditions->at(item.key()), number_text)});
  }
  if (const auto motor = object.find("motor")) {
    const std::string level = motor->string();
    for (const auto& c : group.conditions)
      if (c.factor == "motor") motor->fail("is also given in conditions");
    if (level.empty()) motor->fail("is an empty level");
    group.conditions.push_back({"motor", level});
    legacy.insert("motor -> conditions.motor");
  }
  return group;
}

void check_replicates(const Node& object, const GroupEntry& group) {
  const std::size_t analysed = group.analysed_recordings();
  const std::size_t excluded = group.recordings.size() - analysed;
  if (analysed < 2)
    object.at("recordings")
        .fail("has " + std::to_string(analysed) + " recording(s)" +
              (excluded ? " once " + std::to_string(excluded) + " excluded are left out" : "") +
              "; a group needs at least two (recordings are the replicates its spread is estimated from)");
}

// Where a group states a factor: conditions.<factor>, or the legacy "motor" key.
Node condition_node(const Node& group, const std::string& factor) {
  if (const auto conditions = group.find("conditions"); conditions && conditions->has(factor))
    return conditions->at(factor);
  return group.at(factor);
}

// Whether some placement is measured at two levels of factor f with every other condition equal.
bool pairable(const Manifest& manifest, std::size_t f) {
  for (const auto& a : manifest.groups)
    for (const auto& b : manifest.groups) {
      if (&a == &b || a.placement != b.placement || a.conditions[f].level == b.conditions[f].level) continue;
      bool others_equal = true;
      for (std::size_t k = 0; k < manifest.factors.size(); ++k)
        others_equal = others_equal && (k == f || a.conditions[k] == b.conditions[k]);
      if (others_equal) return true;
    }
  return false;
}

void settle_pairing(Manifest& manifest, const Node& top) {
  const auto paired = top.find("paired");
  if (!paired) {
    for (std::size_t f = 0; f < manifest.factors.size(); ++f)
      if (pairable(manifest, f)) manifest.paired.push_back(manifest.factors[f].name);
    return;
  }
  manifest.paired_stated = true;
  for (const auto& name : names(top, "paired")) {
    const auto found =
        std::find_if(manifest.factors.begin(), manifest.factors.end(), [&](const Factor& f) { return f.name == name; });
    if (found == manifest.factors.end()) paired->fail("names \"" + name + "\", a condition no group names");
    if (found->levels.size() < 2)
      paired->fail("names \"" + name + "\", which has one level (\"" + found->levels.front() +
                   "\"); a paired comparison needs two levels at the same placement");
    if (!pairable(manifest, static_cast<std::size_t>(found - manifest.factors.begin())))
      paired->fail("names \"" + name +
                   "\", but no placement is measured at two levels of it with the other "
                   "conditions equal");
    manifest.paired.push_back(name);
  }
}

// Factors and their levels across groups, the same factors in every group (sorted into one order), no two
// groups alike, and the paired factors: named ones must have two levels at one placement.
// One function: the design checks depend on each other in this order (factors, then groups, then pairing).
void settle_design(Manifest& manifest, const Node& top) {
  const Node groups = top.at("groups");
  const GroupEntry& first = manifest.groups.front();
  for (const auto& c : first.conditions) manifest.factors.push_back({c.factor, {}});
  for (std::size_t g = 0; g < manifest.groups.size(); ++g) {
    GroupEntry& group = manifest.groups[g];
    std::vector<Condition> ordered;
    for (const auto& factor : manifest.factors) {
      const auto found = std::find_if(group.conditions.begin(), group.conditions.end(),
                                      [&](const Condition& c) { return c.factor == factor.name; });
      if (found == group.conditions.end())
        groups[g].fail("does not name the condition \"" + factor.name + "\", which " + first.where +
                       " does (every group names the same conditions)");
      ordered.push_back(*found);
    }
    if (ordered.size() != group.conditions.size())
      for (const auto& c : group.conditions)
        if (std::none_of(ordered.begin(), ordered.end(), [&](const Condition& o) { return o.factor == c.factor; }))
          condition_node(groups[g], c.factor)
              .fail("is not named by " + first.where + " (every group names the same conditions)");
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
        groups[g].fail("has the same placement and conditions as " + manifest.groups[h].where +
                       " (merge their recordings into one group)");
  settle_pairing(manifest, top);
}

// The study's texts: its name and source, the signal, and the robot and gyro noise a --simulate takes.
void read_study_entries(Manifest& manifest, const Node& top) {
  manifest.name = top.at("name").string();
  manifest.source = top.string_or("source", "");
  manifest.plant = top.string_or("plant", "");
  manifest.gyro_noise = top.string_or("gyro_noise", "");
  if (const auto signal = top.find("signal")) {
    signal->only_keys({"name", "units"});
    manifest.signal_name = signal->string_or("name", "");
    if (manifest.signal_name.empty()) manifest.signal_name = "value";
    manifest.signal_units = signal->string_or("units", "");
  }
}

Manifest read_document(const Node& top, const NumberText& number_text, const std::filesystem::path& path,
                       bool allow_outside_paths) {
  top.only_keys({"schema_version", "name", "source", "signal", "plant", "gyro_noise", "paired", "groups"});
  (void)json_input::schema_version(top, manifest_schema_version, "placement manifest");
  Manifest manifest;
  manifest.path = path;
  const std::filesystem::path base = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  read_study_entries(manifest, top);
  const Node groups = top.at("groups");
  if (!groups.value().is_array() || groups.value().empty()) groups.fail("must be a non-empty array of groups");
  std::set<std::string> legacy;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Node object = groups[g];
    GroupEntry group = read_group(object, number_text, legacy);
    const Node recordings = object.at("recordings");
    if (!recordings.value().is_array()) recordings.fail("must be an array of recordings");
    for (std::size_t r = 0; r < recordings.size(); ++r)
      group.recordings.push_back(read_recording(recordings[r], base, allow_outside_paths));
    check_replicates(object, group);
    if (const auto published = object.find("published")) group.published = read_published(*published, number_text);
    manifest.groups.push_back(std::move(group));
  }
  settle_design(manifest, top);
  if (!legacy.empty()) {
    for (const auto& key : legacy) manifest.migration += (manifest.migration.empty() ? "" : ", ") + key;
    manifest.migration = "legacy keys read as " + manifest.migration;
  }
  return manifest;
}

nlohmann::ordered_json recording_to_json(const RecordingEntry& recording) {
  nlohmann::ordered_json out;
  out["file"] = recording.file;
  io::read_options_to_json(recording.read, out);
  if (!recording.value_column.empty()) out["value_column"] = recording.value_column;
  if (!recording.gyro.empty()) out["gyro"] = recording.gyro;
  if (!recording.accel.empty()) out["accel"] = recording.accel;
  if (!recording.excluded.empty()) out["exclude"] = recording.excluded;
  return out;
}

nlohmann::ordered_json group_to_json(const GroupEntry& group) {
  nlohmann::ordered_json out;
  out["placement"] = group.placement;
  if (group.position_m) out["position"] = *group.position_m;
  if (!group.description.empty()) out["description"] = group.description;
  if (!group.conditions.empty()) {
    nlohmann::ordered_json conditions = nlohmann::ordered_json::object();
    for (const auto& c : group.conditions) conditions[c.factor] = c.level;
    out["conditions"] = conditions;
  }
  out["recordings"] = nlohmann::ordered_json::array();
  for (const auto& recording : group.recordings) out["recordings"].push_back(recording_to_json(recording));
  if (group.published) {
    nlohmann::ordered_json published = nlohmann::ordered_json::object();
    if (group.published->std) published["std"] = group.published->std->value;
    if (group.published->mean) published["mean"] = group.published->mean->value;
    out["published"] = published;
  }
  return out;
}

}  // namespace

std::size_t GroupEntry::analysed_recordings() const {
  return static_cast<std::size_t>(
      std::count_if(recordings.begin(), recordings.end(), [](const RecordingEntry& r) { return r.excluded.empty(); }));
}

bool RecordingEntry::has_value() const {
  if (io::names_channels(read))
    return std::find(read.channel_names.begin(), read.channel_names.end(), "value") != read.channel_names.end();
  return !value_column.empty();
}

std::string RecordingEntry::value_channel() const { return io::names_channels(read) ? "value" : value_column; }

std::string RecordingEntry::variable_or_column() const {
  return io::names_channels(read) ? read.variable : value_column;
}

Manifest parse_manifest(std::string_view json_text, const std::filesystem::path& path, bool allow_outside_paths) {
  const std::string file = path.string();
  NumberText number_text;
  json_input::ParseOptions options;
  options.max_depth = max_depth;
  options.number_text = &number_text;
  const json_input::Document document = json_input::parse(json_text, file, options);
  return read_document(Node(document, file), number_text, path, allow_outside_paths);
}

nlohmann::ordered_json to_json(const Manifest& manifest) {
  nlohmann::ordered_json out;
  out["schema_version"] = manifest_schema_version;
  out["name"] = manifest.name;
  if (!manifest.source.empty()) out["source"] = manifest.source;
  if (manifest.signal_name != "value" || !manifest.signal_units.empty()) {
    out["signal"]["name"] = manifest.signal_name;
    if (!manifest.signal_units.empty()) out["signal"]["units"] = manifest.signal_units;
  }
  if (!manifest.plant.empty()) out["plant"] = manifest.plant;
  if (!manifest.gyro_noise.empty()) out["gyro_noise"] = manifest.gyro_noise;
  if (manifest.paired_stated) out["paired"] = manifest.paired;
  out["groups"] = nlohmann::ordered_json::array();
  for (const auto& group : manifest.groups) out["groups"].push_back(group_to_json(group));
  return out;
}

Manifest read_manifest(const std::filesystem::path& path, bool allow_outside_paths) {
  if (!std::filesystem::is_regular_file(path)) throw IoError("cannot open manifest " + path.string());
  Manifest manifest = parse_manifest(read_file(path), path, allow_outside_paths);
  for (const auto& group : manifest.groups)
    for (const auto& recording : group.recordings) {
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
        const std::string source = r.file + ":" + r.variable_or_column();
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
