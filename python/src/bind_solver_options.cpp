// The solvers' option structs and status enums, field for field as in C++
// (their C++ headers document each default). Keyword construction and repr
// are added in python/fieldguide/__init__.py for every options class alike.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"

namespace fieldguide::python {
namespace {

void bind_enums(py::module_& m) {
  py::enum_<NlpStatus>(m, "NlpStatus", "IPOPT's outcome in five classes.")
      .value("CONVERGED", NlpStatus::Converged)
      .value("ACCEPTABLE", NlpStatus::Acceptable)
      .value("INFEASIBLE", NlpStatus::Infeasible)
      .value("ITERATION_LIMIT", NlpStatus::IterationLimit)
      .value("FAILED", NlpStatus::Failed);
  py::enum_<NlpScaling>(m, "NlpScaling")
      .value("GRADIENT_BASED", NlpScaling::GradientBased)
      .value("USER", NlpScaling::User)
      .value("AUTOMATIC", NlpScaling::Automatic)
      .value("NONE", NlpScaling::None);
  py::enum_<MeshStatus>(m, "MeshStatus", "How mesh refinement ended.")
      .value("FIXED", MeshStatus::Fixed)
      .value("CONVERGED", MeshStatus::Converged)
      .value("ITERATION_LIMIT", MeshStatus::IterationLimit)
      .value("SEGMENT_LIMIT", MeshStatus::SegmentLimit)
      .value("NLP_FAILED", MeshStatus::NlpFailed);
  py::enum_<NaiveStart>(m, "NaiveStart")
      .value("INTERPOLATED", NaiveStart::Interpolated)
      .value("CONSTANT", NaiveStart::Constant)
      .value("FITTED", NaiveStart::Fitted);
  py::enum_<InertiaKind>(m, "Inertia")
      .value("RANDOM", InertiaKind::Random)
      .value("LINEAR", InertiaKind::Linear);
  py::enum_<ControlKind>(m, "ControlKind", "How the swarm parameterizes the controls.")
      .value("NONE", ControlKind::None)
      .value("BSPLINE", ControlKind::BSpline)
      .value("BANG_BANG", ControlKind::BangBang)
      .value("BURN_COAST", ControlKind::BurnCoast);
  py::enum_<PsoTopology>(m, "PsoTopology")
      .value("GLOBAL", PsoTopology::Global)
      .value("RING", PsoTopology::Ring)
      .value("VON_NEUMANN", PsoTopology::VonNeumann)
      .value("NICHES", PsoTopology::Niches);
  py::enum_<PsoUpdate>(m, "PsoUpdate")
      .value("INERTIA", PsoUpdate::Inertia)
      .value("CONSTRICTION", PsoUpdate::Constriction);
  py::enum_<PsoDraw>(m, "PsoDraw")
      .value("PER_COMPONENT", PsoDraw::PerComponent)
      .value("PER_PARTICLE", PsoDraw::PerParticle);
  py::enum_<PathConstraintHandling>(m, "PathConstraintHandling")
      .value("PENALIZED", PathConstraintHandling::Penalized)
      .value("IGNORED", PathConstraintHandling::Ignored);
  py::enum_<SwarmConstraints>(m, "SwarmConstraints",
                              "PENALTY: the seed's multi-stage penalty; EPSILON_LEVEL: objective "
                              "and violation compared apart (Takahama and Sakai).")
      .value("PENALTY", SwarmConstraints::Penalty)
      .value("EPSILON_LEVEL", SwarmConstraints::EpsilonLevel);
  py::enum_<SwarmPolish>(m, "SwarmPolish",
                         "NONE: the swarm's best as it is; SWITCH_TIMES: a bang-bang best's "
                         "switch times optimized in that parameterization.")
      .value("NONE", SwarmPolish::None)
      .value("SWITCH_TIMES", SwarmPolish::SwitchTimes)
      .value("DECISION", SwarmPolish::Decision);
}

void bind_numeric_options(py::module_& m) {
  py::class_<OdeOptions>(m, "OdeOptions", "Adaptive integrator tolerances and limits.")
      .def(py::init<>())
      .def_readwrite("rtol", &OdeOptions::rtol)
      .def_readwrite("atol", &OdeOptions::atol)
      .def_readwrite("initial_step", &OdeOptions::initial_step)
      .def_readwrite("max_step", &OdeOptions::max_step)
      .def_readwrite("max_steps", &OdeOptions::max_steps);
  py::class_<NlpOptions>(m, "NlpOptions", "IPOPT settings (IPOPT's options of the same names).")
      .def(py::init<>())
      .def_readwrite("tolerance", &NlpOptions::tolerance)
      .def_readwrite("acceptable_tolerance", &NlpOptions::acceptable_tolerance)
      .def_readwrite("constraint_tolerance", &NlpOptions::constraint_tolerance)
      .def_readwrite("max_iterations", &NlpOptions::max_iterations)
      .def_readwrite("exact_hessian", &NlpOptions::exact_hessian)
      .def_readwrite("scaling", &NlpOptions::scaling)
      .def_readwrite("order_one_width", &NlpOptions::order_one_width,
                     "AUTOMATIC leaves an NLP whose finite bound widths are all within [1/w, w] "
                     "(and derivatives within order_one_derivative) to IPOPT's gradient-based "
                     "scaling.")
      .def_readwrite("order_one_derivative", &NlpOptions::order_one_derivative)
      .def_readwrite("linear_solver", &NlpOptions::linear_solver)
      .def_readwrite("print_level", &NlpOptions::print_level)
      .def_readwrite("max_cpu_seconds", &NlpOptions::max_cpu_seconds)
      .def("validate", &NlpOptions::validate);
  py::class_<RootOptions>(m, "RootOptions", "Levenberg–Marquardt settings of indirect shooting.")
      .def(py::init<>())
      .def_readwrite("tolerance", &RootOptions::tolerance)
      .def_readwrite("step_tolerance", &RootOptions::step_tolerance)
      .def_readwrite("max_iterations", &RootOptions::max_iterations)
      .def_readwrite("initial_damping", &RootOptions::initial_damping)
      .def_readwrite("difference_step", &RootOptions::difference_step);
}

void bind_collocation_options(py::module_& m) {
  py::class_<MeshStart>(m, "MeshStart",
                        "Equal segments of equal node counts per phase: where a solve's mesh "
                        "starts (CollocationOptions.start).")
      .def(py::init<>())
      .def(py::init<int, int>(), py::arg("segments"), py::arg("nodes"))
      .def_readwrite("segments", &MeshStart::segments)
      .def_readwrite("nodes", &MeshStart::nodes)
      .def("validate", &MeshStart::validate)
      .def("__repr__", [](const MeshStart& s) {
        return "MeshStart(segments=" + std::to_string(s.segments) +
               ", nodes=" + std::to_string(s.nodes) + ")";
      });
  py::class_<MeshRefinementOptions>(m, "MeshRefinementOptions",
                                    "hp-adaptive mesh refinement (used unless the mesh is fixed).")
      .def(py::init<>())
      .def_readwrite("enabled", &MeshRefinementOptions::enabled)
      .def_readwrite("tolerance", &MeshRefinementOptions::tolerance)
      .def_readwrite("max_iterations", &MeshRefinementOptions::max_iterations)
      .def_readwrite("min_nodes", &MeshRefinementOptions::min_nodes)
      .def_readwrite("max_nodes", &MeshRefinementOptions::max_nodes)
      .def_readwrite("max_segments", &MeshRefinementOptions::max_segments)
      .def_readwrite("lower_margin", &MeshRefinementOptions::lower_margin,
                     "Lower the degree of a segment whose error is below lower_margin x "
                     "tolerance (0, the default: never).")
      .def_readwrite(
          "merge_margin", &MeshRefinementOptions::merge_margin,
          "Merge two neighbouring segments whose errors are below merge_margin x "
          "tolerance when one polynomial reproduces both to it (default 0.01; 0: never).")
      .def_readwrite("initial_segments", &MeshRefinementOptions::initial_segments)
      .def_readwrite("initial_nodes", &MeshRefinementOptions::initial_nodes)
      .def_readwrite("locate_switches", &MeshRefinementOptions::locate_switches)
      .def_readwrite("reflight_factor", &MeshRefinementOptions::reflight_factor)
      .def("validate", &MeshRefinementOptions::validate);
  py::class_<CollocationOptions>(m, "CollocationOptions",
                                 "Gauss collocation: the mesh (nodes fixes it; default: refined "
                                 "to refinement.tolerance), IPOPT, the re-flight check.")
      .def(py::init<>())
      .def_readwrite("nodes", &CollocationOptions::nodes)
      .def_readwrite("segments", &CollocationOptions::segments)
      .def_readwrite("start", &CollocationOptions::start,
                     "the MeshStart without nodes (None: refinement's initial mesh)")
      .def_readwrite("refinement", &CollocationOptions::refinement)
      .def_readwrite("nlp", &CollocationOptions::nlp)
      .def_readwrite("initial_state", &CollocationOptions::initial_state)
      .def_readwrite("parameter_guess", &CollocationOptions::parameter_guess)
      .def_readwrite("verify", &CollocationOptions::verify)
      .def_readwrite("verify_tolerance", &CollocationOptions::verify_tolerance)
      .def_readwrite("presolve_nodes", &CollocationOptions::presolve_nodes)
      .def_readwrite("presolve_above", &CollocationOptions::presolve_above)
      .def_readwrite("naive_start", &CollocationOptions::naive_start)
      .def_property_readonly("refines_mesh", &CollocationOptions::refines_mesh)
      .def("validate", &CollocationOptions::validate, py::arg("problem"));
}

void bind_swarm_options(py::module_& m) {
  py::class_<EpsilonLevel>(m, "EpsilonLevel",
                           "The constrained swarm's epsilon-level comparison and its schedule.")
      .def(py::init<>())
      .def_readwrite("final_level", &EpsilonLevel::final_level)
      .def_readwrite("initial_quantile", &EpsilonLevel::initial_quantile)
      .def_readwrite("control_fraction", &EpsilonLevel::control_fraction)
      .def_readwrite("exponent", &EpsilonLevel::exponent);
  py::class_<PsoOptions>(m, "PsoOptions", "Particle swarm settings (the dissertation's defaults).")
      .def(py::init<>())
      .def_readwrite("swarm_size", &PsoOptions::swarm_size)
      .def_readwrite("iterations", &PsoOptions::iterations)
      .def_readwrite("inertia", &PsoOptions::inertia)
      .def_readwrite("w_up", &PsoOptions::w_up)
      .def_readwrite("w_low", &PsoOptions::w_low)
      .def_readwrite("c1", &PsoOptions::c1)
      .def_readwrite("c2", &PsoOptions::c2)
      .def_readwrite("topology", &PsoOptions::topology)
      .def_readwrite("ring_neighbours", &PsoOptions::ring_neighbours)
      .def_readwrite("update", &PsoOptions::update)
      .def_readwrite("velocity_limit", &PsoOptions::velocity_limit)
      .def_readwrite("draw", &PsoOptions::draw)
      .def_readwrite("stall_tolerance", &PsoOptions::stall_tolerance)
      .def_readwrite("stall_iterations", &PsoOptions::stall_iterations)
      .def_readwrite("seed", &PsoOptions::seed)
      .def_readwrite("threads", &PsoOptions::threads)
      .def_readwrite("reevaluate_bests", &PsoOptions::reevaluate_bests)
      .def_readwrite("failed_cost", &PsoOptions::failed_cost)
      .def_readwrite("epsilon", &PsoOptions::epsilon)
      .def("validate", &PsoOptions::validate);
  py::class_<ShootingParameterization>(
      m, "ShootingParameterization",
      "The swarm's decision vector: control structure, search box, knots, state domain.")
      .def(py::init<>())
      .def_readwrite("control", &ShootingParameterization::control)
      .def_readwrite("coefficients_per_control",
                     &ShootingParameterization::coefficients_per_control)
      .def_readwrite("coefficient_bounds", &ShootingParameterization::coefficient_bounds)
      .def_readwrite("degree_gene", &ShootingParameterization::degree_gene)
      .def_readwrite("knots", &ShootingParameterization::knots)
      .def_readwrite("fixed_degree", &ShootingParameterization::fixed_degree)
      .def_readwrite("time_search", &ShootingParameterization::time_search)
      .def_readwrite("switch_search", &ShootingParameterization::switch_search)
      .def_readwrite("max_switches", &ShootingParameterization::max_switches)
      .def_readwrite("state_domain", &ShootingParameterization::state_domain);
  py::class_<ShootingOptions>(m, "ShootingOptions", "The swarm's direct-shooting fitness.")
      .def(py::init<>())
      .def_readwrite("parameterization", &ShootingOptions::parameterization)
      .def_property(
          "penalty_stages", [](const ShootingOptions& o) { return o.penalty.stages; },
          [](ShootingOptions& o, const std::array<double, 4>& s) { o.penalty.stages = s; },
          "the multi-stage penalty's four θ levels, increasing")
      .def_readwrite("ode", &ShootingOptions::ode)
      .def_readwrite("clamp_controls", &ShootingOptions::clamp_controls)
      .def_readwrite("constraints", &ShootingOptions::constraints)
      .def_readwrite("path_constraints", &ShootingOptions::path_constraints);
  py::class_<SwarmSolveOptions>(m, "SwarmSolveOptions",
                                "The guess-free swarm: PSO, its fitness, the re-flight and the "
                                "feasibility tolerance (swarm_defaults(problem) gives a built-in "
                                "problem's own).")
      .def(py::init<>())
      .def_readwrite("swarm", &SwarmSolveOptions::swarm)
      .def_readwrite("shooting", &SwarmSolveOptions::shooting)
      .def_readwrite("replay_ode", &SwarmSolveOptions::replay_ode)
      .def_readwrite("polish", &SwarmSolveOptions::polish)
      .def_readwrite("feasibility_tolerance", &SwarmSolveOptions::feasibility_tolerance);
  py::class_<GuessFreeOptions>(m, "GuessFreeOptions",
                               "Swarm restarts, structures handed over, and the collocation "
                               "that polishes each.")
      .def(py::init<>())
      .def_readwrite("swarm", &GuessFreeOptions::swarm)
      .def_readwrite("collocation", &GuessFreeOptions::collocation)
      .def_readwrite("restarts", &GuessFreeOptions::restarts)
      .def_readwrite("max_restarts", &GuessFreeOptions::max_restarts)
      .def_readwrite("structures", &GuessFreeOptions::structures)
      .def_readwrite("naive_candidate", &GuessFreeOptions::naive_candidate);
}

void bind_indirect_options(py::module_& m) {
  py::class_<IndirectGuess>(m, "IndirectGuess", "Starting values of the shooting unknowns.")
      .def(py::init<>())
      .def_readwrite("costate", &IndirectGuess::costate)
      .def_readwrite("multipliers", &IndirectGuess::multipliers)
      .def_readwrite("final_time", &IndirectGuess::final_time)
      .def_readwrite("trajectory", &IndirectGuess::trajectory)
      .def_readwrite("phase_end", &IndirectGuess::phase_end,
                     "several phases: every phase's end time (the last is t_f)")
      .def_readwrite("junction_multipliers", &IndirectGuess::junction_multipliers,
                     "several phases: each junction's equality multipliers, in order");
  py::class_<IndirectOptions>(m, "IndirectOptions", "Indirect (multiple) shooting settings.")
      .def(py::init<>())
      .def_readwrite("initial_state", &IndirectOptions::initial_state)
      .def_readwrite("ode", &IndirectOptions::ode)
      .def_readwrite("root", &IndirectOptions::root)
      .def_readwrite("segments", &IndirectOptions::segments)
      .def_readwrite("output_points", &IndirectOptions::output_points);
}

}  // namespace

void bind_solver_options(py::module_& m) {
  bind_enums(m);
  bind_numeric_options(m);
  bind_collocation_options(m);
  bind_swarm_options(m);
  bind_indirect_options(m);
}

}  // namespace fieldguide::python
