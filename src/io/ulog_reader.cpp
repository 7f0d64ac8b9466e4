// PX4 ULog (https://docs.px4.io/main/en/dev_log/ulog_file_format.html): a 16-byte header, then messages of
// {uint16 size, uint8 type, size bytes}. Formats ('F') give each topic's packed field layout, subscriptions ('A')
// map a msg_id to a topic and instance, data ('D') carry one sample. IMU samples come from sensor_combined
// (gyro_rad, accelerometer_m_s2) or from sensor_gyro / sensor_accel (x, y, z), each instance its own topic.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "byte_cursor.hpp"
#include "file_window.hpp"
#include "imu_collector.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io {
namespace {

using detail::ByteCursor;

constexpr std::string_view magic{"ULog\x01\x12\x35", 7};
constexpr std::size_t file_header_size = 16;
constexpr std::size_t message_header_size = 3;

struct Field {
  std::string type;   // base type, without the array size
  std::string name;
  std::size_t count;  // 1 for scalars
};

std::size_t primitive_size(const std::string& type) {
  static const std::map<std::string, std::size_t, std::less<>> sizes{
      {"int8_t", 1},  {"uint8_t", 1},  {"bool", 1},     {"char", 1},     {"int16_t", 2}, {"uint16_t", 2},
      {"int32_t", 4}, {"uint32_t", 4}, {"float", 4},    {"int64_t", 8},  {"uint64_t", 8}, {"double", 8}};
  const auto found = sizes.find(type);
  return found == sizes.end() ? 0 : found->second;
}

// Where the IMU values and times sit in one topic's data, once its format is known.
struct Layout {
  detail::ImuChannels carried = detail::ImuChannels::all;
  std::array<std::optional<std::size_t>, 6> value_offsets;  // float fields
  std::size_t timestamp_offset = 0;                          // uint64 microseconds, the logger's time
  std::optional<std::size_t> sample_time_offset;             // timestamp_sample, when the topic has it
  std::size_t needed = 0;                                    // bytes a sample must have to hold all of these
};

struct Subscription {
  std::string topic;  // name:instance
  detail::ImuSeries* series = nullptr;
  const Layout* layout = nullptr;
};

class UlogReader {
 public:
  UlogReader(const std::filesystem::path& path, const ReadOptions& options)
      : source_(path.string()), file_(path),
        collector_(with_instance(options), source_, "ulog", "--message") {}

  ImuLog read() {
    const std::uint64_t size = file_.size();
    if (size < file_header_size || file_.view(0, magic.size()) != magic)
      throw InputError(source_, 0, 0, "not a ULog file (no ULog magic)");
    std::uint64_t offset = file_header_size;
    while (offset < size) {
      if (size - offset < message_header_size)
        throw InputError(source_, 0, 0, "truncated at byte " + std::to_string(offset) + ": a message header is cut");
      ByteCursor head(file_.view(offset, message_header_size), source_, "message", offset);
      const auto length = head.number<std::uint16_t>("message size");
      const auto type = head.number<std::uint8_t>("message type");
      const std::uint64_t content = offset + message_header_size;
      if (length > size - content)
        throw InputError(source_, 0, 0,
                         std::string("message '") + static_cast<char>(type) + "' at byte " + std::to_string(offset) +
                             " claims " + std::to_string(length) + " bytes but only " + std::to_string(size - content) +
                             " remain (truncated file?)");
      if (type == 'F' || type == 'A' || type == 'D' || type == 'B') {
        ByteCursor message(file_.view(content, length), source_, "message at byte ", offset, "");
        if (type == 'F') read_format(message);
        if (type == 'A') read_subscription(message);
        if (type == 'D') read_data(message);
        if (type == 'B') read_flags(message);
      }
      offset = content + length;
    }
    return collector_.finish();
  }

 private:
  std::string source_;
  detail::FileWindow file_;
  ReadOptions with_instance_;  // the options with --message completed to name:instance
  detail::ImuCollector collector_;
  std::map<std::string, std::vector<Field>> formats_;
  std::map<std::string, Layout> layouts_;
  std::map<std::uint16_t, Subscription> subscriptions_;

  const ReadOptions& with_instance(const ReadOptions& options) {
    with_instance_ = options;
    if (!options.message.empty() && options.message.find(':') == std::string::npos)
      with_instance_.message += ":0";
    return with_instance_;
  }

  static void read_flags(ByteCursor& message) {
    message.skip(8, "compatible flags");
    const std::string_view incompatible = message.take(8, "incompatible flags");
    // Bit 0 of the first byte (appended data) keeps the file readable from the start; any other bit does not.
    if ((static_cast<unsigned char>(incompatible[0]) & ~1u) != 0 ||
        incompatible.substr(1).find_first_not_of('\0') != std::string_view::npos)
      message.fail("the file uses incompatible ULog features this reader does not know");
  }

  void read_format(ByteCursor& message) {
    const std::string_view text = message.take(message.remaining(), "format");
    const auto colon = text.find(':');
    if (colon == std::string_view::npos) message.fail("format without a ':' after its name");
    std::vector<Field> fields;
    std::string_view rest = text.substr(colon + 1);
    while (!rest.empty()) {
      const auto semicolon = rest.find(';');
      const std::string_view item = rest.substr(0, semicolon);
      rest = semicolon == std::string_view::npos ? std::string_view{} : rest.substr(semicolon + 1);
      if (item.empty()) continue;
      const auto space = item.find(' ');
      if (space == std::string_view::npos) message.fail("field '" + std::string(item) + "' has no type");
      std::string type(item.substr(0, space));
      std::size_t count = 1;
      if (const auto bracket = type.find('['); bracket != std::string::npos) {
        count = std::strtoull(type.c_str() + bracket + 1, nullptr, 10);
        type.resize(bracket);
        if (count == 0) message.fail("field '" + std::string(item) + "' has no array size");
      }
      fields.push_back({type, std::string(item.substr(space + 1)), count});
    }
    formats_[std::string(text.substr(0, colon))] = std::move(fields);
  }

  // The packed size of a format, nested formats included (depth-limited against cycles).
  std::optional<std::size_t> size_of(const std::string& type, int depth = 0) const {
    if (const std::size_t size = primitive_size(type)) return size;
    const auto found = formats_.find(type);
    if (found == formats_.end() || depth > 16) return std::nullopt;
    std::size_t total = 0;
    for (const auto& field : found->second) {
      const auto size = size_of(field.type, depth + 1);
      if (!size) return std::nullopt;
      total += *size * field.count;
    }
    return total;
  }

  // The layout of an IMU topic, or nullptr when the format lacks the fields (then it is listed but not IMU).
  const Layout* layout_of(const std::string& name, ByteCursor& message) {
    if (const auto found = layouts_.find(name); found != layouts_.end()) return &found->second;
    const auto format = formats_.find(name);
    if (format == formats_.end()) message.fail("subscription to " + name + ", whose format was not defined");
    Layout layout;
    layout.carried = name == "sensor_gyro" ? detail::ImuChannels::gyro
                     : name == "sensor_accel" ? detail::ImuChannels::accel
                                              : detail::ImuChannels::all;
    std::optional<std::size_t> timestamp;
    std::size_t offset = 0;
    for (const auto& field : format->second) {
      const auto size = size_of(field.type);
      if (!size) message.fail("format " + name + ": field " + field.name + " has an unknown type " + field.type);
      const auto place = [&](int first, std::size_t count) {
        if (field.type != "float" || field.count != count)
          message.fail("format " + name + ": field " + field.name + " is not float" + (count > 1 ? "[3]" : ""));
        for (std::size_t k = 0; k < count; ++k)
          layout.value_offsets[static_cast<std::size_t>(first) + k] = offset + 4 * k;
      };
      const bool uint64 = field.type == "uint64_t" && field.count == 1;
      if (field.name == "timestamp" && uint64) timestamp = offset;
      if (field.name == "timestamp_sample" && uint64) layout.sample_time_offset = offset;
      if (name == "sensor_combined") {
        if (field.name == "gyro_rad") place(0, 3);
        if (field.name == "accelerometer_m_s2") place(3, 3);
      } else {
        const int first = layout.carried == detail::ImuChannels::gyro ? 0 : 3;
        if (field.name == "x") place(first, 1);
        if (field.name == "y") place(first + 1, 1);
        if (field.name == "z") place(first + 2, 1);
      }
      offset += *size * field.count;
    }
    const int first = layout.carried == detail::ImuChannels::accel ? 3 : 0;
    const int last = layout.carried == detail::ImuChannels::gyro ? 3 : 6;
    for (int c = first; c < last; ++c)
      if (!layout.value_offsets[static_cast<std::size_t>(c)]) message.fail("format " + name + " lacks an IMU axis");
    if (!timestamp) message.fail("format " + name + " has no uint64_t timestamp");
    layout.timestamp_offset = *timestamp;
    layout.needed = std::max(*timestamp, layout.sample_time_offset.value_or(0)) + 8;
    for (const auto& value : layout.value_offsets)
      if (value) layout.needed = std::max(layout.needed, *value + 4);
    return &layouts_.emplace(name, layout).first->second;
  }

  void read_subscription(ByteCursor& message) {
    const auto instance = message.number<std::uint8_t>("multi_id");
    const auto id = message.number<std::uint16_t>("msg_id");
    std::string name(message.take(message.remaining(), "message name"));
    if (const auto nul = name.find('\0'); nul != std::string::npos) name.resize(nul);
    const std::string topic = name + ":" + std::to_string(instance);
    const bool imu = name == "sensor_combined" || name == "sensor_gyro" || name == "sensor_accel";
    Subscription subscription{topic, nullptr, nullptr};
    if (imu) {
      subscription.layout = layout_of(name, message);
      subscription.series = collector_.topic(topic, name, true, subscription.layout->carried);
    } else {
      collector_.topic(topic, name, false, detail::ImuChannels::all);
    }
    subscriptions_[id] = subscription;
  }

  void read_data(ByteCursor& message) {
    const auto id = message.number<std::uint16_t>("msg_id");
    const auto found = subscriptions_.find(id);
    if (found == subscriptions_.end()) message.fail("data for msg_id " + std::to_string(id) + " without a subscription");
    const Subscription& subscription = found->second;
    if (!subscription.series) return;
    const Layout& layout = *subscription.layout;
    const std::string_view data = message.take(message.remaining(), "data");
    if (data.size() < layout.needed)
      message.fail(subscription.topic + " sample " + std::to_string(subscription.series->size() + 1) + " has " +
                   std::to_string(data.size()) + " bytes, its format needs " + std::to_string(layout.needed));
    const auto u64 = [&](std::size_t at) {
      std::uint64_t value;
      std::memcpy(&value, data.data() + at, sizeof value);
      if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max() / 1000))
        message.fail(subscription.topic + " timestamp of " + std::to_string(value) +
                     " us is beyond what nanoseconds in 64 bits hold");
      return static_cast<std::int64_t>(value) * 1000;  // microseconds to ns
    };
    std::array<double, 6> values{};
    for (std::size_t c = 0; c < 6; ++c) {
      if (!layout.value_offsets[c]) continue;
      float value;
      std::memcpy(&value, data.data() + *layout.value_offsets[c], sizeof value);
      values[c] = value;
    }
    const std::int64_t logged = u64(layout.timestamp_offset);
    subscription.series->add(layout.sample_time_offset ? u64(*layout.sample_time_offset) : logged, logged, values);
  }
};

}  // namespace

ImuLog read_ulog(const std::filesystem::path& path, const ReadOptions& options) {
  return UlogReader(path, options).read();
}

}  // namespace imutk::io
