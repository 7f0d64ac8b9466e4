// Reading recorded-message logs against the CSV of the same numbers (also as .csv.gz and .csv.zst). The files are
// generated once in $IMUTK_RECORDED_BENCH_DIR (default /tmp), IMUTK_RECORDED_BENCH_HOURS of 200 Hz 6-axis data
// (default 1; the README figure is for 12 hours = 8.64 M messages):
//   IMUTK_RECORDED_BENCH_HOURS=12 recorded_bench --benchmark_repetitions=3
// The MCAP and sqlite3 files are written here with the minimal writer below (chunked MCAP per the spec, 1 MiB
// chunks, with and without zstd, and a summary with the Statistics record that the reference writers add;
// rosbag2's sqlite3 schema), enough for timing; the reader's correctness is tested on files from the reference
// writers (test/io/recorded).
// The BM_Bound* benchmarks time what the readers cannot avoid, on the same files, on 1 or 2 threads: every zstd
// chunk decompressed into a reused buffer (the compressed chunks in memory first), and the sqlite3 bag's rows
// stepped with their timestamp and data fetched, one read-only connection per thread over its share of the rowids.
#include <benchmark/benchmark.h>
#include <sqlite3.h>
#include <zlib.h>
#include <zstd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "imutk/core/parallel.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/io/writer.hpp"
#include "sqlite_read_ahead.hpp"

namespace {

namespace fs = std::filesystem;

constexpr double rate_hz = 200.0;
constexpr std::int64_t t0_ns = 1'700'000'000'000'000'000;

std::size_t samples() {
  const char* hours = std::getenv("IMUTK_RECORDED_BENCH_HOURS");
  return static_cast<std::size_t>((hours ? std::atof(hours) : 1.0) * 3600.0 * rate_hz);
}

fs::path dir() {
  const char* folder = std::getenv("IMUTK_RECORDED_BENCH_DIR");
  // The version names what the writer below produces: files of an older writer are not reused.
  return fs::path(folder ? folder : "/tmp") / ("imutk_recorded_bench_v3_" + std::to_string(samples()));
}

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
void put_string(std::string& out, const std::string& text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out += text;
}
void record(std::string& out, std::uint8_t opcode, const std::string& content) {
  put(out, opcode);
  put(out, static_cast<std::uint64_t>(content.size()));
  out += content;
}

std::string cdr_imu(std::int64_t stamp_ns, const double* values) {
  std::string out("\x00\x01\x00\x00", 4);
  put(out, static_cast<std::int32_t>(stamp_ns / 1'000'000'000));
  put(out, static_cast<std::uint32_t>(stamp_ns % 1'000'000'000));
  put_string(out, std::string("imu_link\0", 9));
  while ((out.size() - 4) % 8) out += '\0';
  double fields[37] = {0, 0, 0, 1};
  std::memcpy(fields + 13, values, 3 * sizeof(double));
  std::memcpy(fields + 25, values + 3, 3 * sizeof(double));
  out.append(reinterpret_cast<const char*>(fields), sizeof fields);
  return out;
}

struct Files {
  fs::path csv, csv_gz, csv_zst, mcap, mcap_zstd, db3;
};

// The CSV compressed as `gzip -1` and `zstd` (level 3, the content size in the frame header) would write it.
void compress_csv(const Files& f) {
  std::ifstream in(f.csv, std::ios::binary);
  gzFile gz = gzopen(f.csv_gz.c_str(), "wb1");
  std::ofstream zst(f.csv_zst, std::ios::binary);
  ZSTD_CCtx* context = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(context, ZSTD_c_compressionLevel, 3);
  ZSTD_CCtx_setPledgedSrcSize(context, fs::file_size(f.csv));
  std::vector<char> text(std::size_t{8} << 20), packed(ZSTD_CStreamOutSize());
  for (;;) {
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    gzwrite(gz, text.data(), static_cast<unsigned>(got));
    ZSTD_inBuffer input{text.data(), got, 0};
    const ZSTD_EndDirective mode = got < text.size() ? ZSTD_e_end : ZSTD_e_continue;
    for (bool done = false; !done;) {
      ZSTD_outBuffer output{packed.data(), packed.size(), 0};
      const std::size_t left = ZSTD_compressStream2(context, &output, &input, mode);
      zst.write(packed.data(), static_cast<std::streamsize>(output.pos));
      done = mode == ZSTD_e_end ? left == 0 : input.pos == input.size;
    }
    if (got < text.size()) break;
  }
  ZSTD_freeCCtx(context);
  gzclose(gz);
}

const Files& files() {
  static const Files made = [] {
    const fs::path folder = dir();
    Files f{folder / "imu.csv",  folder / "imu.csv.gz",    folder / "imu.csv.zst",
            folder / "imu.mcap", folder / "imu_zstd.mcap", folder / "imu.db3"};
    if (fs::exists(folder / "complete")) return f;
    fs::create_directories(folder);
    const std::size_t n = samples();
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    imutk::io::ImuLog log;
    const char* names[6] = {"gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"};
    for (int c = 0; c < 6; ++c) log.channels.push_back({names[c], c < 3 ? "rad/s" : "m/s^2", std::vector<double>(n)});
    log.time_s.resize(n);
    log.rate_hz = rate_hz;
    for (std::size_t i = 0; i < n; ++i) {
      log.time_s[i] = static_cast<double>(i) / rate_hz;
      for (int c = 0; c < 6; ++c)  // logger precision, as the CSV prints them; the same doubles go in the bags
        log.channels[static_cast<std::size_t>(c)].samples[i] = std::round((0.01 * noise(rng)) * 1e7) / 1e7;
    }
    {
      std::ofstream out(f.csv);
      imutk::io::write_csv(log, out);
    }
    compress_csv(f);
    sqlite3* db = nullptr;
    fs::remove(f.db3);
    sqlite3_open(f.db3.c_str(), &db);
    sqlite3_exec(db,
                 "PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF;"
                 "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,"
                 " serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
                 "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL,"
                 " data BLOB NOT NULL);"
                 "INSERT INTO topics VALUES (1, '/imu', 'sensor_msgs/msg/Imu', 'cdr', ''); BEGIN;",
                 nullptr, nullptr, nullptr);
    sqlite3_stmt* insert = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES (1, ?, ?)", -1, &insert, nullptr);
    std::ofstream plain(f.mcap, std::ios::binary), zstd(f.mcap_zstd, std::ios::binary);
    for (auto* out : {&plain, &zstd}) {
      std::string head("\x89MCAP0\r\n", 8), header;
      put_string(header, "ros2");
      put_string(header, "imutk bench");
      record(head, 1, header);
      out->write(head.data(), static_cast<std::streamsize>(head.size()));
    }
    std::string chunk;
    const auto flush = [&](bool first) {
      std::string defs;
      if (first) {
        std::string schema, channel;
        put(schema, std::uint16_t{1});
        put_string(schema, "sensor_msgs/msg/Imu");
        put_string(schema, "ros2msg");
        put_string(schema, "");
        put(channel, std::uint16_t{1});
        put(channel, std::uint16_t{1});
        put_string(channel, "/imu");
        put_string(channel, "cdr");
        put(channel, std::uint32_t{0});
        record(defs, 3, schema);
        record(defs, 4, channel);
      }
      const std::string records = defs + chunk;
      const auto crc = static_cast<std::uint32_t>(crc32_z(0, reinterpret_cast<const Bytef*>(records.data()),
                                                          records.size()));
      for (const bool compress : {false, true}) {
        std::string data = records;
        if (compress) {
          data.resize(ZSTD_compressBound(records.size()));
          data.resize(ZSTD_compress(data.data(), data.size(), records.data(), records.size(), 1));
        }
        std::string content, out;
        put(content, std::uint64_t{0});
        put(content, std::uint64_t{0});
        put(content, static_cast<std::uint64_t>(records.size()));
        put(content, crc);
        put_string(content, compress ? "zstd" : "");
        put(content, static_cast<std::uint64_t>(data.size()));
        content += data;
        record(out, 6, content);
        (compress ? zstd : plain).write(out.data(), static_cast<std::streamsize>(out.size()));
      }
      chunk.clear();
    };
    bool first = true;
    for (std::size_t i = 0; i < n; ++i) {
      double values[6];
      for (int c = 0; c < 6; ++c) values[c] = log.channels[static_cast<std::size_t>(c)].samples[i];
      const std::int64_t stamp = t0_ns + static_cast<std::int64_t>(i) * 5'000'000;
      const std::string data = cdr_imu(stamp, values);
      std::string message;
      put(message, std::uint16_t{1});
      put(message, static_cast<std::uint32_t>(i));
      put(message, static_cast<std::uint64_t>(stamp + 1'000'000));
      put(message, static_cast<std::uint64_t>(stamp));
      message += data;
      record(chunk, 5, message);
      if (chunk.size() > (1 << 20)) {
        flush(first);
        first = false;
      }
      sqlite3_bind_int64(insert, 1, stamp + 1'000'000);
      sqlite3_bind_blob(insert, 2, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
      sqlite3_step(insert);
      sqlite3_reset(insert);
    }
    if (!chunk.empty()) flush(first);
    for (auto* out : {&plain, &zstd}) {  // data end, a summary holding the Statistics record, footer
      std::string data_end;
      record(data_end, 0x0f, std::string(4, '\0'));
      out->write(data_end.data(), static_cast<std::streamsize>(data_end.size()));
      const auto summary_start = static_cast<std::uint64_t>(out->tellp());
      std::string statistics, tail;
      put(statistics, static_cast<std::uint64_t>(n));
      put(statistics, std::uint16_t{1});
      put(statistics, std::uint32_t{1});
      for (int zero = 0; zero < 3; ++zero) put(statistics, std::uint32_t{0});  // attachments, metadata, chunks
      put(statistics, static_cast<std::uint64_t>(t0_ns));
      put(statistics, static_cast<std::uint64_t>(t0_ns + static_cast<std::int64_t>(n) * 5'000'000));
      put(statistics, std::uint32_t{10});  // channel message counts: one entry (u16 id, u64 count)
      put(statistics, std::uint16_t{1});
      put(statistics, static_cast<std::uint64_t>(n));
      record(tail, 0x0b, statistics);
      std::string footer;
      put(footer, summary_start);
      put(footer, std::uint64_t{0});
      put(footer, std::uint32_t{0});
      record(tail, 2, footer);
      tail += std::string("\x89MCAP0\r\n", 8);
      out->write(tail.data(), static_cast<std::streamsize>(tail.size()));
    }
    sqlite3_finalize(insert);
    sqlite3_exec(db, "COMMIT;", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    std::ofstream(folder / "complete") << "ok\n";
    return f;
  }();
  return made;
}

void read(benchmark::State& state, const fs::path& path) {
  imutk::io::ReadOptions options;
  options.keep_time = false;  // as allan-variance reads
  for (auto _ : state) {
    const imutk::io::ImuLog log = imutk::io::read_log(path, options);
    if (log.samples() != samples()) state.SkipWithError("wrong sample count");
    benchmark::DoNotOptimize(log.channels.front().samples.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * fs::file_size(path)));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * samples()));
}

void BM_ReadCsv(benchmark::State& state) { read(state, files().csv); }
void BM_ReadCsvGzip(benchmark::State& state) { read(state, files().csv_gz); }
void BM_ReadCsvZstd(benchmark::State& state) { read(state, files().csv_zst); }
void BM_ReadMcap(benchmark::State& state) { read(state, files().mcap); }
void BM_ReadMcapZstd(benchmark::State& state) { read(state, files().mcap_zstd); }
void BM_ReadRos2Sqlite(benchmark::State& state) { read(state, files().db3); }
// The zstd MCAP file's chunks: compressed bytes and uncompressed size (the bench writer's layout: header record,
// chunks, data end, summary, footer).
struct Chunk {
  std::string compressed;
  std::size_t size;
};
std::vector<Chunk> zstd_chunks() {
  std::ifstream in(files().mcap_zstd, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Chunk> chunks;
  for (std::size_t at = 8; at + 9 <= bytes.size();) {
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + at + 1, 8);
    if (bytes[at] == 2) break;  // footer
    if (bytes[at] == 6) {       // chunk: times (16), size u64, CRC u32, compression (u32 + text), records (u64 + bytes)
      const char* content = bytes.data() + at + 9;
      std::uint64_t size = 0, records = 0;
      std::uint32_t name = 0;
      std::memcpy(&size, content + 16, 8);
      std::memcpy(&name, content + 28, 4);
      std::memcpy(&records, content + 32 + name, 8);
      chunks.push_back({std::string(content + 40 + name, records), static_cast<std::size_t>(size)});
    }
    at += 9 + length;
  }
  return chunks;
}

void BM_BoundZstdChunks(benchmark::State& state) {
  const std::vector<Chunk> chunks = zstd_chunks();
  const auto threads = static_cast<std::size_t>(state.range(0));
  std::size_t bytes = 0;
  for (const Chunk& chunk : chunks) bytes += chunk.size;
  std::atomic<bool> failed = false;
  for (auto _ : state)
    imutk::parallel_for(
        threads,
        [&](std::size_t worker, std::size_t) {
          ZSTD_DCtx* context = ZSTD_createDCtx();
          std::unique_ptr<char[]> out(new char[std::size_t{4} << 20]);  // the reader's reused buffer, not zeroed
          for (std::size_t c = worker; c < chunks.size(); c += threads)
            if (ZSTD_decompressDCtx(context, out.get(), std::size_t{4} << 20, chunks[c].compressed.data(),
                                    chunks[c].compressed.size()) != chunks[c].size)
              failed = true;
          ZSTD_freeDCtx(context);
        },
        threads);
  if (failed) state.SkipWithError("a chunk does not decompress");
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_BoundSqliteRows(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(0));
  const auto rows = static_cast<sqlite3_int64>(samples());
  for (auto _ : state)
    imutk::parallel_for(
        threads,
        [&](std::size_t worker, std::size_t) {
          sqlite3* db = nullptr;
          // As the reader opens it: its read-ahead VFS, pages taken in place from its blocks.
          sqlite3_open_v2(files().db3.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX,
                          imutk::io::detail::sqlite_read_ahead_vfs());
          sqlite3_exec(db, "PRAGMA mmap_size = 1048576", nullptr, nullptr, nullptr);
          sqlite3_stmt* step = nullptr;
          sqlite3_prepare_v2(db, "SELECT timestamp, data FROM messages WHERE id BETWEEN ? AND ?", -1, &step, nullptr);
          const auto w = static_cast<sqlite3_int64>(worker), n = static_cast<sqlite3_int64>(threads);
          sqlite3_bind_int64(step, 1, 1 + w * rows / n);
          sqlite3_bind_int64(step, 2, (w + 1) * rows / n);
          std::int64_t sum = 0;
          while (sqlite3_step(step) == SQLITE_ROW)
            sum += sqlite3_column_int64(step, 0) + sqlite3_column_bytes(step, 1) +
                   static_cast<const char*>(sqlite3_column_blob(step, 1))[0];
          benchmark::DoNotOptimize(sum);
          sqlite3_finalize(step);
          sqlite3_close(db);
        },
        threads);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * rows);
}

BENCHMARK(BM_ReadCsv)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReadCsvGzip)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReadCsvZstd)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReadMcap)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReadMcapZstd)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReadRos2Sqlite)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_BoundZstdChunks)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_BoundSqliteRows)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
