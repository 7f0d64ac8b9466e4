// MATLAB files (v4, v5, v7.3/HDF5) through matio: a numeric vector or matrix, channels along the shorter side
// unless stated, an optional time row or a separate time variable.
#include <matio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>

#include "column_choice.hpp"
#include "column_names.hpp"
#include "finish.hpp"
#include "mat_header.hpp"
#include "matio_diagnostics.hpp"
#include "imutk/core/error.hpp"
#include "imutk/io/reader.hpp"

namespace imutk::io {
namespace {

using detail::join_names;

struct MatCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

const char* class_name(matio_classes type) {
  switch (type) {
    case MAT_C_CELL: return "a cell array";
    case MAT_C_STRUCT: return "a struct";
    case MAT_C_OBJECT: return "an object";
    case MAT_C_CHAR: return "a char array";
    case MAT_C_SPARSE: return "a sparse matrix";
    case MAT_C_FUNCTION: return "a function handle";
    case MAT_C_OPAQUE: return "an opaque object";
    default: return "not numeric";
  }
}

template <typename T>
void convert(const void* data, std::size_t count, std::vector<double>& out) {
  const T* values = static_cast<const T*>(data);
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<double>(values[i]);
}

// All elements in MATLAB's column-major order, as doubles.
std::vector<double> elements(const matvar_t& var) {
  const std::size_t count = var.nbytes / static_cast<std::size_t>(var.data_size);
  std::vector<double> out;
  switch (var.class_type) {
    case MAT_C_DOUBLE: convert<double>(var.data, count, out); break;
    case MAT_C_SINGLE: convert<float>(var.data, count, out); break;
    case MAT_C_INT8: convert<std::int8_t>(var.data, count, out); break;
    case MAT_C_UINT8: convert<std::uint8_t>(var.data, count, out); break;
    case MAT_C_INT16: convert<std::int16_t>(var.data, count, out); break;
    case MAT_C_UINT16: convert<std::uint16_t>(var.data, count, out); break;
    case MAT_C_INT32: convert<std::int32_t>(var.data, count, out); break;
    case MAT_C_UINT32: convert<std::uint32_t>(var.data, count, out); break;
    case MAT_C_INT64: convert<std::int64_t>(var.data, count, out); break;
    case MAT_C_UINT64: convert<std::uint64_t>(var.data, count, out); break;
    default: break;
  }
  return out;
}

bool is_numeric(matio_classes type) {
  switch (type) {
    case MAT_C_DOUBLE: case MAT_C_SINGLE: case MAT_C_INT8: case MAT_C_UINT8: case MAT_C_INT16:
    case MAT_C_UINT16: case MAT_C_INT32: case MAT_C_UINT32: case MAT_C_INT64: case MAT_C_UINT64:
      return true;
    default:
      return false;
  }
}

std::string shape(const matvar_t& var) {
  std::string text;
  for (int d = 0; d < var.rank; ++d) text.append(d > 0 ? "x" : "").append(std::to_string(var.dims[d]));
  return text;
}

class MatReader {
 public:
  MatReader(const std::filesystem::path& path, const ReadOptions& options)
      : path_(path), source_(path.string()), options_(options) {}

  ImuLog read() {
    detail::validate_options(options_);
    decoded_.source = source_;
    detail::quiet_matio();
    open();
    list_variables();
    const std::string name = choose_variable();
    const MatVar var = read_numeric(name, "variable");
    split_channels(*var);
    report_progress(options_.progress, 1.0, "reading");
    return detail::finish_log(std::move(decoded_), options_, {});
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(source_, 0, 0, problem); }

  void open() {
    if (!std::ifstream(path_, std::ios::binary)) throw IoError("cannot open " + source_ + ": " + std::strerror(errno));
    if (std::filesystem::is_directory(path_)) throw IoError("cannot read " + source_ + ": it is a folder");
    detail::check_mat_header(path_, source_);  // also every v5 element: matio reads one cut short silently
    detail::clear_matio_detail();
    mat_.reset(Mat_Open(source_.c_str(), MAT_ACC_RDONLY));
    if (!mat_) fail("not a MATLAB .mat file (or its header is damaged)" + detail::take_matio_detail());
  }

  void list_variables() {
    while (matvar_t* info = Mat_VarReadNextInfo(mat_.get())) {
      const MatVar owned(info);
      if (info->name != nullptr) variables_.emplace_back(info->name);
    }
    Mat_Rewind(mat_.get());
    if (variables_.empty()) fail("the .mat file holds no variables (empty, truncated or damaged)" + detail::take_matio_detail());
  }

  bool has_variable(const std::string& name) const {
    return std::find(variables_.begin(), variables_.end(), name) != variables_.end();
  }

  std::string choose_variable() const {
    if (!options_.variable.empty()) {
      if (!has_variable(options_.variable))
        fail("variable '" + options_.variable + "' not found; the file holds: " + join_names(variables_));
      return options_.variable;
    }
    if (variables_.size() == 1) return variables_.front();
    fail("the file holds " + std::to_string(variables_.size()) + " variables (" + join_names(variables_) +
         "); name the one to read");
  }

  MatVar read_numeric(const std::string& name, const std::string& role) const {
    detail::clear_matio_detail();
    MatVar var(Mat_VarRead(mat_.get(), name.c_str()));
    if (!var) fail("cannot read " + role + " '" + name + "': the file is truncated or damaged" + detail::take_matio_detail());
    if (!is_numeric(var->class_type))
      fail(role + " '" + name + "' is " + class_name(var->class_type) + ", not a numeric matrix");
    if (var->isComplex) fail(role + " '" + name + "' is complex; only real data can be analysed");
    if (var->rank > 2) fail(role + " '" + name + "' has " + std::to_string(var->rank) + " dimensions (" + shape(*var) +
                            "); expected a vector or a matrix");
    if (var->rank < 2 || var->dims[0] == 0 || var->dims[1] == 0) fail(role + " '" + name + "' is empty");
    if (var->data == nullptr || var->data_size <= 0 ||
        var->nbytes != var->dims[0] * var->dims[1] * static_cast<std::size_t>(var->data_size))
      fail("cannot read " + role + " '" + name + "': the file is truncated or damaged" + detail::take_matio_detail());
    return var;
  }

  // Channels along the stated side (or the shorter one); a vector is one channel named after its variable.
  struct Orientation {
    MatLayout layout = MatLayout::cols;
    std::size_t channels = 0, samples = 0;
    bool vector = false;  // one row or one column: a single channel
  };
  Orientation orientation(const matvar_t& var) const {
    const std::size_t rows = var.dims[0], cols = var.dims[1];
    MatLayout layout = options_.mat_layout;
    const bool vector = rows == 1 || cols == 1;
    if (vector) {
      layout = rows == 1 ? MatLayout::rows : MatLayout::cols;
    } else if (layout == MatLayout::detect) {
      if (rows == cols)
        fail("variable '" + std::string(var.name) + "' is a square " + shape(var) +
             " matrix: state whether channels are rows or columns");
      layout = cols > rows ? MatLayout::rows : MatLayout::cols;
    }
    return layout == MatLayout::rows ? Orientation{layout, rows, cols, vector} : Orientation{layout, cols, rows, vector};
  }

  // The channel names (stated, the variable's name for a vector, else c1, c2, ...) as the table the shared
  // column rules choose from.
  detail::ColumnTable channel_table(const matvar_t& var, const Orientation& side) const {
    detail::ColumnTable table;
    table.source = source_;
    table.noun = "channel";
    table.names_stated = true;
    table.time_may_be_elsewhere = true;
    table.names = options_.channel_names;
    if (table.names.empty()) {
      if (side.vector) table.names.emplace_back(var.name);
      else for (std::size_t c = 0; c < side.channels; ++c) table.names.push_back(std::string(1, 'c').append(std::to_string(c + 1)));
    } else if (table.names.size() != side.channels) {
      fail(std::to_string(table.names.size()) + " channel names given, but variable '" + std::string(var.name) +
           "' (" + shape(var) + ") has " + std::to_string(side.channels) + " channel(s) as " +
           (side.layout == MatLayout::rows ? "rows" : "columns"));
    }
    return table;
  }

  // A time that is not a channel: the variable --time-column names, or else one with a time name and one element
  // per sample. Empty when there is none.
  std::string time_variable(const matvar_t& var, const detail::ColumnTable& table, const detail::ColumnChoice& choice,
                            std::size_t samples) const {
    if (!choice.time_elsewhere.empty()) {
      if (!has_variable(choice.time_elsewhere) || choice.time_elsewhere == var.name)
        fail("time column '" + choice.time_elsewhere + "' is neither a channel (" + join_names(table.names) +
             ") nor a variable (" + join_names(variables_) + ")");
      return choice.time_elsewhere;
    }
    if (choice.time != detail::no_column || !options_.time_column.empty()) return "";
    for (const auto& other : variables_)
      if (other != var.name && detail::is_time_name(other) && variable_length(other) == samples) return other;
    return "";
  }

  void split_channels(const matvar_t& var) {
    const Orientation side = orientation(var);
    const detail::ColumnTable table = channel_table(var, side);
    const detail::ColumnChoice choice = detail::choose_columns(table, options_);
    const std::vector<double> all = elements(var);
    const auto channel_values = [&](std::size_t c) {
      std::vector<double> values(side.samples);
      for (std::size_t s = 0; s < side.samples; ++s)
        values[s] = side.layout == MatLayout::rows ? all[c + s * var.dims[0]] : all[s + c * var.dims[0]];
      return values;
    };

    std::vector<double> time;
    std::string time_label;
    TimeUnit time_unit = TimeUnit::s;
    if (choice.time != detail::no_column) {
      time = channel_values(choice.time);
      time_label = "time channel '" + table.names[choice.time] + "'";
      time_unit = detail::time_column_unit(table, choice.time, table.names[choice.time], options_);
    } else if (const std::string name = time_variable(var, table, choice, side.samples); !name.empty()) {
      const MatVar time_var = read_numeric(name, "time variable");
      time = elements(*time_var);
      if (time.size() != side.samples)
        fail("time variable '" + name + "' has " + std::to_string(time.size()) + " elements, but '" +
             std::string(var.name) + "' has " + std::to_string(side.samples) + " samples");
      time_label = "time variable '" + name + "'";
      time_unit = detail::time_column_unit(table, detail::no_column, name, options_);
    }
    if (!time.empty()) decoded_.time_origin_s = time.front() * detail::seconds_per(time_unit);
    to_seconds_from_start(time, time_label, detail::seconds_per(time_unit));

    for (const std::size_t c : choice.channels) {
      Channel channel;
      channel.name = table.names[c];
      channel.units = options_.units;
      channel.samples = c == choice.time ? time : channel_values(c);
      const double scale = detail::scale_for(options_, channel.name);
      for (double& value : channel.samples) {
        if (!std::isfinite(value))
          fail("variable '" + std::string(var.name) + "', channel " + channel.name + ", sample " +
               std::to_string(&value - channel.samples.data() + 1) + ": not a finite number");
        value *= scale;
      }
      decoded_.channels.push_back(std::move(channel));
    }
    decoded_.time_s = std::move(time);
  }

  void to_seconds_from_start(std::vector<double>& time, const std::string& label, double seconds_per_unit) const {
    if (time.empty()) return;
    const double origin = time.front();
    for (std::size_t s = 0; s < time.size(); ++s) {
      if (!std::isfinite(time[s])) fail(label + ", sample " + std::to_string(s + 1) + ": not a finite number");
      time[s] = (time[s] - origin) * seconds_per_unit;
    }
  }

  // Elements of a numeric variable, from its header only; 0 when it is not numeric.
  std::size_t variable_length(const std::string& name) const {
    const MatVar info(Mat_VarReadInfo(mat_.get(), name.c_str()));
    if (!info || !is_numeric(info->class_type) || info->rank != 2) return 0;
    return info->dims[0] * info->dims[1];
  }

  std::filesystem::path path_;
  std::string source_;
  const ReadOptions& options_;
  MatFile mat_;
  std::vector<std::string> variables_;
  detail::DecodedLog decoded_;
};

}  // namespace

ImuLog read_mat(const std::filesystem::path& path, const ReadOptions& options) {
  return MatReader(path, options).read();
}

}  // namespace imutk::io
