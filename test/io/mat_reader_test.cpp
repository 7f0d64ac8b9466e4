#include <gtest/gtest.h>
#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>

#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "shared_data.hpp"

namespace imutk::io {
namespace {

// Fixtures written with matio's own API, in either file version.
class MatFixture {
 public:
  MatFixture(const std::filesystem::path& path, mat_ft version) : mat_(Mat_CreateVer(path.c_str(), nullptr, version)) {
    if (mat_ == nullptr) throw std::runtime_error("cannot create " + path.string());
  }
  ~MatFixture() { Mat_Close(mat_); }
  MatFixture(const MatFixture&) = delete;
  MatFixture& operator=(const MatFixture&) = delete;

  template <typename T>
  void add(const char* name, std::size_t rows, std::size_t cols, std::vector<T> data, matio_classes type,
           matio_types storage) {
    std::size_t dims[2] = {rows, cols};
    add_var(Mat_VarCreate(name, type, storage, 2, dims, data.data(), 0));
  }
  void add_doubles(const char* name, std::size_t rows, std::size_t cols, std::vector<double> data) {
    add(name, rows, cols, std::move(data), MAT_C_DOUBLE, MAT_T_DOUBLE);
  }
  void add_var(matvar_t* var) {
    ASSERT_NE(var, nullptr);
    ASSERT_EQ(Mat_VarWrite(mat_, var, MAT_COMPRESSION_NONE), 0);
    Mat_VarFree(var);
  }

 private:
  mat_t* mat_;
};

ReadOptions small() {
  ReadOptions options;
  options.min_samples = 2;
  return options;
}

InputError mat_error(const std::filesystem::path& path, const ReadOptions& options = small()) {
  try {
    (void)read_mat(path, options);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return InputError("none");
}

// Matrix 2 x n in column-major order: row 0 = time (100 Hz), row 1 = value k.
std::vector<double> time_value_rows(std::size_t n) {
  std::vector<double> data(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    data[2 * k] = 0.01 * static_cast<double>(k);
    data[2 * k + 1] = static_cast<double>(k);
  }
  return data;
}

class MatVersions : public ::testing::TestWithParam<mat_ft> {
 protected:
  test::TempDir dir_;
  std::filesystem::path path_ = dir_ / "log.mat";
};

TEST_P(MatVersions, VectorIsOneChannelNamedAfterVariable) {
  {
    MatFixture mat(path_, GetParam());
    mat.add_doubles("gyro", 1, 40, std::vector<double>(40, 0.25));
  }
  ReadOptions options = small();
  options.rate_hz = 50.0;
  const auto log = read_mat(path_, options);
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.channels[0].name, "gyro");
  EXPECT_EQ(log.samples(), 40u);
  EXPECT_EQ(log.channels[0].samples[39], 0.25);
  EXPECT_EQ(log.rate_hz, 50.0);
  EXPECT_FALSE(log.timing.has_time);
  EXPECT_EQ(log.source, path_.string());
}

TEST_P(MatVersions, MatrixLayoutsDetectedOrStated) {
  {
    MatFixture mat(path_, GetParam());
    mat.add_doubles("rows", 2, 30, time_value_rows(30));
    std::vector<double> cols(90);  // 30 x 3, channels as columns
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t s = 0; s < 30; ++s) cols[s + 30 * c] = 100.0 * static_cast<double>(c) + static_cast<double>(s);
    mat.add_doubles("cols", 30, 3, cols);
  }
  ReadOptions options = small();
  options.variable = "cols";
  const auto by_cols = read_mat(path_, options);
  ASSERT_EQ(by_cols.channels.size(), 3u);
  EXPECT_EQ(by_cols.channels[0].name, "c1");
  EXPECT_EQ(by_cols.channels[2].samples[5], 205.0);
  EXPECT_EQ(by_cols.samples(), 30u);

  options.variable = "rows";
  options.channel_names = {"time", "value"};
  options.time_column = "time";
  const auto by_rows = read_mat(path_, options);
  ASSERT_EQ(by_rows.channels.size(), 1u);
  EXPECT_EQ(by_rows.channels[0].name, "value");
  EXPECT_EQ(by_rows.channels[0].samples[29], 29.0);
  EXPECT_NEAR(by_rows.rate_hz, 100.0, 1e-9);
  options.time_column.clear();  // "time" is found by name as well
  EXPECT_NEAR(read_mat(path_, options).rate_hz, 100.0, 1e-9);

  options.channel_names.clear();
  options.time_column = "none";
  options.mat_layout = MatLayout::cols;  // stated against the shape: 30 "channels" of 2 samples
  options.min_samples = 1;
  EXPECT_EQ(read_mat(path_, options).channels.size(), 30u);
  options.channel_names = {"a", "b", "c"};
  options.mat_layout = MatLayout::rows;
  EXPECT_NE(mat_error(path_, options).problem().find("3 channel names"), std::string::npos);
}

TEST_P(MatVersions, IntegerCountsScaledAndSeparateTimeVariable) {
  {
    MatFixture mat(path_, GetParam());
    std::vector<std::int16_t> counts(100);
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = static_cast<std::int16_t>(static_cast<int>(i) - 50);
    mat.add("GyroData", 1, 100, counts, MAT_C_INT16, MAT_T_INT16);
    std::vector<double> time(100);
    for (std::size_t i = 0; i < time.size(); ++i) time[i] = 10.0 + static_cast<double>(i) / 95.0;
    mat.add_doubles("time", 1, 100, time);
    mat.add_doubles("bias", 1, 1, {-0.5});
  }
  ReadOptions options = small();
  options.variable = "GyroData";
  options.scale = 0.00875;
  options.units = "deg/s";
  const auto log = read_mat(path_, options);  // "time" found beside it: same length, a time name
  ASSERT_EQ(log.samples(), 100u);
  EXPECT_EQ(log.channels[0].samples[0], -50 * 0.00875);
  EXPECT_EQ(log.channels[0].units, "deg/s");
  EXPECT_NEAR(log.rate_hz, 95.0, 1e-9);
  EXPECT_NEAR(log.time_s.front(), 0.0, 0.0);
  options.time_column = "none";
  options.rate_hz = 95.0;
  EXPECT_FALSE(read_mat(path_, options).timing.has_time);
  options.time_column = "bias";  // one element for 100 samples
  EXPECT_NE(mat_error(path_, options).problem().find("1 elements"), std::string::npos);
  options.time_column = "clock";
  EXPECT_NE(mat_error(path_, options).problem().find("neither"), std::string::npos);
}

TEST_P(MatVersions, OtherIntegerAndSingleClasses) {
  {
    MatFixture mat(path_, GetParam());
    mat.add("u8", 1, 20, std::vector<std::uint8_t>(20, 200), MAT_C_UINT8, MAT_T_UINT8);
    mat.add("i32", 20, 1, std::vector<std::int32_t>(20, -70000), MAT_C_INT32, MAT_T_INT32);
    mat.add("f32", 1, 20, std::vector<float>(20, 0.5f), MAT_C_SINGLE, MAT_T_SINGLE);
  }
  ReadOptions options = small();
  options.variable = "u8";
  EXPECT_EQ(read_mat(path_, options).channels[0].samples[3], 200.0);
  options.variable = "i32";
  EXPECT_EQ(read_mat(path_, options).channels[0].samples[3], -70000.0);
  options.variable = "f32";
  EXPECT_EQ(read_mat(path_, options).channels[0].samples[3], 0.5);
}

TEST_P(MatVersions, BadVariables) {
  {
    MatFixture mat(path_, GetParam());
    mat.add_doubles("good", 1, 20, std::vector<double>(20, 1.0));
    std::vector<double> with_nan(20, 1.0);
    with_nan[7] = std::nan("");
    mat.add_doubles("nan", 1, 20, with_nan);
    mat.add_doubles("empty", 0, 0, {});
    mat.add_doubles("square", 3, 3, std::vector<double>(9, 1.0));
    std::string text = "hello";
    std::size_t dims[2] = {1, text.size()};
    mat.add_var(Mat_VarCreate("text", MAT_C_CHAR, MAT_T_UINT8, 2, dims, text.data(), 0));
    const char* fields[] = {"a"};
    std::size_t one[2] = {1, 1};
    matvar_t* record = Mat_VarCreateStruct("record", 2, one, fields, 1);
    std::size_t field_dims[2] = {1, 1};
    double value = 1.0;
    Mat_VarSetStructFieldByName(record, "a", 0, Mat_VarCreate("a", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, field_dims, &value, 0));
    mat.add_var(record);
    matvar_t* cells[1] = {Mat_VarCreate("c", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, field_dims, &value, 0)};
    mat.add_var(Mat_VarCreate("cells", MAT_C_CELL, MAT_T_CELL, 2, one, cells, 0));
  }
  ReadOptions options = small();
  const auto ambiguous = mat_error(path_, options);
  EXPECT_NE(ambiguous.problem().find("good"), std::string::npos) << ambiguous.what();
  options.variable = "missing";
  const auto missing = mat_error(path_, options);
  EXPECT_NE(missing.problem().find("'missing' not found"), std::string::npos) << missing.what();
  for (const char* name : {"good", "nan", "empty", "square", "text", "record", "cells"})
    EXPECT_NE(missing.problem().find(name), std::string::npos) << missing.what();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"nan", "finite"}, {"empty", "empty"}, {"square", "square"},
      {"text", "char"}, {"record", "struct"}, {"cells", "cell"}};
  for (const auto& [variable, expected] : cases) {
    options.variable = variable;
    const auto error = mat_error(path_, options);
    EXPECT_EQ(error.file(), path_.string());
    EXPECT_NE(error.problem().find(expected), std::string::npos) << variable << ": " << error.what();
  }
  options.variable = "good";
  options.columns = {"x"};
  EXPECT_NE(mat_error(path_, options).problem().find("'x' not found"), std::string::npos);
  options.columns.clear();
  options.min_samples = 21;
  EXPECT_NE(mat_error(path_, options).problem().find("only 20"), std::string::npos);
}

TEST_P(MatVersions, TruncatedFileIsInputError) {
  {
    MatFixture mat(path_, GetParam());
    std::vector<double> data(4000);
    std::iota(data.begin(), data.end(), 0.0);
    mat.add_doubles("big", 1, data.size(), data);
  }
  const auto size = std::filesystem::file_size(path_);
  std::filesystem::resize_file(path_, size / 2);
  ReadOptions options = small();
  options.variable = "big";
  const auto error = mat_error(path_, options);
  EXPECT_EQ(error.file(), path_.string());
}

// The same table as a CSV and as a MATLAB matrix with stated channel names: every column rule (time found by
// name, its unit from the name's suffix, --columns order, a column selected twice, a scale for no column) gives the
// same log or the same kind of error.
TEST_P(MatVersions, ChannelsFollowTheTextReadersColumnRules) {
  constexpr std::size_t rows = 40;
  std::vector<double> matrix(rows * 3);  // column-major: time in ms at 50 Hz, then two channels
  const std::filesystem::path csv = dir_ / "log.csv";
  {
    std::ofstream text(csv);
    text << "time_ms,gx,gy\n";
    for (std::size_t s = 0; s < rows; ++s) {
      const double k = static_cast<double>(s);
      matrix[s] = 20.0 * k;
      matrix[s + rows] = 0.5 * k;
      matrix[s + 2 * rows] = -k;
      text << matrix[s] << ',' << matrix[s + rows] << ',' << matrix[s + 2 * rows] << '\n';
    }
    MatFixture mat(path_, GetParam());
    mat.add_doubles("imu", rows, 3, matrix);
  }
  const auto with = [](auto change) {
    ReadOptions options = small();
    options.channel_names = {"time_ms", "gx", "gy"};
    change(options);
    return options;
  };
  const auto same_log = [&](const ReadOptions& options) {
    const ImuLog from_mat = read_mat(path_, options);
    const ImuLog from_text = read_text(csv, options);
    EXPECT_EQ(from_mat.time_s, from_text.time_s);
    EXPECT_EQ(from_mat.rate_hz, from_text.rate_hz);
    EXPECT_EQ(from_mat.channels.size(), from_text.channels.size());
    for (std::size_t c = 0; c < std::min(from_mat.channels.size(), from_text.channels.size()); ++c) {
      EXPECT_EQ(from_mat.channels[c].name, from_text.channels[c].name);
      EXPECT_EQ(from_mat.channels[c].samples, from_text.channels[c].samples);
    }
    return from_mat;
  };

  const ImuLog found = same_log(with([](ReadOptions&) {}));
  EXPECT_NEAR(found.rate_hz, 50.0, 1e-9);  // "time_ms" is a time in milliseconds in both
  ASSERT_EQ(found.channels.size(), 2u);
  const ImuLog reordered = same_log(with([](ReadOptions& o) { o.columns = {"gy", "gx"}; }));
  EXPECT_EQ(reordered.channels.front().name, "gy");
  same_log(with([](ReadOptions& o) { o.time_column = "#time_ms"; }));
  same_log(with([](ReadOptions& o) { o.time_unit = TimeUnit::s; }));
  EXPECT_EQ(same_log(with([](ReadOptions& o) { o.time_column = "none"; o.rate_hz = 50; })).channels.size(), 3u);

  const ReadOptions twice = with([](ReadOptions& o) { o.columns = {"gx", "gx"}; });
  EXPECT_THROW((void)read_mat(path_, twice), UsageError);
  EXPECT_THROW((void)read_text(csv, twice), UsageError);
  for (const auto& options : {with([](ReadOptions& o) { o.channel_scale["gz"] = 2.0; }),
                              with([](ReadOptions& o) { o.columns = {"gz"}; })}) {
    EXPECT_NE(mat_error(path_, options).problem().find("gx, gy"), std::string::npos);
    EXPECT_THROW((void)read_text(csv, options), InputError);
  }
}

INSTANTIATE_TEST_SUITE_P(Versions, MatVersions, ::testing::Values(MAT_FT_MAT5, MAT_FT_MAT73),
                         [](const auto& version) { return version.param == MAT_FT_MAT5 ? "v5" : "v73"; });

TEST(MatReader, NotAMatFileAndMissingFile) {
  test::TempDir dir;
  std::ofstream(dir / "fake.mat") << "t,x\n0,1\n";
  EXPECT_NE(mat_error(dir / "fake.mat").problem().find("not a MATLAB"), std::string::npos);
  std::ofstream(dir / "zero.mat").close();
  EXPECT_THROW((void)read_mat(dir / "zero.mat"), InputError);
  EXPECT_THROW((void)read_mat(dir / "absent.mat"), IoError);
}

TEST(MatReader, ThesisPlacementRecording) {
  IMUTK_REQUIRE_SHARED(path, "thesis/dadots.mat");
  ReadOptions options;
  options.variable = "sparvektor1";
  options.channel_names = {"time", "value"};
  options.time_column = "time";
  options.units = "deg";
  const auto log = read_mat(path, options);
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.channels[0].name, "value");
  EXPECT_EQ(log.samples(), 2200u);
  EXPECT_NEAR(log.rate_hz, 304.0, 2.0);                 // about 3.286 ms steps
  EXPECT_NEAR(log.timing.median_step_s, 3.286e-3, 2e-5);
  EXPECT_NEAR(log.duration_s(), 7.2, 0.1);
  const double mean = std::accumulate(log.channels[0].samples.begin(), log.channels[0].samples.end(), 0.0) / 2200;
  EXPECT_GT(mean, 43.0);  // tilt of a cube standing on a face, about 44-45 degrees
  EXPECT_LT(mean, 46.0);
}

TEST(MatReader, ThesisGyroReadings) {
  IMUTK_REQUIRE_SHARED(path, "thesis/Gyroreadings.mat");
  ReadOptions options;
  options.variable = "GyroData";
  options.time_column = "time";
  const auto log = read_mat(path, options);
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.samples(), 17100u);
  EXPECT_NEAR(log.rate_hz, 95.0, 1e-6);
  EXPECT_EQ(log.timing.gaps, 0u);
  const auto& counts = log.channels[0].samples;
  EXPECT_NEAR(std::accumulate(counts.begin(), counts.end(), 0.0) / 17100.0, -27.599, 5e-4);

  ReadOptions found;  // the `time` variable beside GyroData is found by name, and agrees with --rate 95
  found.variable = "GyroData";
  found.rate_hz = 95.0;
  const auto beside = read_mat(path, found);
  EXPECT_TRUE(beside.timing.has_time);
  EXPECT_EQ(beside.rate_hz, 95.0);
  EXPECT_NEAR(beside.timing.median_step_s, 1.0 / 95.0, 1e-9);

  ReadOptions by_rate;
  by_rate.variable = "GyroData";
  by_rate.time_column = "none";
  by_rate.rate_hz = 95.0;
  by_rate.scale = 0.00875;
  const auto scaled = read_mat(path, by_rate);
  EXPECT_FALSE(scaled.timing.has_time);
  EXPECT_NEAR(std::accumulate(scaled.channels[0].samples.begin(), scaled.channels[0].samples.end(), 0.0) / 17100.0,
              -27.599 * 0.00875, 5e-6);
}


// Finding 10 of issue 13: the MAT header is checked before matio sees the file. A 186-byte v4-like file claiming a
// 10^4 x 10^4 matrix took 5.8 s and 1.6 GB inside matio; it is now refused from its 20-byte header.
void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string v4_header(std::int32_t type, std::int32_t rows, std::int32_t cols, std::int32_t imaginary,
                      std::int32_t name_length) {
  std::string bytes(20, '\0');
  const std::int32_t words[] = {type, rows, cols, imaginary, name_length};
  std::memcpy(bytes.data(), words, sizeof words);  // little endian, as on the test machines
  return bytes;
}

TEST(MatHeader, V4MatrixLargerThanTheFileIsRefusedBeforeMatio) {
  test::TempDir dir;
  std::string bytes = v4_header(0, 10000, 10000, 0, 9) + std::string("GyroData\0", 9);
  bytes.resize(186, '\0');
  write_bytes(dir / "huge.mat", bytes);
  const std::string message = mat_error(dir / "huge.mat").what();
  EXPECT_NE(message.find("matrix 1 (10000x10000) needs more bytes than the file holds"), std::string::npos) << message;
}

TEST(MatHeader, ImplausibleHeadersNameWhatIsWrong) {
  test::TempDir dir;
  const auto problem = [&](const std::string& bytes) {
    write_bytes(dir / "f.mat", bytes);
    return std::string(mat_error(dir / "f.mat").what());
  };
  EXPECT_NE(problem(v4_header(0, -1, 1, 0, 2) + std::string("x\0", 2)).find("negative size"), std::string::npos);
  EXPECT_NE(problem(v4_header(0, 1, 1, 0, 0x7fffffff) + "x").find("has a name of"), std::string::npos);
  EXPECT_NE(problem(v4_header(0, 1, 1, 5, 2)).find("imaginary flag of 5"), std::string::npos);
  EXPECT_NE(problem(v4_header(7777, 1, 1, 0, 2)).find("no valid type word"), std::string::npos);
  EXPECT_NE(problem("short").find("header cut short"), std::string::npos);
  EXPECT_NE(problem("").find("empty file"), std::string::npos);
  std::string v5(128, ' ');
  v5.replace(124, 4, std::string("\x00\x03IM", 4));
  EXPECT_NE(problem(v5).find("unknown version 0x0300"), std::string::npos);
  v5.replace(124, 4, std::string("\x00\x02IM", 4));
  EXPECT_NE(problem(v5 + std::string(600, '\0')).find("v7.3 header without the HDF5 file"), std::string::npos);
}

// Issue 21's 1792-byte v5 file, remade from its description (regressions/mat/issue21-1792-bytes-matrix-100GB.mat,
// every element's size consistent with the file): a 115000 x 115000 double matrix holding 200 values. matio
// (1.5.23, Debian 12) asks for 105 800 003 584 bytes reading it (measured with strace); the header check refuses
// its dimensions first.
TEST(MatHeader, TheIssuesHundredGigabyteMatrixIsRefusedBeforeMatio) {
  const std::filesystem::path reproducer =
      test::project_root() / "test" / "fuzz" / "regressions" / "mat" / "issue21-1792-bytes-matrix-100GB.mat";
  ASSERT_EQ(std::filesystem::file_size(reproducer), 1792U);
  const std::string message = mat_error(reproducer).what();
  EXPECT_NE(message.find("dimensions need more elements than its bytes can hold"), std::string::npos) << message;
}

// Issue 21: matio inflates a compressed variable and trusts the sizes inside it. A 170-byte file whose compressed
// cell array claims 46341 x 46341 cells made it allocate 17 GB (the fuzz reproducer); a compressed matrix written by
// matio itself must still read as its uncompressed twin.
TEST(MatHeader, CompressedVariablesAreCheckedInflated) {
  const std::filesystem::path reproducer =
      test::project_root() / "test" / "fuzz" / "regressions" / "mat" / "v5-compressed-cell-17GB.mat";
  const std::string message = mat_error(reproducer).what();
  EXPECT_NE(message.find("dimensions need more elements than its bytes can hold"), std::string::npos) << message;
  test::TempDir dir;
  const std::vector<double> data = time_value_rows(3000);
  for (const matio_compression compression : {MAT_COMPRESSION_NONE, MAT_COMPRESSION_ZLIB}) {
    mat_t* mat = Mat_CreateVer((dir / (std::to_string(compression) + ".mat")).c_str(), nullptr, MAT_FT_MAT5);
    ASSERT_NE(mat, nullptr);
    std::size_t dims[2] = {2, 3000};
    matvar_t* var = Mat_VarCreate("v", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data.data()), 0);
    ASSERT_EQ(Mat_VarWrite(mat, var, compression), 0);
    Mat_VarFree(var);
    Mat_Close(mat);
  }
  ReadOptions options = small();
  options.channel_names = {"time", "value"};
  options.mat_layout = MatLayout::rows;
  options.time_column = "time";
  const ImuLog plain = read_mat(dir / (std::to_string(MAT_COMPRESSION_NONE) + ".mat"), options);
  const ImuLog compressed = read_mat(dir / (std::to_string(MAT_COMPRESSION_ZLIB) + ".mat"), options);
  EXPECT_LT(std::filesystem::file_size(dir / (std::to_string(MAT_COMPRESSION_ZLIB) + ".mat")),
            std::filesystem::file_size(dir / (std::to_string(MAT_COMPRESSION_NONE) + ".mat")));
  ASSERT_EQ(compressed.channels.size(), 1U);
  EXPECT_EQ(compressed.channels[0].samples, plain.channels[0].samples);
  // The compressed file cut inside its deflate stream is damaged, not read short.
  const auto size = std::filesystem::file_size(dir / (std::to_string(MAT_COMPRESSION_ZLIB) + ".mat"));
  std::filesystem::resize_file(dir / (std::to_string(MAT_COMPRESSION_ZLIB) + ".mat"), size - size / 3);
  EXPECT_THROW((void)read_mat(dir / (std::to_string(MAT_COMPRESSION_ZLIB) + ".mat"), options), InputError);
}

TEST(MatHeader, WellFormedV4FileStillReads) {
  test::TempDir dir;
  const std::vector<double> data = time_value_rows(50);
  std::string bytes = v4_header(0, 2, 50, 0, 2) + std::string("v\0", 2);
  bytes.append(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(double));
  write_bytes(dir / "v4.mat", bytes);
  ReadOptions options = small();
  options.channel_names = {"time", "value"};
  options.mat_layout = MatLayout::rows;
  options.time_column = "time";
  const ImuLog log = read_mat(dir / "v4.mat", options);
  ASSERT_EQ(log.channels.size(), 1u);
  EXPECT_EQ(log.channels[0].samples.size(), 50u);
  EXPECT_NEAR(log.rate_hz, 100.0, 1e-9);
  // The same file with one byte more is refused: a v4 file ends with its last matrix.
  write_bytes(dir / "v4.mat", bytes + "x");
  EXPECT_NE(std::string(mat_error(dir / "v4.mat").what()).find("matrix 2"), std::string::npos);
}

}  // namespace
}  // namespace imutk::io
