// Problems from Python: the registry, a problem's statement (names, phases,
// bounds, the uncertainty box) and its sizes. What a problem *is* is exposed;
// the settings the dissertation used for it are not part of the Python API.
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "fieldguide/app/problem_plugin.hpp"
#include "fieldguide/app/problem_registry.hpp"

namespace fieldguide::python {
namespace {

std::string interval_repr(const Interval& i) {
  std::ostringstream s;
  s.precision(17);
  s << "Interval(" << i.lower << ", " << i.upper << ")";
  return s.str();
}

void bind_interval(py::module_& m) {
  py::class_<Interval>(m, "Interval", "A closed interval [lower, upper]; ±inf for no bound.")
      .def(py::init([](double lower, double upper) {
             return Interval{lower, upper};
           }),
           py::arg("lower") = -kInf, py::arg("upper") = kInf)
      .def_readwrite("lower", &Interval::lower)
      .def_readwrite("upper", &Interval::upper)
      .def_property_readonly("is_fixed", &Interval::is_fixed)
      .def_property_readonly("is_bounded", &Interval::is_bounded)
      .def("__contains__", &Interval::contains)
      .def("__iter__", [](const Interval& i) { return py::iter(py::make_tuple(i.lower, i.upper)); })
      .def("__eq__", [](const Interval& a,
                        const Interval& b) { return a.lower == b.lower && a.upper == b.upper; })
      .def("__repr__", &interval_repr);
}

void bind_info(py::module_& m) {
  py::class_<PhaseInfo>(m, "Phase", "One phase of a problem: its duration and bounds.")
      .def_readonly("name", &PhaseInfo::name)
      .def_readonly("duration", &PhaseInfo::duration, "bounds on the phase's duration")
      .def_readonly("control_bounds", &PhaseInfo::control_bounds, "one Interval per control")
      .def_readonly("state_bounds", &PhaseInfo::state_bounds, "one Interval per state (or none)")
      .def("__repr__", [](const PhaseInfo& p) {
        return "Phase(name='" + p.name + "', duration=" + interval_repr(p.duration) + ")";
      });
  py::class_<ProblemSizes>(m, "ProblemSizes", "Lengths of a problem's vectors.")
      .def_readonly("states", &ProblemSizes::states)
      .def_readonly("controls", &ProblemSizes::controls)
      .def_readonly("parameters", &ProblemSizes::parameters)
      .def_readonly("terminal", &ProblemSizes::terminal)
      .def_readonly("terminal_inequality", &ProblemSizes::terminal_inequality)
      .def_readonly("path", &ProblemSizes::path);
  py::class_<ProblemInfo>(m, "ProblemInfo", "What a problem states: names, phases, bounds, box.")
      .def_readonly("id", &ProblemInfo::id)
      .def_readonly("title", &ProblemInfo::title)
      .def_readonly("source", &ProblemInfo::source)
      .def_readonly("variant", &ProblemInfo::variant)
      .def_readonly("state_names", &ProblemInfo::state_names)
      .def_readonly("control_names", &ProblemInfo::control_names)
      .def_readonly("parameter_names", &ProblemInfo::parameter_names)
      .def_readonly("terminal_names", &ProblemInfo::terminal_names)
      .def_readonly("path_names", &ProblemInfo::path_names)
      .def_readonly("phases", &ProblemInfo::phases)
      .def_readonly("initial_time", &ProblemInfo::initial_time)
      .def_readonly("initial_state", &ProblemInfo::initial_state)
      .def_readonly("parameter_bounds", &ProblemInfo::parameter_bounds)
      .def_property_readonly(
          "box", [](const ProblemInfo& i) { return i.field.box; },
          "the uncertainty box of the initial conditions (one Interval per sampled variable)")
      .def_property_readonly("box_names", [](const ProblemInfo& i) { return i.field.box_names; })
      .def_property_readonly("final_time", &ProblemInfo::final_time,
                             "bounds on t_f implied by the phase durations")
      .def_property_readonly("is_game", &ProblemInfo::is_game)
      .def("__repr__", [](const ProblemInfo& i) { return "ProblemInfo(id='" + i.id + "')"; });
}

void bind_problem(py::module_& m) {
  py::class_<Problem>(m, "Problem",
                      "An optimal control problem (or game). Built by a ProblemRegistry; its "
                      "functions are C++ with exact derivatives.")
      .def_property_readonly("id", &Problem::id)
      .def_property_readonly("info", &Problem::info, py::return_value_policy::reference_internal)
      .def_property_readonly("sizes", &Problem::sizes, py::return_value_policy::reference_internal)
      .def_property_readonly("is_static", &Problem::is_static)
      .def_property_readonly("is_game", [](const Problem& p) { return p.info().is_game(); })
      .def_property_readonly("has_optimal_control", &Problem::has_optimal_control,
                             "True when indirect shooting can solve it (u* given)")
      .def(
          "initial_state_from",
          [](const Problem& p, const py::object& sample) {
            return p.initial_state_from(as_vector(sample, "sample"));
          },
          py::arg("sample"), "The initial state for a point of the uncertainty box.")
      .def("__repr__", [](const Problem& p) {
        return "<fieldguide.Problem '" + p.id() + "': " + std::to_string(p.sizes().states) +
               " states, " + std::to_string(p.sizes().controls) + " controls, " +
               std::to_string(p.info().phases.size()) + " phases>";
      });
}

app::ProblemVariants variants_from_kwargs(const py::kwargs& kwargs) {
  app::ProblemVariants variants;
  for (const auto& [key, value] : kwargs) variants[py::str(key)] = py::str(value);
  return variants;
}

void bind_registry(py::module_& m) {
  py::class_<app::RegisteredProblem>(m, "RegisteredProblem", "One entry of a ProblemRegistry.")
      .def_readonly("id", &app::RegisteredProblem::id)
      .def_readonly("title", &app::RegisteredProblem::title)
      .def_readonly("group", &app::RegisteredProblem::group)
      .def_readonly("variants", &app::RegisteredProblem::variants,
                    "the variant keys make() understands, e.g. 'dimension=D'")
      .def_readonly("field", &app::RegisteredProblem::field,
                    "the FieldRecipe its source recommends (a default one where none is stated)")
      .def_readonly("law", &app::RegisteredProblem::law,
                    "the LawRecipe its source recommends (a default one where none is stated)")
      .def_readonly("swarm", &app::RegisteredProblem::swarm,
                    "the SwarmSolveOptions its source ran (None where none is stated)")
      .def_readonly("collocation_start", &app::RegisteredProblem::collocation_start,
                    "the MeshStart collocation starts from (None: collocation's defaults)")
      .def_property_readonly(
          "has_semi_direct",
          [](const app::RegisteredProblem& e) { return static_cast<bool>(e.semi_direct); },
          "True for a game whose semi-direct form is derived from its struct")
      .def(
          "semi_direct_form",
          [](const app::RegisteredProblem& e, int direct_player) {
            if (!e.semi_direct)
              throw Error("'" + e.id + "' has no semi-direct form derived from its struct");
            SemiDirectOptions o;
            o.direct_player = direct_player;
            return e.semi_direct(o);
          },
          py::arg("direct_player") = 1,
          "The game's semi-direct form as a Problem (direct_player's controls are the NLP's, "
          "the other's come from its necessary conditions); for solve_semi_direct.")
      .def("__repr__", [](const app::RegisteredProblem& e) {
        return "RegisteredProblem(id='" + e.id + "', group='" + e.group + "')";
      });
  py::class_<app::ProblemRegistry>(m, "ProblemRegistry", "The problems fieldguide can name, by id.")
      .def(py::init<>())
      .def(
          "make",
          [](const app::ProblemRegistry& r, const std::string& id, const py::kwargs& kwargs) {
            return r.make(id, variants_from_kwargs(kwargs));
          },
          py::arg("id"),
          "Builds problem `id`; keyword arguments are its variants (e.g. dimension=3). "
          "Raises ValueError for an unknown id (listing the known ones) or variant.")
      .def("ids",
           [](const app::ProblemRegistry& r) {
             std::vector<std::string> ids;
             for (const auto& e : r.entries()) ids.push_back(e.id);
             return ids;
           })
      .def("entries", &app::ProblemRegistry::entries)
      .def(
          "load",
          [](app::ProblemRegistry& r, const std::string& path) {
            return app::load_problem_plugin(r, path);
          },
          py::arg("path"),
          "Adds the problems of a plugin built with fieldguide_add_problem_plugin; returns "
          "their ids. Raises ValueError when it cannot be loaded or an id is already here.")
      .def("__contains__", &app::ProblemRegistry::contains)
      .def("__len__", [](const app::ProblemRegistry& r) { return r.entries().size(); })
      .def("__repr__", [](const app::ProblemRegistry& r) {
        return "<fieldguide.ProblemRegistry: " + std::to_string(r.entries().size()) + " problems>";
      });
  m.attr("__version__") = FIELDGUIDE_VERSION_STRING;
  m.def("builtin_problems", &app::builtin_problems,
        "The dissertation's problems (group 'seed') and the classic benchmarks ('classic').");
}

}  // namespace

void bind_problems(py::module_& m) {
  bind_interval(m);
  bind_info(m);
  bind_problem(m);
  bind_registry(m);
}

}  // namespace fieldguide::python
