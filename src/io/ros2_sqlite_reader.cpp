// ROS 2 bags in the sqlite3 storage (rosbag2_storage_default_plugins): table topics(id, name, type,
// serialization_format, ...) and messages(id, topic_id, timestamp, data), data in CDR. A bag folder names its
// files in metadata.yaml (storage sqlite3 or mcap); every file listed is read, in order, into one log (split bags).
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "byte_cursor.hpp"
#include "imu_collector.hpp"
#include "imutk/core/error.hpp"
#include "imutk/core/parallel.hpp"
#include "imutk/io/contained_path.hpp"
#include "imutk/io/reader.hpp"
#include "mcap_reader.hpp"
#include "ros2_imu.hpp"
#include "sqlite_read_ahead.hpp"

namespace imutk::io {
namespace {

using Database = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

struct Bag {
  std::string storage;                         // sqlite3 or mcap
  std::vector<std::filesystem::path> files;
  std::map<std::string, std::size_t> messages;  // per topic, from metadata.yaml (absent: unknown)
};

Bag bag_files(const std::filesystem::path& path, bool allow_outside) {
  if (!std::filesystem::is_directory(path)) return {"sqlite3", {path}, {}};
  const auto metadata = path / "metadata.yaml";
  if (!std::filesystem::exists(metadata))
    throw IoError("cannot read '" + path.string() + "': a folder without metadata.yaml is not a ROS 2 bag");
  Bag bag;
  try {
    const YAML::Node info = YAML::LoadFile(metadata.string())["rosbag2_bagfile_information"];
    bag.storage = info["storage_identifier"].as<std::string>();
    for (const auto& file : info["relative_file_paths"]) {
      const std::string name = file.as<std::string>();
      bag.files.push_back(path / name);
      if (!allow_outside && !lies_inside(bag.files.back(), path))
        throw InputError(metadata.string(), file.Mark().line + 1, file.Mark().column + 1,
                         "relative_file_paths: '" + name + "' lies outside the bag's folder (pass " +
                             "--allow-outside-paths to read it)");
    }
    for (const auto& topic : info["topics_with_message_count"])
      bag.messages[topic["topic_metadata"]["name"].as<std::string>()] = topic["message_count"].as<std::size_t>();
  } catch (const YAML::Exception& error) {
    throw InputError(metadata.string(), error.mark.line + 1, error.mark.column + 1,
                     "not a rosbag2 metadata file: " + error.msg);
  }
  if (bag.files.empty()) throw InputError(metadata.string(), 0, 0, "relative_file_paths lists no file");
  return bag;
}

// A file cut short at its end. SQLite reads the missing pages as zeros and returns the rows it still finds, so the
// database header is checked first (SQLite file format, 1.3): the page count at byte 28, valid when the change
// counter at byte 24 equals the one at byte 92, must fit in the file, and the file must be whole pages. A write-ahead
// log beside the file may hold pages the file does not yet have; SQLite reads it then, so the count is not checked.
void check_not_truncated(const std::filesystem::path& path) {
  unsigned char header[100] = {};
  std::error_code error;
  const std::uint64_t size = std::filesystem::file_size(path, error);
  std::ifstream in(path, std::ios::binary);
  if (error || !in.read(reinterpret_cast<char*>(header), sizeof header)) return;  // SQLite names what is wrong
  const auto number = [&](std::size_t at, std::size_t bytes) {
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < bytes; ++i) value = value << 8 | header[at + i];
    return value;
  };
  const std::uint64_t page = number(16, 2) == 1 ? 65536 : number(16, 2), pages = number(28, 4);
  if (page < 512 || (page & (page - 1)) != 0) return;  // not a database header: SQLite refuses it
  const std::string where = path.string();
  if (size % page != 0)
    throw InputError(where, 0, 0, "truncated or damaged ROS 2 sqlite3 bag: " + std::to_string(size) +
                                      " bytes is not a whole number of its " + std::to_string(page) + "-byte pages");
  if (std::filesystem::exists(where + "-wal", error)) return;
  if (pages > 0 && number(24, 4) == number(92, 4) && pages > size / page)
    throw InputError(where, 0, 0, "truncated ROS 2 sqlite3 bag: its header counts " + std::to_string(pages) +
                                      " pages of " + std::to_string(page) + " bytes, the file holds " +
                                      std::to_string(size / page));
}

class SqliteBag {
 public:
  SqliteBag(const std::filesystem::path& path, detail::ImuCollector& collector)
      : path_(path.string()), db_((check_not_truncated(path), open(path_)), &sqlite3_close), collector_(collector) {}

  // `messages`: per-topic counts from the bag's metadata, used to reserve the columns once.
  void read(const std::map<std::string, std::size_t>& messages, std::uint64_t bag_bytes) {
    struct Wanted {
      std::int64_t id;
      std::string name;
      detail::ImuSeries* series;
    };
    std::vector<Wanted> wanted;
    {
      Statement topics = prepare("SELECT id, name, type, serialization_format FROM topics");
      while (step(topics.get())) {
        const std::string name = text(topics.get(), 1), type = text(topics.get(), 2), format = text(topics.get(), 3);
        const bool imu = type == detail::ros2_imu_type && format == "cdr";
        const auto count = messages.find(name);
        // Without metadata the rows of the table bound the topic's messages (ids are rowids: two lookups).
        const std::size_t expected = !imu ? 0 : count != messages.end() ? count->second : row_bound();
        // Even a compressed row takes some bytes: a count beyond that is not trusted for reserving.
        if (auto* series = collector_.topic(name, type, imu, detail::ImuChannels::all,
                                            std::min<std::uint64_t>(expected, bag_bytes / 16)))
          wanted.push_back({sqlite3_column_int64(topics.get(), 0), name, series});
      }
    }
    // None wanted here; or several IMU topics and none chosen, which the collector refuses, listing them.
    if (wanted.size() != 1) return;
    read_rows(wanted.front());
  }

 private:
  // The decoded messages of one range of rowids.
  struct Part {
    std::vector<std::int64_t> header_ns, receive_ns;
    std::vector<std::array<double, 6>> values;
    std::exception_ptr error;  // the range's first bad message; the ones before it are kept
    void clear() {
      header_ns.clear();
      receive_ns.clear();
      values.clear();
      error = nullptr;
    }
  };
  static constexpr sqlite3_int64 part_rows = sqlite3_int64{1} << 16;

  // The messages table in rowid (recording) order, cut into ranges of rowids that the tasks of core/parallel read
  // and decode each on its own connection (SQLite's stepping and the CDR decoding were one thread's work); the
  // ranges are handed on to the series in order, each as soon as the one before it is, so that at most a few
  // ranges wait in memory and a bad message is reported after exactly the messages before it.
  template <typename Wanted>
  void read_rows(const Wanted& topic) {
    const std::pair<sqlite3_int64, sqlite3_int64> ids = id_range();
    const sqlite3_int64 low = ids.first, high = ids.second;  // named, not bound: lambdas capture them
    if (high < low) return;
    const auto parts = static_cast<std::size_t>((high - low) / part_rows + 1);
    const std::size_t workers = worker_count(parts);
    std::vector<Database> connections;
    for (std::size_t w = 1; w < workers; ++w) connections.emplace_back(open(path_), &sqlite3_close);
    std::mutex mutex;
    std::condition_variable turn;
    std::vector<Part> scratch(workers);
    std::size_t next = 0;  // the part whose messages go to the series next
    bool failed = false;
    parallel_for(
        parts,
        [&](std::size_t index, std::size_t worker) {
          Part& part = scratch[worker];  // its buffers reused: fresh ones cost the kernel's page zeroing each time
          part.clear();
          try {
            const sqlite3_int64 first = low + static_cast<sqlite3_int64>(index) * part_rows;
            decode(worker == 0 ? db_.get() : connections[worker - 1].get(), topic.id, topic.name, first,
                   std::min(high, first + part_rows - 1), part);
          } catch (...) {
            const std::lock_guard lock(mutex);
            failed = true;
            turn.notify_all();
            throw;
          }
          std::unique_lock lock(mutex);
          turn.wait(lock, [&] { return next == index || failed; });
          if (next != index) return;  // an earlier range failed
          lock.unlock();
          for (std::size_t i = 0; i < part.values.size(); ++i)
            topic.series->add(part.header_ns[i], part.receive_ns[i], part.values[i]);
          lock.lock();
          if (part.error) failed = true;
          ++next;
          turn.notify_all();
          if (part.error) std::rethrow_exception(part.error);
        },
        workers);
  }

  // Rows first .. last (rowids) of the topic, decoded into `part`.
  void decode(sqlite3* db, std::int64_t topic_id, const std::string& topic_name, sqlite3_int64 first,
              sqlite3_int64 last, Part& part) const {
    Statement rows = prepare(db,
                             "SELECT timestamp, data, id FROM messages WHERE topic_id = ? AND id BETWEEN ? AND ? "
                             "ORDER BY id");
    sqlite3_bind_int64(rows.get(), 1, topic_id);
    sqlite3_bind_int64(rows.get(), 2, first);
    sqlite3_bind_int64(rows.get(), 3, last);
    const std::string where = "topic " + topic_name + ", message id ";
    part.header_ns.reserve(static_cast<std::size_t>(last - first + 1));
    part.receive_ns.reserve(static_cast<std::size_t>(last - first + 1));
    part.values.reserve(static_cast<std::size_t>(last - first + 1));
    while (step(db, rows.get())) {
      const auto* data = static_cast<const char*>(sqlite3_column_blob(rows.get(), 1));
      const std::string_view bytes(data ? data : "", static_cast<std::size_t>(sqlite3_column_bytes(rows.get(), 1)));
      detail::ByteCursor cursor(bytes, path_, where, 0, "");
      detail::ImuMessage imu;
      try {
        try {
          imu = detail::decode_ros2_imu(cursor);
        } catch (const InputError&) {  // decoded again to name the row by its id, fetched only now
          detail::ByteCursor named(bytes, path_, where, static_cast<std::uint64_t>(sqlite3_column_int64(rows.get(), 2)),
                                   "");
          imu = detail::decode_ros2_imu(named);
        }
      } catch (const InputError&) {
        part.error = std::current_exception();
        return;
      }
      part.header_ns.push_back(imu.stamp_ns);
      part.receive_ns.push_back(sqlite3_column_int64(rows.get(), 0));
      part.values.push_back(imu.values);
    }
  }

  std::string path_;
  Database db_;
  detail::ImuCollector& collector_;

  // Read only, without SQLite's per-call mutexes (the connection stays on this thread), through the read-ahead VFS,
  // whose blocks SQLite reads its pages from in place.
  static sqlite3* open(const std::string& path) {
    sqlite3* db = nullptr;
    const int status = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX,
                                       detail::sqlite_read_ahead_vfs());
    // Any positive size turns SQLite's in-place page access on (the VFS caps what it holds at four blocks). The
    // page cache's size (cache_size -500, -2000 default, -16000 KiB) measured no different: leaf pages are read once.
    if (status == SQLITE_OK) sqlite3_exec(db, "PRAGMA mmap_size = 1048576", nullptr, nullptr, nullptr);
    if (status != SQLITE_OK) {
      const std::string why = db ? sqlite3_errmsg(db) : sqlite3_errstr(status);
      sqlite3_close(db);
      throw IoError("cannot open '" + path + "': " + why);
    }
    return db;
  }

  [[noreturn]] void fail(sqlite3* db) const {
    const int code = sqlite3_errcode(db);
    const std::string why = sqlite3_errmsg(db);
    if (code == SQLITE_IOERR || code == SQLITE_CANTOPEN) throw IoError("cannot read '" + path_ + "': " + why);
    throw InputError(path_, 0, 0, "not a readable ROS 2 sqlite3 bag: " + why);
  }

  Statement prepare(sqlite3* db, const char* sql) const {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &statement, nullptr) != SQLITE_OK) fail(db);
    return {statement, &sqlite3_finalize};
  }
  Statement prepare(const char* sql) const { return prepare(db_.get(), sql); }

  bool step(sqlite3* db, sqlite3_stmt* statement) const {
    const int status = sqlite3_step(statement);
    if (status == SQLITE_ROW) return true;
    if (status == SQLITE_DONE) return false;
    fail(db);
  }
  bool step(sqlite3_stmt* statement) const { return step(db_.get(), statement); }

  // The smallest and largest rowid of the messages table (two lookups); high < low when it is empty.
  std::pair<sqlite3_int64, sqlite3_int64> id_range() const {
    Statement first = prepare("SELECT MIN(id) FROM messages"), last = prepare("SELECT MAX(id) FROM messages");
    if (!step(first.get()) || !step(last.get()) || sqlite3_column_type(first.get(), 0) == SQLITE_NULL) return {1, 0};
    return {sqlite3_column_int64(first.get(), 0), sqlite3_column_int64(last.get(), 0)};
  }

  std::size_t row_bound() const {
    const auto [low, high] = id_range();
    return high >= low && high - low < (sqlite3_int64{1} << 40) ? static_cast<std::size_t>(high - low + 1) : 0;
  }

  static std::string text(sqlite3_stmt* statement, int column) {
    const auto* value = sqlite3_column_text(statement, column);
    return value ? reinterpret_cast<const char*>(value) : "";
  }
};

}  // namespace

ImuLog read_ros2_sqlite(const std::filesystem::path& path, const ReadOptions& options) {
  Bag bag = bag_files(path, options.allow_outside_paths);
  if (bag.storage != "sqlite3" && bag.storage != "mcap")
    throw InputError(path.string(), 0, 0, "unsupported rosbag2 storage '" + bag.storage + "'");
  std::uint64_t bag_bytes = 0;
  for (const auto& file : bag.files) {
    if (!std::filesystem::is_regular_file(file)) throw IoError("cannot read '" + file.string() + "': no such file");
    bag_bytes += std::filesystem::file_size(file);
  }
  // A split bag is one recording: its files are read in the order metadata.yaml lists them into one log.
  detail::ImuCollector collector(options, path.string(), bag.storage == "mcap" ? "mcap" : "ros2-sqlite3", "--topic");
  for (const auto& file : bag.files) {
    if (bag.storage == "mcap") {
      detail::read_mcap_file(file, collector, options);
      continue;
    }
    try {
      SqliteBag(file, collector).read(bag.messages, bag_bytes);
    } catch (const InputError& error) {
      collector.fail_reading(error);
    }
    // The metadata counts the whole bag, which the first file has reserved: nothing more for the others.
    for (auto& entry : bag.messages) entry.second = 0;
  }
  return collector.finish();
}

}  // namespace imutk::io
