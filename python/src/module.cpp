// The extension module fieldguide._fieldguide; the package fieldguide
// re-exports it (python/fieldguide/__init__.py).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "fieldguide/core/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_fieldguide, m) {
  m.doc() =
      "fieldguide: guess-free trajectory optimization, Gauss pseudospectral collocation, "
      "fields of extremals and kriging feedback laws (C++ core).";
  // A request the library cannot carry out is bad input: ValueError, with the
  // library's hint on a second line. Other C++ exceptions keep pybind11's
  // mapping (std::runtime_error → RuntimeError, std::bad_alloc → MemoryError).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fieldguide::Error& e) {
      std::string message = e.what();
      if (!e.hint().empty()) message += "\nhint: " + e.hint();
      PyErr_SetString(PyExc_ValueError, message.c_str());
    }
  });
  fieldguide::python::bind_problems(m);
  fieldguide::python::bind_trajectory(m);
  fieldguide::python::bind_solver_options(m);
  fieldguide::python::bind_solvers(m);
  fieldguide::python::bind_kriging(m);
  fieldguide::python::bind_guidance(m);
}
