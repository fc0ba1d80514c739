// numpy ⇄ library conversions (see bindings.hpp).
#include <cstring>

#include "bindings.hpp"
#include "fieldguide/core/error.hpp"

namespace fieldguide::python {

py::array_t<double> matrix_view(const double* data, py::ssize_t rows, py::ssize_t cols,
                                py::handle owner) {
  static const double empty = 0.0;  // numpy needs a pointer even for a 0 × n view
  const auto item = static_cast<py::ssize_t>(sizeof(double));
  py::array_t<double> view({rows, cols}, {cols * item, item}, data ? data : &empty, owner);
  view.attr("setflags")(py::arg("write") = false);  // the solution is a record, not a buffer
  return view;
}

py::array_t<double> vector_view(const std::vector<double>& data, py::handle owner) {
  static const double empty = 0.0;
  const auto n = static_cast<py::ssize_t>(data.size());
  py::array_t<double> view({n}, {static_cast<py::ssize_t>(sizeof(double))},
                           data.empty() ? &empty : data.data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

py::array_t<double, py::array::c_style> as_float_array(const py::handle& obj, const char* what) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  // numpy would turn a string into an array of one string and then fail to
  // cast it deep inside; refuse it here with the argument's name.
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) || obj.is_none())
    throw py::type_error(std::string(what) + " must be an array of numbers, got " +
                         std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  try {
    py::array raw = py::array::ensure(obj);
    if (!raw) throw py::error_already_set();
    const char kind = raw.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
      throw py::type_error(std::string(what) + " must be an array of numbers, got dtype " +
                           std::string(py::str(raw.dtype())));
    Array a = Array::ensure(raw);
    if (!a) throw py::error_already_set();
    return a;
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_TypeError) && std::string(e.what()).find(what) != std::string::npos) throw;
    throw py::type_error(std::string(what) + " must be an array of numbers (" + e.what() + ")");
  }
}

Eigen::MatrixXd as_matrix(const py::handle& obj, const char* what, bool row_if_1d) {
  const auto a = as_float_array(obj, what);
  if (a.ndim() != 1 && a.ndim() != 2)
    throw py::value_error(std::string(what) + " must be 1-D or 2-D, got " +
                          std::to_string(a.ndim()) + " dimensions");
  const py::ssize_t rows = a.ndim() == 2 ? a.shape(0) : (row_if_1d ? 1 : a.shape(0));
  const py::ssize_t cols = a.ndim() == 2 ? a.shape(1) : (row_if_1d ? a.shape(0) : 1);
  Eigen::MatrixXd out(rows, cols);
  const double* p = a.data();
  for (py::ssize_t i = 0; i < rows; ++i)
    for (py::ssize_t j = 0; j < cols; ++j) out(i, j) = p[i * cols + j];
  return out;
}

std::vector<double> as_vector(const py::handle& obj, const char* what) {
  const auto a = as_float_array(obj, what);
  if (a.ndim() > 1)
    throw py::value_error(std::string(what) + " must be 1-D, got shape with " +
                          std::to_string(a.ndim()) + " dimensions");
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::vector<std::vector<double>> as_rows(const py::handle& obj, const char* what) {
  if (obj.is_none()) return {};
  const Eigen::MatrixXd m = as_matrix(obj, what, true);
  std::vector<std::vector<double>> rows(m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) rows[i].push_back(m(i, j));
  return rows;
}

}  // namespace fieldguide::python
