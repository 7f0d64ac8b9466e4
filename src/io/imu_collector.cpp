#include "imu_collector.hpp"

#include <algorithm>
#include <utility>

#include "column_memory.hpp"
#include "finish.hpp"

namespace imutk::io::detail {
namespace {

bool carries(ImuChannels carried, std::size_t channel) {
  return carried == ImuChannels::all || (carried == ImuChannels::gyro ? channel < 3 : channel >= 3);
}

std::string carried_names(ImuChannels carried) {
  std::string names;
  for (std::size_t c = 0; c < 6; ++c)
    if (carries(carried, c)) names += std::string(names.empty() ? "" : ", ") + imu_channel_names[c];
  return names;
}

}  // namespace

ImuSeries::ImuSeries(const ReadOptions& options, ImuChannels carried)
    : carried_(carried),
      use_receive_(options.time_source == TimeSource::receive),
      receive_fallback_(!use_receive_) {
  if (options.columns.empty()) {
    for (std::size_t c = 0; c < 6; ++c)
      if (carries(carried, c)) kept_.push_back(c);
  } else {
    for (const auto& column : options.columns) {
      const auto found = std::find(imu_channel_names.begin(), imu_channel_names.end(), column);
      const auto c = static_cast<std::size_t>(found - imu_channel_names.begin());
      if (found == imu_channel_names.end() || !carries(carried, c)) {
        if (missing_column.empty()) missing_column = column;
        continue;
      }
      kept_.push_back(c);
    }
  }
  values_.resize(kept_.size());
}

void ImuSeries::reserve(std::size_t messages) {
  if (messages <= capacity_) return;
  reserve_column(time_, messages);
  if (receive_fallback_) reserve_column(fallback_time_, messages);
  for (auto& values : values_) reserve_column(values, messages);
  capacity_ = messages;
}

void ImuSeries::grow() { reserve(std::max<std::size_t>(2 * capacity_, 4096)); }

void ImuSeries::drop_fallback() {
  receive_fallback_ = false;
  std::vector<double>().swap(fallback_time_);
}

ImuCollector::ImuCollector(const ReadOptions& options, std::string source, std::string format, std::string flag)
    : options_(options),
      wanted_(flag == "--topic" ? options.topic : options.message),
      source_(std::move(source)),
      format_(std::move(format)),
      flag_(std::move(flag)) {
  validate_options(options);
}

ImuSeries* ImuCollector::topic(const std::string& name, const std::string& type, bool is_imu, ImuChannels carried,
                               std::size_t messages) {
  auto [entry, added] = topics_.try_emplace(name);
  Topic& topic = entry->second;
  if (added) {
    topic.type = type;
    topic.is_imu = is_imu;
    if (is_imu && (wanted_.empty() || wanted_ == name)) {
      topic.series = std::make_unique<ImuSeries>(options_, carried);
      topic.series->reserve(messages > 0 ? messages : std::exchange(expected_, 0));
    }
  } else if (topic.series && messages > 0) {
    topic.series->reserve(topic.series->size() + messages);  // the same topic in the next file of a split bag
  }
  return topic.series.get();
}

std::string ImuCollector::imu_topic_list() const {
  std::string list;
  for (const auto& [name, topic] : topics_)
    if (topic.is_imu) list += std::string(list.empty() ? "" : ", ") + name + " (" + topic.type + ")";
  return list.empty() ? "none" : list;
}

void ImuCollector::project(double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0)) return;
  for (auto& entry : topics_)
    if (ImuSeries* series = entry.second.series.get(); series && series->size() > 0)
      series->reserve(static_cast<std::size_t>(static_cast<double>(series->size()) / fraction * 1.05) + 1024);
}

void ImuCollector::fail_reading(const InputError& error) const {
  std::string name = wanted_;
  if (name.empty()) {
    std::size_t imu = 0;
    for (const auto& [topic_name, topic] : topics_)
      if (topic.is_imu) name = topic_name, ++imu;
    if (imu != 1) name.clear();
  }
  if (name.empty() || error.problem().find(name) != std::string::npos) throw error;
  const auto found = topics_.find(name);
  const std::size_t read = found != topics_.end() && found->second.series ? found->second.series->size() : 0;
  throw InputError(error.file(), error.line(), error.column(),
                   error.problem() + " (reading topic " + name + ", after " + std::to_string(read) + " of its messages)");
}

ImuLog ImuCollector::finish() {
  const std::string present = "IMU topics present: " + imu_topic_list();
  std::string chosen = wanted_;
  if (chosen.empty()) {
    std::vector<std::string> imu;
    for (const auto& [name, topic] : topics_)
      if (topic.is_imu) imu.push_back(name);
    if (imu.empty()) {
      std::string all;
      for (const auto& [name, topic] : topics_) all += std::string(all.empty() ? "" : ", ") + name + " (" + topic.type + ")";
      throw InputError(source_, 0, 0, "no IMU topic; topics present: " + (all.empty() ? "none" : all));
    }
    if (imu.size() > 1) throw UsageError(source_ + ": several IMU topics; choose one with " + flag_ + ": " + present);
    chosen = imu.front();
  }
  const auto found = topics_.find(chosen);
  if (found == topics_.end()) throw UsageError(source_ + ": no topic '" + chosen + "'; " + present);
  Topic& topic = found->second;
  if (!topic.is_imu)
    throw InputError(source_, 0, 0,
                     "topic " + chosen + " is " + topic.type + ", not an IMU message type; " + present);
  ImuSeries& series = *topic.series;
  if (!series.missing_column.empty())
    throw InputError(source_, 0, 0,
                     "topic " + chosen + ": no channel '" + series.missing_column + "' (it has " +
                         carried_names(series.carried_) + ")");
  if (series.size() == 0) throw InputError(source_, 0, 0, "topic " + chosen + " has no messages");

  RecordingSource recording{format_, chosen, topic.type, series.size(), "header", ""};
  const bool stamps_zero = series.receive_fallback_;  // still kept: every header stamp was zero
  if (series.use_receive_ || stamps_zero) recording.time_source = "receive";
  if (stamps_zero)
    recording.note = "header stamps are all zero; the receive (log) time is used";

  DecodedLog decoded;
  decoded.source = source_;
  decoded.time_s = std::move(stamps_zero ? series.fallback_time_ : series.time_);
  decoded.time_origin_s =
      static_cast<double>(stamps_zero || series.use_receive_ ? series.first_receive_ns_ : series.first_header_ns_) * 1e-9;
  for (std::size_t k = 0; k < series.kept_.size(); ++k) {
    const std::size_t c = series.kept_[k];
    Channel channel{imu_channel_names[c], imu_channel_units[c], std::move(series.values_[k])};
    if (const double scale = scale_for(options_, channel.name); scale != 1.0)
      for (auto& v : channel.samples) v *= scale;
    if (!options_.units.empty()) channel.units = options_.units;
    decoded.channels.push_back(std::move(channel));
  }
  ImuLog log = finish_log(std::move(decoded), options_, {});
  log.recording = std::move(recording);
  return log;
}

}  // namespace imutk::io::detail
