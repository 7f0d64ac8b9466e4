// ROS 2 bags in the sqlite3 storage (rosbag2_storage_default_plugins): table topics(id, name, type,
// serialization_format, ...) and messages(id, topic_id, timestamp, data), data in CDR. A bag folder names its
// files in metadata.yaml; every file listed is read in order (split bags).
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "byte_cursor.hpp"
#include "imu_collector.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"
#include "ros2_imu.hpp"

namespace imutk::io {
namespace {

using Database = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

struct Bag {
  std::string storage;                         // sqlite3 or mcap
  std::vector<std::filesystem::path> files;
};

Bag bag_files(const std::filesystem::path& path) {
  if (!std::filesystem::is_directory(path)) return {"sqlite3", {path}};
  const auto metadata = path / "metadata.yaml";
  if (!std::filesystem::exists(metadata))
    throw IoError("cannot read '" + path.string() + "': a folder without metadata.yaml is not a ROS 2 bag");
  Bag bag;
  try {
    const YAML::Node info = YAML::LoadFile(metadata.string())["rosbag2_bagfile_information"];
    bag.storage = info["storage_identifier"].as<std::string>();
    for (const auto& file : info["relative_file_paths"]) bag.files.push_back(path / file.as<std::string>());
  } catch (const YAML::Exception& error) {
    throw InputError(metadata.string(), error.mark.line + 1, error.mark.column + 1,
                     "not a rosbag2 metadata file: " + error.msg);
  }
  if (bag.files.empty()) throw InputError(metadata.string(), 0, 0, "relative_file_paths lists no file");
  return bag;
}

class SqliteBag {
 public:
  SqliteBag(const std::filesystem::path& path, detail::ImuCollector& collector)
      : path_(path.string()), db_(open(path_), &sqlite3_close), collector_(collector) {}

  void read() {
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
        if (auto* series = collector_.topic(name, type, imu, detail::ImuChannels::all))
          wanted.push_back({sqlite3_column_int64(topics.get(), 0), name, series});
      }
    }
    Statement messages = prepare("SELECT id, timestamp, data FROM messages WHERE topic_id = ? ORDER BY id");
    for (const auto& topic : wanted) {
      const std::string where = "topic " + topic.name + ", message id ";
      sqlite3_reset(messages.get());
      sqlite3_bind_int64(messages.get(), 1, topic.id);
      while (step(messages.get())) {
        const auto* data = static_cast<const char*>(sqlite3_column_blob(messages.get(), 2));
        const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(messages.get(), 2));
        detail::ByteCursor cursor(std::string_view(data ? data : "", bytes), path_, where,
                                  static_cast<std::uint64_t>(sqlite3_column_int64(messages.get(), 0)), "");
        const detail::ImuMessage imu = detail::decode_ros2_imu(cursor);
        topic.series->add(imu.stamp_ns, sqlite3_column_int64(messages.get(), 1), imu.values);
      }
    }
  }

 private:
  std::string path_;
  Database db_;
  detail::ImuCollector& collector_;

  static sqlite3* open(const std::string& path) {
    sqlite3* db = nullptr;
    const int status = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    if (status != SQLITE_OK) {
      const std::string why = db ? sqlite3_errmsg(db) : sqlite3_errstr(status);
      sqlite3_close(db);
      throw IoError("cannot open '" + path + "': " + why);
    }
    return db;
  }

  [[noreturn]] void fail() const {
    const int code = sqlite3_errcode(db_.get());
    const std::string why = sqlite3_errmsg(db_.get());
    if (code == SQLITE_IOERR || code == SQLITE_CANTOPEN) throw IoError("cannot read '" + path_ + "': " + why);
    throw InputError(path_, 0, 0, "not a readable ROS 2 sqlite3 bag: " + why);
  }

  Statement prepare(const char* sql) const {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql, -1, &statement, nullptr) != SQLITE_OK) fail();
    return {statement, &sqlite3_finalize};
  }

  bool step(sqlite3_stmt* statement) const {
    const int status = sqlite3_step(statement);
    if (status == SQLITE_ROW) return true;
    if (status == SQLITE_DONE) return false;
    fail();
  }

  static std::string text(sqlite3_stmt* statement, int column) {
    const auto* value = sqlite3_column_text(statement, column);
    return value ? reinterpret_cast<const char*>(value) : "";
  }
};

}  // namespace

ImuLog read_ros2_sqlite(const std::filesystem::path& path, const ReadOptions& options) {
  const Bag bag = bag_files(path);
  if (bag.storage == "mcap") {
    if (bag.files.size() != 1)
      throw InputError(path.string(), 0, 0, "split MCAP bags (several files) are not supported; read each file");
    return read_mcap(bag.files.front(), options);
  }
  if (bag.storage != "sqlite3")
    throw InputError(path.string(), 0, 0, "unsupported rosbag2 storage '" + bag.storage + "'");
  detail::ImuCollector collector(options, path.string(), "ros2-sqlite3", "--topic");
  for (const auto& file : bag.files) {
    if (!std::filesystem::is_regular_file(file)) throw IoError("cannot read '" + file.string() + "': no such file");
    collector.expect_messages(static_cast<std::size_t>(std::filesystem::file_size(file) / 400));  // ~ page use
    SqliteBag(file, collector).read();
  }
  return collector.finish();
}

}  // namespace imutk::io
