// Reader and writer throughput. The 12-hour figures need a generated file (not part of the repository):
//   IMUTK_IO_BENCH_WRITE=/tmp/imu12h.csv io_bench --benchmark_filter=WriteFile12h   (writes it, 8.64 M rows)
//   IMUTK_IO_BENCH_FILE=/tmp/imu12h.csv /usr/bin/time -v io_bench --benchmark_filter=ReadFile12h
// ReadFile12hNoTime reads as allan-variance does (the time column analysed, then dropped): its peak RSS is the
// read phase's, and its bytes per second the whole reader's (parse, time column, timing analysis).
#include <benchmark/benchmark.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <streambuf>

#include "column_memory.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/io/reader.hpp"
#include "imutk/io/writer.hpp"
#include "parse_number.hpp"
#include "text_rows.hpp"

namespace {

using imutk::io::ImuLog;

// A 200 Hz, 6-axis log with values rounded to 1e-7 as loggers print them (about 613 MB for 12 hours), seeded.
ImuLog make_log(std::size_t rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  ImuLog log;
  log.rate_hz = 200.0;
  const char* names[6] = {"gx", "gy", "gz", "ax", "ay", "az"};
  const double offsets[6] = {0.01, -0.02, 0.005, 0.05, -0.1, 9.81};
  for (int c = 0; c < 6; ++c) log.channels.push_back({names[c], c < 3 ? "deg/s" : "m/s^2", {}});
  log.time_s.resize(rows);
  for (auto& channel : log.channels) channel.samples.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    log.time_s[i] = static_cast<double>(i) / 200.0;
    for (int c = 0; c < 6; ++c)
      log.channels[c].samples[i] = std::round((offsets[c] + 0.01 * noise(rng)) * 1e7) / 1e7;
  }
  return log;
}

std::string make_text(std::size_t rows) {
  std::ostringstream out;
  imutk::io::write_csv(make_log(rows, 7), out);
  return out.str();
}

void BM_ParseText(benchmark::State& state) {
  const std::string text = make_text(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(imutk::io::parse_text(text, "bench"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParseText)->Arg(1 << 18)->Unit(benchmark::kMillisecond)->UseRealTime();

class NullBuffer : public std::streambuf {
 protected:
  std::streamsize xsputn(const char*, std::streamsize count) override { return count; }
  int overflow(int c) override { return c; }
};

void BM_FormatCsv(benchmark::State& state) {
  const ImuLog log = make_log(static_cast<std::size_t>(state.range(0)), 7);
  NullBuffer sink;
  std::ostream out(&sink);
  for (auto _ : state) imutk::io::write_csv(log, out);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FormatCsv)->Arg(1 << 18)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WriteFile12h(benchmark::State& state) {
  const char* path = std::getenv("IMUTK_IO_BENCH_WRITE");
  if (path == nullptr) return state.SkipWithError("set IMUTK_IO_BENCH_WRITE to the file to write");
  const ImuLog log = make_log(12 * 3600 * 200, 2024);
  for (auto _ : state) imutk::io::write_csv(log, std::filesystem::path(path));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(log.samples()));
}
BENCHMARK(BM_WriteFile12h)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadFile12h(benchmark::State& state) {
  const char* path = std::getenv("IMUTK_IO_BENCH_FILE");
  if (path == nullptr) return state.SkipWithError("set IMUTK_IO_BENCH_FILE to a generated log");
  std::size_t rows = 0;
  for (auto _ : state) {
    const auto log = imutk::io::read_text(path);
    rows = log.samples();
    benchmark::DoNotOptimize(log.channels.data());
  }
  state.counters["rows"] = static_cast<double>(rows);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_ReadFile12h)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadFile12hNoTime(benchmark::State& state) {
  const char* path = std::getenv("IMUTK_IO_BENCH_FILE");
  if (path == nullptr) return state.SkipWithError("set IMUTK_IO_BENCH_FILE to a generated log");
  imutk::io::ReadOptions options;
  options.keep_time = false;
  for (auto _ : state) benchmark::DoNotOptimize(imutk::io::read_text(path, options).channels.data());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_ReadFile12hNoTime)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The parse alone, on one core: the 12-hour file's text, already in memory, parsed by one thread (the figure for
// "GB/s of CSV text per core", timed in CPU seconds so that other work on the machine counts less; the in-memory
// source's block copies are included, the file system is not).
void BM_ParseFile12hOneCore(benchmark::State& state) {
  const char* path = std::getenv("IMUTK_IO_BENCH_FILE");
  if (path == nullptr) return state.SkipWithError("set IMUTK_IO_BENCH_FILE to a generated log");
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const imutk::DefaultThreads one_core(1);
  imutk::io::ReadOptions options;
  options.keep_time = false;
  for (auto _ : state) benchmark::DoNotOptimize(imutk::io::parse_text(text, path, options).channels.data());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseFile12hOneCore)->Iterations(3)->Unit(benchmark::kMillisecond);  // CPU time: the one core's own

// The row parser alone on one core (issue 25 item 2's "GB/s of CSV text per core"): the 12-hour file's data rows in
// 256 KiB line-aligned chunks, as the reader cuts them, each parsed into one reused ChunkRows and its times
// encoded, as a reader task does; no column appends (their page faults are the memory's, not the parse's).
void BM_ParseChunks12hOneCore(benchmark::State& state) {
  using namespace imutk::io::detail;
  const char* path = std::getenv("IMUTK_IO_BENCH_FILE");
  if (path == nullptr) return state.SkipWithError("set IMUTK_IO_BENCH_FILE to a generated log");
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string_view rows = std::string_view(text).substr(text.find('\n') + 1);  // after the header
  const std::vector<std::string> names{"time", "gx", "gy", "gz", "ax", "ay", "az"};
  RowLayout layout;
  layout.columns = names.size();
  layout.channels = names.size() - 1;
  layout.time_field = 0;
  layout.names = &names;
  layout.scale.assign(names.size(), 1.0);
  layout.channel = {no_column, 0, 1, 2, 3, 4, 5};
  ChunkRows chunk;
  Failure failure;
  std::size_t parsed = 0;
  for (auto _ : state) {
    parsed = 0;
    for (std::size_t begin = 0; begin < rows.size();) {
      const std::size_t end = std::min(rows.size(), rows.rfind('\n', begin + (std::size_t{256} << 10)) + 1);
      if (!chunk.parse(layout, rows.substr(begin, end - begin), failure)) return state.SkipWithError("bad row");
      benchmark::DoNotOptimize(encode_times(chunk.seconds(), chunk.raw_times(), chunk.time_fields(), layout.time));
      parsed += chunk.rows();
      begin = end;
    }
  }
  state.counters["rows"] = static_cast<double>(parsed);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * rows.size()));
}
BENCHMARK(BM_ParseChunks12hOneCore)->Iterations(5)->Unit(benchmark::kMillisecond);  // CPU time, one thread

// The numbers alone on one core: parse_double on every field of the 12-hour file's rows, each field starting after
// the previous number's end as in the row parser, values stored to a small ring; no row logic, no time column. The
// floor under BM_ParseChunks12hOneCore (the row parser's own cost is the difference).
void BM_NumbersAlone12hOneCore(benchmark::State& state) {
  using imutk::io::detail::parse_double;
  const char* path = std::getenv("IMUTK_IO_BENCH_FILE");
  if (path == nullptr) return state.SkipWithError("set IMUTK_IO_BENCH_FILE to a generated log");
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const char* begin = text.data() + text.find('\n') + 1;
  const char* stop = text.data() + text.size();
  std::vector<double> ring(4096);
  std::size_t fields = 0;
  for (auto _ : state) {
    fields = 0;
    for (const char* p = begin; p < stop; ++fields) {
      const char* end = parse_double(p, stop, ring[fields % ring.size()]);
      if (end == nullptr) return state.SkipWithError("not a number");
      p = end + 1;  // the delimiter or the line break
    }
    benchmark::DoNotOptimize(ring.data());
  }
  state.counters["fields"] = static_cast<double>(fields);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * (stop - begin));
}
BENCHMARK(BM_NumbersAlone12hOneCore)->Iterations(5)->Unit(benchmark::kMillisecond);  // CPU time, one thread

// What a column's fresh pages cost (column_memory.hpp), CPU time per 415 MiB (the 12 h log's six columns), with the
// process's system time as a counter: /0 as the reader reserves them (huge-page advice, then written), /1 ordinary
// 4 KiB pages faulted in by the writes, /2 4 KiB pages populated by the kernel first (MADV_POPULATE_WRITE), then
// written. Each iteration maps new memory; on a VM whose guest reports free memory to the host, the figures depend
// on how long the memory had been free (run it after a pause and back to back).
void BM_FreshColumnPages(benchmark::State& state) {
  const std::size_t values = (std::size_t{415} << 20) / sizeof(double);
  double system_s = 0;
  for (auto _ : state) {
    rusage before{}, after{};
    ::getrusage(RUSAGE_SELF, &before);
    std::vector<double> column;
    if (state.range(0) == 0) {
      imutk::io::detail::reserve_column(column, values);
    } else {
      column.reserve(values);
      ::madvise(column.data(), values * sizeof(double), MADV_NOHUGEPAGE);  // whatever the system's THP default
      if (state.range(0) == 2) imutk::io::detail::populate(column.data(), column.data() + values);
    }
    column.resize(values, 1.0);
    benchmark::DoNotOptimize(column.data());
    ::getrusage(RUSAGE_SELF, &after);
    system_s += static_cast<double>(after.ru_stime.tv_sec - before.ru_stime.tv_sec) +
                1e-6 * static_cast<double>(after.ru_stime.tv_usec - before.ru_stime.tv_usec);
  }
  state.counters["system_s"] = benchmark::Counter(system_s, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_FreshColumnPages)->DenseRange(0, 2)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
