// The manifest reader: the accepted format, and a clear error naming the entry for each kind of bad manifest.
#include "imutk/stats/manifest.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <fstream>

#include "imutk/core/error.hpp"
#include "imutk/io/read_options_json.hpp"
#include "imutk/stats/placement_set.hpp"
#include "shared_data.hpp"

namespace imutk::stats {
namespace {

const std::filesystem::path kPath = "/data/study/placements.json";

std::string two_groups(const std::string& extra_recording_key = "", const std::string& published = "") {
  return R"({"name": "Test study", "signal": {"name": "angle", "units": "deg"},
    "groups": [
      {"position": "A", "motor": "enabled", "label": "corner",
       "recordings": [{"file": "d.mat", "variable": "v1", "layout": "rows:time,value"},
                      {"file": "d.mat", "variable": "v2", "layout": "cols:time,value")" +
         extra_recording_key + R"(}])" + published + R"(},
      {"position": "A", "motor": "disabled",
       "recordings": [{"file": "a1.csv", "time_column": "t", "value_column": "angle", "gyro": ["gx", "gy"]},
                      {"file": "sub/a2.csv", "value_column": "angle", "accel": "ax"}]}]})";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The message of the InputError that parsing `text` throws ("" when none).
std::string parse_error(const std::string& text) {
  try {
    parse_manifest(text, kPath);
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), kPath.string());
    return error.what();
  }
  return "";
}

TEST(Manifest, ParsesMatAndTextRecordings) {
  const Manifest m = parse_manifest(two_groups("", R"(, "published": {"std": 0.92, "mean": 44.00})"), kPath);
  EXPECT_EQ(m.name, "Test study");
  EXPECT_EQ(m.signal_name, "angle");
  EXPECT_EQ(m.signal_units, "deg");
  ASSERT_EQ(m.groups.size(), 2u);
  const auto& a = m.groups[0];
  // The legacy keys migrate: position (a name) -> placement, motor -> a condition, label -> description.
  EXPECT_EQ(a.placement, "A");
  EXPECT_EQ(a.conditions, (std::vector<Condition>{{"motor", "enabled"}}));
  EXPECT_EQ(a.description, "corner");
  EXPECT_NE(m.migration.find("motor -> conditions.motor"), std::string::npos) << m.migration;
  EXPECT_EQ(m.paired, (std::vector<std::string>{"motor"}));
  ASSERT_EQ(a.recordings.size(), 2u);
  EXPECT_TRUE(io::names_channels(a.recordings[0].read));  // d.mat is absent: a MAT file by its extension
  EXPECT_EQ(a.recordings[0].path, std::filesystem::path("/data/study/d.mat"));
  EXPECT_EQ(a.recordings[0].read.variable, "v1");
  EXPECT_EQ(a.recordings[0].read.mat_layout, io::MatLayout::rows);
  EXPECT_EQ(a.recordings[1].read.mat_layout, io::MatLayout::cols);
  EXPECT_EQ(a.recordings[0].read.channel_names, (std::vector<std::string>{"time", "value"}));
  EXPECT_EQ(a.recordings[0].value_channel(), "value");
  EXPECT_EQ(a.recordings[1].where, "groups[0].recordings[1]");
  ASSERT_TRUE(a.published && a.published->std && a.published->mean);
  EXPECT_EQ(a.published->std->value, 0.92);
  EXPECT_EQ(a.published->std->decimals, 2);
  EXPECT_EQ(a.published->mean->value, 44.0);
  EXPECT_EQ(a.published->mean->decimals, 2);  // "44.00" as written, not the double's shortest form
  const auto& off = m.groups[1];
  EXPECT_FALSE(off.published);
  EXPECT_FALSE(io::names_channels(off.recordings[0].read));
  EXPECT_EQ(off.recordings[0].read.time_column, "t");
  EXPECT_EQ(off.recordings[0].value_channel(), "angle");
  EXPECT_EQ(off.recordings[0].value_column, "angle");
  EXPECT_EQ(off.recordings[0].gyro, (std::vector<std::string>{"gx", "gy"}));
  EXPECT_EQ(off.recordings[1].accel, (std::vector<std::string>{"ax"}));
  EXPECT_EQ(off.recordings[1].path, std::filesystem::path("/data/study/sub/a2.csv"));
}

TEST(Manifest, PrintedDecimalsSetTheTolerance) {
  const auto decimals = [](const std::string& number) {
    return parse_manifest(two_groups("", R"(, "published": {"mean": )" + number + "}"), kPath)
        .groups[0].published->mean->decimals;
  };
  EXPECT_EQ(decimals("44.0"), 1);
  EXPECT_EQ(decimals("44.4"), 1);
  EXPECT_EQ(decimals("44.190"), 3);
  EXPECT_EQ(decimals("44"), 0);
  EXPECT_EQ(decimals("4.419e1"), 2);
}

TEST(Manifest, UnknownKeyNamesTheEntry) {
  const std::string message = parse_error(two_groups(R"(, "colour": "red")"));
  EXPECT_NE(message.find("unknown key \'groups[0].recordings[1].colour\'"), std::string::npos) << message;
  EXPECT_NE(parse_error(R"({"name": "x", "groups": [], "extra": 1})").find("groups"), std::string::npos);
  const std::string top = parse_error(std::string(two_groups()).insert(1, R"("nmae": "typo", )"));
  EXPECT_NE(top.find("unknown key \'nmae\'"), std::string::npos) << top;
  const std::string nested = parse_error(replaced(two_groups(), R"("units": "deg")", R"("units": "deg", "unit": 1)"));
  EXPECT_NE(nested.find("unknown key \'signal.unit\'"), std::string::npos) << nested;
  const std::string published = parse_error(two_groups("", R"(, "published": {"std": 0.9, "sd": 1})"));
  EXPECT_NE(published.find("unknown key \'groups[0].published.sd\'"), std::string::npos) << published;
}

TEST(Manifest, GroupWithOneRecordingIsAnError) {
  const std::string text = R"({"name": "x", "groups": [
      {"position": "A", "motor": "enabled", "recordings": [{"file": "a.csv", "value_column": "v"},
                                                           {"file": "b.csv", "value_column": "v"}]},
      {"position": "B", "motor": "enabled", "recordings": [{"file": "c.csv", "value_column": "v"}]}]})";
  const std::string message = parse_error(text);
  EXPECT_NE(message.find("'groups[1].recordings' has 1 recording(s)"), std::string::npos) << message;
}

TEST(Manifest, WrongValuesNameTheirEntry) {
  EXPECT_NE(parse_error(two_groups(R"(, "time_column": "t")")).find("'groups[0].recordings[1].time_column' applies"),
            std::string::npos);
  EXPECT_NE(parse_error(two_groups(R"(, "value_column": "v")")).find("'groups[0].recordings[1].value_column' applies"),
            std::string::npos);
  const std::string bad_layout = replaced(two_groups(), "cols:time,value", "diagonal:value");
  EXPECT_NE(parse_error(bad_layout).find("'groups[0].recordings[1].layout' expected"), std::string::npos);
  // A condition's level is free text: "off" is as good as "disabled".
  EXPECT_EQ(parse_error(replaced(two_groups(), "disabled", "off")), "");
  const std::string no_value =
      replaced(two_groups(), R"("value_column": "angle", "accel": "ax")", R"("time_column": "t")");
  EXPECT_NE(parse_error(no_value).find("'groups[1].recordings[1]' names neither"), std::string::npos);
  EXPECT_NE(parse_error(R"({"groups": []})").find("missing key 'name'"), std::string::npos);
  EXPECT_NE(parse_error(two_groups("", R"(, "published": {"std": "0.9"})"))
                .find("'groups[0].published.std' must be a "
                      "number"),
            std::string::npos);
}

TEST(Manifest, DuplicateKeysAndSyntaxErrors) {
  EXPECT_NE(parse_error(R"({"name": "a", "name": "b", "groups": []})").find("key 'name' appears twice"),
            std::string::npos);
  try {
    parse_manifest("{\"name\": \"a\",\n  \"groups\": [,]}", kPath);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 2u);
  }
}

TEST(Manifest, MissingFileNamesTheEntry) {
  test::TempDir dir;
  {
    std::ofstream(dir / "m.json") << two_groups();
  }
  try {
    read_manifest(dir / "m.json");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("groups[0].recordings[0].file: no such file"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(read_manifest(dir / "absent.json"), IoError);
}

// Issue 21: a manifest recording "../../../../../etc/shadow" was read. Every recording must lie inside the
// manifest's folder, `..`, absolute paths and symbolic links resolved first, unless the user allows it.
TEST(Manifest, RecordingsOutsideTheFolderAreRefusedUnlessAllowed) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "study" / "sub");
  for (const char* name : {"study/d.mat", "study/a1.csv", "study/sub/a2.csv", "outside.csv"})
    std::ofstream(dir / name) << "t,angle\n";
  const auto refusal = [&](const std::string& manifest) {
    std::ofstream(dir / "study" / "m.json") << manifest;
    try {
      (void)read_manifest(dir / "study" / "m.json");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal(two_groups()), "");
  const std::string up = refusal(replaced(two_groups(), "sub/a2.csv", "../outside.csv"));
  EXPECT_NE(up.find("'groups[1].recordings[1].file' \"../outside.csv\" lies outside the manifest's folder"),
            std::string::npos)
      << up;
  EXPECT_NE(up.find("--allow-outside-paths"), std::string::npos) << up;
  EXPECT_NE(refusal(replaced(two_groups(), "sub/a2.csv", (dir / "outside.csv").string())).find("outside"),
            std::string::npos);
  EXPECT_EQ(refusal(replaced(two_groups(), "sub/a2.csv", (dir / "study" / "sub" / "a2.csv").string())), "");
  EXPECT_EQ(refusal(replaced(two_groups(), "sub/a2.csv", "sub/../sub/a2.csv")), "");
  std::filesystem::create_symlink(dir / "outside.csv", dir / "study" / "link.csv");
  EXPECT_NE(refusal(replaced(two_groups(), "sub/a2.csv", "link.csv")).find("outside"), std::string::npos);
  std::ofstream(dir / "study" / "m.json") << replaced(two_groups(), "sub/a2.csv", "../outside.csv");
  EXPECT_EQ(read_manifest(dir / "study" / "m.json", true).groups[1].recordings[1].path,
            dir / "study" / "../outside.csv");
}

// Files without schema_version are version 1 (every manifest written before versions were recorded).
TEST(Manifest, SchemaVersion) {
  const std::string versioned = std::string(two_groups()).insert(1, R"("schema_version": 1, )");
  EXPECT_EQ(parse_error(versioned), "");
  const std::string newer = parse_error(std::string(two_groups()).insert(1, R"("schema_version": 2, )"));
  EXPECT_NE(newer.find("'schema_version' is 2: this placement manifest file is newer"), std::string::npos) << newer;
  EXPECT_NE(parse_error(std::string(two_groups()).insert(1, R"("schema_version": "1", )")).find("whole number"),
            std::string::npos);
}

// The newest writer's output reads back as the same manifest, the legacy keys written under their new names.
TEST(Manifest, WritesWhatItReads) {
  const std::string text = replaced(two_groups("", R"(, "published": {"std": 0.92, "mean": 44.25})"),
                                    R"("position": "A", "motor": "disabled")",
                                    R"("placement": "A", "position": [0.08, 0, -0.5], "motor": "disabled")");
  const Manifest legacy = parse_manifest(text, kPath);
  EXPECT_FALSE(legacy.migration.empty());
  const nlohmann::ordered_json written = to_json(legacy);
  EXPECT_EQ(written.at("schema_version"), manifest_schema_version);
  const Manifest back = parse_manifest(written.dump(2), kPath);
  EXPECT_EQ(back.migration, "");
  EXPECT_EQ(to_json(back), written);
  EXPECT_EQ(back.groups[0].placement, "A");
  EXPECT_EQ(back.groups[0].description, "corner");
  EXPECT_EQ(back.groups[1].conditions, (std::vector<Condition>{{"motor", "disabled"}}));
  EXPECT_EQ(back.groups[1].position_m, (std::array<double, 3>{0.08, 0.0, -0.5}));
  EXPECT_EQ(back.groups[0].published->mean->decimals, 2);
  EXPECT_EQ(back.groups[1].recordings[0].gyro, (std::vector<std::string>{"gx", "gy"}));
  EXPECT_EQ(back.groups[0].recordings[1].read.mat_layout, io::MatLayout::cols);
  EXPECT_EQ(back.paired, (std::vector<std::string>{"motor"}));
  EXPECT_FALSE(written.contains("paired"));  // inferred, so not written
  // A number level keeps its printed text ("40.50"), written back as that text.
  const std::string numbered = replaced(replaced(text, R"("motor": "enabled")", R"("conditions": {"t": 40.50})"),
                                        R"("motor": "disabled")", R"("conditions": {"t": 25})");
  const Manifest levels = parse_manifest(numbered, kPath);
  EXPECT_EQ(levels.groups[0].conditions, (std::vector<Condition>{{"t", "40.50"}}));
  EXPECT_EQ(to_json(levels).at("groups")[0].at("conditions").at("t"), "40.50");
  EXPECT_EQ(parse_manifest(to_json(levels).dump(), kPath).groups[1].conditions, (std::vector<Condition>{{"t", "25"}}));
}

TEST(Manifest, Slug) {
  EXPECT_EQ(slug("Reaction-wheel cube: stationary IMU angle"), "reaction-wheel-cube-stationary-imu-angle");
  EXPECT_EQ(slug("  ::  "), "placements");
}

// Writes a real 2-D double matrix to a MAT file (v5) for the loader tests.
void write_matrix(const std::filesystem::path& path, const std::string& name, std::size_t rows, std::size_t cols) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  std::vector<double> data(rows * cols);
  for (std::size_t c = 0; c < cols; ++c)
    for (std::size_t r = 0; r < rows; ++r) data[c * rows + r] = r == 0 ? 0.01 * static_cast<double>(c) : 44.0 + 0.1 * static_cast<double>(c % 3);
  std::size_t dims[2] = {rows, cols};
  matvar_t* var = Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
  ASSERT_NE(var, nullptr);
  ASSERT_EQ(Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(var);
  Mat_Close(mat);
}

std::string load_error(const std::filesystem::path& manifest) {
  try {
    load_placement_set(read_manifest(manifest));
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(PlacementSet, MissingVariableAndWrongShapeNameTheEntry) {
  test::TempDir dir;
  write_matrix(dir / "d.mat", "v1", 2, 100);
  const std::string manifest = R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [
      {"file": "d.mat", "variable": "v1", "layout": "rows:time,value"},
      {"file": "d.mat", "variable": "v1", "layout": "cols:time,value"},
      {"file": "d.mat", "variable": "nope", "layout": "rows:time,value"}]}]})";
  {
    std::ofstream(dir / "m.json") << manifest;
  }
  const std::string shape = load_error(dir / "m.json");
  EXPECT_NE(shape.find("groups[0].recordings[1].layout: \"v1\" is 2x100 but the layout names 2 columns"),
            std::string::npos)
      << shape;
  const std::string missing = replaced(manifest, "cols", "rows");
  {
    std::ofstream(dir / "m.json") << missing;
  }
  const std::string variable = load_error(dir / "m.json");
  EXPECT_NE(variable.find("groups[0].recordings[2].variable: no variable \"nope\""), std::string::npos) << variable;
}

// Which keys a recording takes follows what the file is (io's probe of its first bytes), not its name.
TEST(PlacementSet, MatFileNamedCsvIsReadAsMat) {
  test::TempDir dir;
  write_matrix(dir / "d.csv", "v1", 2, 300);
  std::ofstream(dir / "m.json") << R"({"name": "x", "groups": [
      {"placement": "A", "recordings": [{"file": "d.csv", "variable": "v1", "layout": "rows:time,value"},
                                        {"file": "d.csv", "variable": "v1", "layout": "rows:time,value"}]},
      {"placement": "B", "recordings": [{"file": "d.csv", "variable": "v1", "layout": "rows:time,value"},
                                        {"file": "d.csv", "variable": "v1", "layout": "rows:time,value"}]}]})";
  const PlacementSet set = load_placement_set(read_manifest(dir / "m.json"));
  EXPECT_EQ(set.groups[1].recordings[1].values.size(), 300u);
  EXPECT_EQ(set.groups[1].recordings[1].source, "d.csv:v1");
  std::ofstream(dir / "m.json") << R"({"name": "x", "groups": [{"placement": "A", "recordings": [
      {"file": "d.csv", "time_column": "t", "value_column": "angle"}]}]})";
  try {
    (void)read_manifest(dir / "m.json");
    FAIL() << "a text key on a MAT file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'groups[0].recordings[0].time_column' applies to text"),
              std::string::npos)
        << error.what();
  }
}

TEST(PlacementSet, ReadsMatRowsAndTextColumns) {
  test::TempDir dir;
  write_matrix(dir / "d.mat", "v1", 2, 300);
  {
    std::ofstream csv(dir / "a.csv");
    csv << "t,angle\n";
    for (int i = 0; i < 200; ++i) csv << 0.005 * i << "," << (i % 2 ? 1.5 : 0.5) << "\n";
  }
  {
    std::ofstream(dir / "m.json") << R"({"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [
      {"file": "d.mat", "variable": "v1", "layout": "rows:time,value"},
      {"file": "a.csv", "time_column": "t", "value_column": "angle"}]},
      {"placement": "B", "conditions": {"motor": "enabled"}, "recordings": [{"file": "a.csv", "value_column": "angle"},
                                        {"file": "a.csv", "value_column": "angle"}]}]})";
  }
  const PlacementSet set = load_placement_set(read_manifest(dir / "m.json"));
  ASSERT_EQ(set.groups.size(), 2u);
  const auto& r = set.groups[0].recordings;
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].values.size(), 300u);
  EXPECT_NEAR(r[0].rate_hz, 100.0, 1e-6);
  EXPECT_DOUBLE_EQ(r[0].values[1], 44.1);
  EXPECT_EQ(r[0].source, "d.mat:v1");
  EXPECT_EQ(r[1].values.size(), 200u);
  EXPECT_NEAR(r[1].rate_hz, 200.0, 1e-6);
  EXPECT_EQ(r[1].values[1], 1.5);
}


// Findings 2, 3 and 14 of issue 13: exponents beyond int (signed overflow in the decimal count, std::stoi throwing
// "stoi", and a precision of INT_MAX later handed to "%.*f") are refused as input errors naming the entry.
TEST(ManifestHardening, HugeExponentsInPublishedFiguresAreInputErrors) {
  for (const std::string number : {"0.5e-2147483648", "0e-2147483647", "1.5e-99999999999999999999", "1e-17"}) {
    const std::string message = parse_error(two_groups("", R"(, "published": {"std": )" + number + "}"));
    EXPECT_NE(message.find("'groups[0].published.std' is printed with"), std::string::npos)
        << number << ": " << message;
    EXPECT_NE(message.find("at most 16"), std::string::npos) << message;
  }
  // A positive exponent beyond a double is a number overflow (refused by the JSON parser); large ones that fit
  // mean no decimals, as before.
  EXPECT_NE(parse_error(two_groups("", R"(, "published": {"std": 0.5e2147483648})")).find("number overflow"),
            std::string::npos);
  const auto decimals = [](const std::string& number) {
    return parse_manifest(two_groups("", R"(, "published": {"std": )" + number + "}"), kPath)
        .groups[0].published->std->decimals;
  };
  EXPECT_EQ(decimals("0.5e300"), 0);
  EXPECT_EQ(decimals("1.25e-14"), 16);
}

// Finding 7: a manifest nested 100k levels cost memory in the square of its depth; now refused at 32 levels.
TEST(ManifestHardening, DeepNestingIsRefusedNamingTheLimit) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string message = parse_error(deep);
  EXPECT_NE(message.find("nested deeper than 32 levels"), std::string::npos) << message;
  const std::string objects = R"({"name": )" + std::string(50, '[') + std::string(50, ']') + "}";
  EXPECT_NE(parse_error(objects).find("name[0][0]"), std::string::npos) << parse_error(objects);
}

// Finding 9: an object with 300k keys took minutes (a linear key search per key); with logarithmic look-ups it
// takes about a second (not timed here: the suite's run time shows a regression).
TEST(ManifestHardening, ObjectWithManyKeys) {
  std::string text = R"({"name": "x")";
  for (int i = 0; i < 300000; ++i) text += ",\"k" + std::to_string(i) + "\":" + std::to_string(i);
  text += "}";
  const std::string message = parse_error(text);
  EXPECT_NE(message.find("unknown key \'k0\'"), std::string::npos) << message.substr(0, 200);
  // A duplicate among many keys is still found.
  EXPECT_NE(parse_error(R"({"k1": 1, "k2": 2, "k1": 3})").find("key 'k1' appears twice"), std::string::npos);
}

}  // namespace
}  // namespace imutk::stats
