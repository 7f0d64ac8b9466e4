#pragma once
// The keyword arguments of imutk.read_log (and of every call that reads a log) as io::ReadOptions, with the
// commands' meaning: columns, variable, time_column, time_unit, rate, scale, units, accept_gaps, topic, message,
// time_source.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // as bindings.hpp: every part sees the same casters

#include "imutk/io/reader.hpp"

namespace imutk::python {

// Throws UsageError naming an unknown keyword (and the accepted ones) or a value of the wrong kind.
[[nodiscard]] io::ReadOptions read_options(const pybind11::dict& keywords);

}  // namespace imutk::python
