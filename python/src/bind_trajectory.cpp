// Trajectory as numpy: t, x, u, costate and phase are read-only views of the
// C++ samples (no copy); a Trajectory built from arrays is a guess for a solver.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fieldguide/core/error.hpp"

namespace fieldguide::python {
namespace {

const double* first(std::span<const double> row) {
  return row.empty() ? nullptr : row.data();
}

Trajectory trajectory_from_arrays(const py::object& t, const py::object& x, const py::object& u,
                                  std::vector<std::string> state_names,
                                  std::vector<std::string> control_names, const py::object& phase) {
  const std::vector<double> times = as_vector(t, "t");
  const Eigen::MatrixXd states = as_matrix(x, "x", false), controls = as_matrix(u, "u", false);
  const auto n = static_cast<Eigen::Index>(times.size());
  if (states.rows() != n || controls.rows() != n)
    throw Error("Trajectory: t has " + std::to_string(n) + " samples but x has " +
                    std::to_string(states.rows()) + " rows and u " +
                    std::to_string(controls.rows()),
                "give one row of x and of u per time");
  if (states.cols() != static_cast<Eigen::Index>(state_names.size()) ||
      controls.cols() != static_cast<Eigen::Index>(control_names.size()))
    throw Error("Trajectory: x has " + std::to_string(states.cols()) + " columns for " +
                    std::to_string(state_names.size()) + " state names, u " +
                    std::to_string(controls.cols()) + " for " +
                    std::to_string(control_names.size()) + " control names",
                "name every column (problem.info.state_names, problem.info.control_names)");
  std::vector<double> phases =
      phase.is_none() ? std::vector<double>(times.size(), 0.0) : as_vector(phase, "phase");
  if (phases.size() != times.size()) throw Error("Trajectory: phase needs one entry per sample");
  Trajectory out(std::move(state_names), std::move(control_names));
  std::vector<double> xi(states.cols()), ui(controls.cols());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < states.cols(); ++k) xi[k] = states(i, k);
    for (Eigen::Index k = 0; k < controls.cols(); ++k) ui[k] = controls(i, k);
    out.append(static_cast<int>(phases[i]), times[i], xi, ui);
  }
  return out;
}

}  // namespace

void bind_trajectory(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory",
                         "Samples of a solution in time order: t (n,), x (n, states), "
                         "u (n, controls), costate (n, states) when the solver gives it, and "
                         "phase (n,). A phase boundary is two samples at the same t.")
      .def(py::init(&trajectory_from_arrays), py::arg("t"), py::arg("x"), py::arg("u"),
           py::arg("state_names"), py::arg("control_names"), py::arg("phase") = py::none(),
           "A trajectory from arrays, e.g. a guess for solve_collocation.")
      .def_property_readonly("t",
                             [](const py::object& self) {
                               return vector_view(self.cast<const Trajectory&>().times(), self);
                             })
      .def_property_readonly("x",
                             [](const py::object& self) {
                               const auto& tr = self.cast<const Trajectory&>();
                               return matrix_view(tr.empty() ? nullptr : first(tr.state(0)),
                                                  tr.size(), tr.num_states(), self);
                             })
      .def_property_readonly("u",
                             [](const py::object& self) {
                               const auto& tr = self.cast<const Trajectory&>();
                               return matrix_view(tr.empty() ? nullptr : first(tr.control(0)),
                                                  tr.size(), tr.num_controls(), self);
                             })
      .def_property_readonly(
          "costate",
          [](const py::object& self) -> py::object {
            const auto& tr = self.cast<const Trajectory&>();
            if (!tr.has_costates()) return py::none();
            return matrix_view(tr.empty() ? nullptr : first(tr.costate(0)), tr.size(),
                               tr.num_states(), self);
          },
          "λ at each sample, or None when the solver gives no costates")
      .def_property_readonly("phase",
                             [](const Trajectory& tr) {
                               py::array_t<int> out(static_cast<py::ssize_t>(tr.size()));
                               for (std::size_t i = 0; i < tr.size(); ++i)
                                 out.mutable_at(i) = tr.phase(i);
                               return out;
                             })
      .def_property_readonly("state_names", &Trajectory::state_names)
      .def_property_readonly("control_names", &Trajectory::control_names)
      .def("state_at", &Trajectory::state_at, py::arg("t"),
           "States at time t, linear inside the phase holding t (clamped at the ends).")
      .def("control_at", &Trajectory::control_at, py::arg("t"))
      .def("phase_boundaries", &Trajectory::phase_boundaries)
      .def("__len__", &Trajectory::size)
      .def("__repr__", [](const Trajectory& tr) {
        std::string s = "<fieldguide.Trajectory: " + std::to_string(tr.size()) + " samples";
        if (!tr.empty())
          s += ", t in [" + std::to_string(tr.initial_time()) + ", " +
               std::to_string(tr.final_time()) + "]";
        return s + ">";
      });
}

}  // namespace fieldguide::python
