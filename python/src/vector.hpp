#pragma once
// The native vector environment's core (vector.cpp), bound into vomcts._core.
#include <pybind11/pybind11.h>

namespace vomcts::python {

/// Adds vomcts._core.VectorCore to `m`.
void bind_vector(pybind11::module_& m);

}  // namespace vomcts::python
