#pragma once
// numpy arrays at the boundary: a 1-D float64 view of the caller's array (no copy when it is already contiguous
// float64), and vectors handed to numpy without copying (the vector moves into the array's owner).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "imutk/core/error.hpp"

namespace imutk::python {

using Samples = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// The samples of a 1-D array; UsageError naming `what` for any other shape.
inline std::span<const double> samples_of(const Samples& array, const std::string& what) {
  if (array.ndim() != 1)
    throw UsageError(what + " must be a 1-D array of samples, got " + std::to_string(array.ndim()) + " dimensions");
  return {array.data(), static_cast<std::size_t>(array.shape(0))};
}

// A numpy array owning `values` (moved, not copied).
template <class T>
pybind11::array_t<T> to_numpy(std::vector<T>&& values) {
  auto* owner = new std::vector<T>(std::move(values));
  pybind11::capsule free_owner(owner, [](void* pointer) { delete static_cast<std::vector<T>*>(pointer); });
  return pybind11::array_t<T>(static_cast<pybind11::ssize_t>(owner->size()), owner->data(), free_owner);
}

}  // namespace imutk::python
