// Shared pieces of the Python bindings: one bind_* function per area, and the
// conversions between numpy arrays and the library's vectors and matrices.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fieldguide/core/trajectory.hpp"

namespace fieldguide::python {

namespace py = pybind11;

void bind_problems(py::module_& m);
void bind_trajectory(py::module_& m);
void bind_solver_options(py::module_& m);
void bind_solvers(py::module_& m);
void bind_kriging(py::module_& m);
void bind_guidance(py::module_& m);

/// A read-only rows × cols view of row-major data owned by `owner` (the
/// Python object whose C++ value holds the data): no copy, and the data
/// stays alive as long as the view does.
py::array_t<double> matrix_view(const double* data, py::ssize_t rows, py::ssize_t cols,
                                py::handle owner);
/// The same for a vector.
py::array_t<double> vector_view(const std::vector<double>& data, py::handle owner);

/// Any array-like of numbers as a C-contiguous float64 array (a copy only when
/// the dtype or the layout differ). Throws TypeError naming `what` for
/// anything that is not numbers (strings, objects, ragged lists).
py::array_t<double, py::array::c_style> as_float_array(const py::handle& obj, const char* what);

/// A 2-D matrix (a 1-D array of n values counts as one row when `row_if_1d`,
/// else as one column). Throws ValueError naming `what` for other shapes.
Eigen::MatrixXd as_matrix(const py::handle& obj, const char* what, bool row_if_1d);

/// A 1-D vector of numbers.
std::vector<double> as_vector(const py::handle& obj, const char* what);

/// Rows of a (rows × width) array as a list of vectors (an empty list for None).
std::vector<std::vector<double>> as_rows(const py::handle& obj, const char* what);

}  // namespace fieldguide::python
