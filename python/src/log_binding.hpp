#pragma once
// imutk.Log: one read log (io::ImuLog) held by Python. Its channels are numpy views of the library's own sample
// vectors (read-only, no copy; each view keeps the Log alive).
#include <pybind11/pybind11.h>

#include <cstddef>

#include "imutk/io/log.hpp"

namespace imutk::python {

struct LogHandle {
  io::ImuLog log;
  double read_s = 0.0;  // time read_log took, as the commands' JSON reports it
};

// A Log from a path (read with the keyword arguments, read_options.hpp, on `threads` workers, 0: every core) or
// a Log itself (returned as is).
[[nodiscard]] const LogHandle& log_argument(const pybind11::handle& log_or_path, const pybind11::dict& read_keywords,
                                            std::size_t threads, pybind11::object& keep_alive);

}  // namespace imutk::python
