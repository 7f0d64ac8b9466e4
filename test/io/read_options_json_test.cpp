// A log's reading options from a JSON object: the keys each format takes, decided by io's probe, and the check
// of a MAT file's variable and shape before decoding.
#include "imutk/io/read_options_json.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <fstream>

#include "imutk/core/error.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

// A real 2-D double matrix `rows` x `cols` in a MAT (v5) file, whatever the file's name.
void write_matrix(const std::filesystem::path& path, const std::string& name, std::size_t rows, std::size_t cols) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  std::vector<double> data(rows * cols, 1.0);
  std::size_t dims[2] = {rows, cols};
  matvar_t* var = Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
  ASSERT_NE(var, nullptr);
  ASSERT_EQ(Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(var);
  Mat_Close(mat);
}

// The options `object` gives for `log`, or the InputError's message.
std::string error_of(const std::string& object, const std::filesystem::path& log) {
  const json_input::Document document = json_input::parse(object, "m.json");
  try {
    (void)read_options_from_json(json_input::Node(document, "m.json").at("r"), log);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

ReadOptions options_of(const std::string& object, const std::filesystem::path& log) {
  const json_input::Document document = json_input::parse(object, "m.json");
  return read_options_from_json(json_input::Node(document, "m.json").at("r"), log);
}

TEST(ReadOptionsJson, MatKeysByContentNotByName) {
  test::TempDir dir;
  write_matrix(dir / "really_mat.csv", "v", 2, 50);
  const ReadOptions mat =
      options_of(R"({"r": {"variable": "v", "layout": "rows:time,value", "rate_hz": 10}})", dir / "really_mat.csv");
  EXPECT_TRUE(names_channels(mat));
  EXPECT_EQ(mat.variable, "v");
  EXPECT_EQ(mat.mat_layout, MatLayout::rows);
  EXPECT_EQ(mat.channel_names, (std::vector<std::string>{"time", "value"}));
  EXPECT_EQ(mat.time_column, "time");
  EXPECT_EQ(mat.rate_hz, 10.0);
  // The first bytes decide: a MAT file named .csv refuses a text key, naming the format it is read as.
  const std::string text_key = error_of(R"({"r": {"time_column": "t"}})", dir / "really_mat.csv");
  EXPECT_NE(text_key.find("'r.time_column' applies to text"), std::string::npos) << text_key;
  EXPECT_NE(text_key.find("really_mat.csv is read as a MAT file"), std::string::npos) << text_key;
  // Without a layout: the shorter side holds time and value; without "time" there is no time row.
  const ReadOptions detect = options_of(R"({"r": {}})", dir / "really_mat.csv");
  EXPECT_EQ(detect.mat_layout, MatLayout::detect);
  EXPECT_EQ(detect.channel_names, (std::vector<std::string>{"time", "value"}));
  EXPECT_EQ(options_of(R"({"r": {"layout": "cols:value"}})", dir / "really_mat.csv").time_column, "none");
}

TEST(ReadOptionsJson, TextKeysAndRefusals) {
  test::TempDir dir;
  std::ofstream(dir / "a.csv") << "t,angle\n0,1\n";
  const ReadOptions text = options_of(R"({"r": {"time_column": "t", "topic": "/imu"}})", dir / "a.csv");
  EXPECT_FALSE(names_channels(text));
  EXPECT_EQ(text.time_column, "t");
  EXPECT_EQ(text.topic, "/imu");
  EXPECT_NE(error_of(R"({"r": {"layout": "rows:value"}})", dir / "a.csv").find("'r.layout' applies to MAT files"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"r": {"rate_hz": 0}})", dir / "a.csv").find("'r.rate_hz' must be positive"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"r": {"rate_hz": "fast"}})", dir / "a.csv").find("'r.rate_hz' must be a number"),
            std::string::npos);
  // A file that is not there (yet) is told by its extension, as read_log would.
  const std::string layout = error_of(R"({"r": {"layout": "diagonal:value"}})", dir / "absent.MAT");
  EXPECT_NE(layout.find("'r.layout' expected \"rows:"), std::string::npos) << layout;
  EXPECT_NE(error_of(R"({"r": {"layout": "rows:a,,b"}})", dir / "x.mat").find("empty name"), std::string::npos);
  EXPECT_NE(error_of(R"({"r": {"layout": "rows:a,a"}})", dir / "x.mat").find("names \"a\" twice"), std::string::npos);
}

TEST(ReadOptionsJson, WritesTheKeysBack) {
  test::TempDir dir;
  write_matrix(dir / "d.mat", "v", 3, 50);
  std::ofstream(dir / "a.csv") << "t,angle\n0,1\n";
  for (const auto& [object, log] :
       {std::pair{std::string(R"({"rate_hz":5.0,"variable":"v","layout":"cols:a,b,c"})"), dir / "d.mat"},
        std::pair{std::string(R"({"time_column":"t","message":"sensor_gyro:1"})"), dir / "a.csv"},
        std::pair{std::string("{}"), dir / "d.mat"}}) {
    const ReadOptions options = options_of(R"({"r": )" + object + "}", log);
    nlohmann::ordered_json written = nlohmann::ordered_json::object();
    read_options_to_json(options, written);
    EXPECT_EQ(written.dump(), object);
  }
}

TEST(ReadOptionsJson, MatVariableAndShapeNameTheirKey) {
  test::TempDir dir;
  write_matrix(dir / "d.mat", "v1", 2, 100);
  const auto mismatch = [&](const std::string& object) {
    const auto found = check_read_options(options_of(R"({"r": )" + object + "}", dir / "d.mat"), dir / "d.mat");
    return found ? found->key + ": " + found->problem : std::string();
  };
  EXPECT_EQ(mismatch(R"({"variable": "v1", "layout": "rows:time,value"})"), "");
  EXPECT_EQ(mismatch(R"({"variable": "v1", "layout": "cols:time,value"})"),
            "layout: \"v1\" is 2x100 but the layout names 2 columns (time,value)");
  EXPECT_EQ(mismatch(R"({"variable": "nope"})"), "variable: no variable \"nope\" in d.mat");
  EXPECT_EQ(mismatch(R"({"layout": "rows:time,value,other"})"),
            "layout: \"v1\" is 2x100 but the layout names 3 rows (time,value,other)");
  std::ofstream(dir / "a.csv") << "t,angle\n0,1\n";
  EXPECT_FALSE(check_read_options(options_of(R"({"r": {}})", dir / "a.csv"), dir / "a.csv"));  // nothing to check
}

}  // namespace
}  // namespace imutk::io
