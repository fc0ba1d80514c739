// Feedback guidance from Python: fields of extremals (resumable, with
// progress and Ctrl-C), laws fitted and chosen in closed loop, closed-loop
// flights, Monte Carlo evaluation and the C export.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/guidance/c_export.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_evaluation.hpp"
#include "fieldguide/guidance/law_recipe.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "interruption.hpp"

namespace fieldguide::python {
namespace {

void bind_enums(py::module_& m) {
  py::enum_<ExtremalStatus>(m, "ExtremalStatus")
      .value("SOLVED", ExtremalStatus::Solved)
      .value("REFLIGHT_DISAGREES", ExtremalStatus::ReflightDisagrees)
      .value("NLP_FAILED", ExtremalStatus::NlpFailed)
      .value("SHOOTING_FAILED", ExtremalStatus::ShootingFailed)
      .value("NOT_SOLVED", ExtremalStatus::NotSolved);
  py::enum_<ExtremalMethod>(m, "ExtremalMethod")
      .value("COLLOCATION", ExtremalMethod::Collocation)
      .value("INDIRECT", ExtremalMethod::Indirect);
  py::enum_<SiteSpacing>(m, "SiteSpacing")
      .value("TIME", SiteSpacing::Time)
      .value("CONTROL_ARC_LENGTH", SiteSpacing::ControlArcLength);
  py::enum_<FlightEnd>(m, "FlightEnd")
      .value("TIME_TO_GO", FlightEnd::TimeToGo)
      .value("MANIFOLD", FlightEnd::Manifold);
  py::enum_<FlightStatus>(m, "FlightStatus")
      .value("REACHED", FlightStatus::Reached)
      .value("MISSED", FlightStatus::Missed)
      .value("INTEGRATION_FAILED", FlightStatus::IntegrationFailed);
  py::enum_<LawSelectionStatus>(m, "LawSelectionStatus")
      .value("MET", LawSelectionStatus::Met)
      .value("NOT_MET", LawSelectionStatus::NotMet)
      .value("NOT_VALIDATED", LawSelectionStatus::NotValidated);
  py::enum_<LawEvaluationStatus>(m, "LawEvaluationStatus")
      .value("ALL_REACHED", LawEvaluationStatus::AllReached)
      .value("SOME_MISSED", LawEvaluationStatus::SomeMissed);
  py::enum_<OpenLoopStatus>(m, "OpenLoopStatus")
      .value("ACCURATE", OpenLoopStatus::Accurate)
      .value("CONVERGED", OpenLoopStatus::Converged)
      .value("FAILED", OpenLoopStatus::Failed);
}

void bind_field(py::module_& m) {
  py::class_<FieldOptions>(m, "FieldOptions",
                           "A field of extremals over a maximin Latin hypercube of the box.")
      .def(py::init<>())
      .def_readwrite("extremals", &FieldOptions::extremals)
      .def_readwrite("seed", &FieldOptions::seed)
      .def_readwrite("candidates", &FieldOptions::candidates)
      .def_readwrite("exchange_sweeps", &FieldOptions::exchange_sweeps)
      .def_readwrite("margin", &FieldOptions::margin, "fraction of each side's width past the box")
      .def_readwrite("sites_per_extremal", &FieldOptions::sites_per_extremal)
      .def_readwrite("collocation", &FieldOptions::collocation)
      .def_readwrite("path", &FieldOptions::path, "field file (JSON lines); a rerun resumes it")
      .def_readwrite("method", &FieldOptions::method)
      .def_readwrite("indirect", &FieldOptions::indirect)
      .def_readwrite("sites", &FieldOptions::sites)
      .def_readwrite("nominal_guess", &FieldOptions::nominal_guess)
      .def_readwrite("shooting_guess", &FieldOptions::shooting_guess,
                     "where shooting starts the nominal (an IndirectGuess; a game needs one)")
      .def_readwrite("threads", &FieldOptions::threads);
  py::class_<FieldRecipe>(m, "FieldRecipe",
                          "A problem's recommended field: extremals, sites per extremal, method, "
                          "site spacing, margin (field_recipe(id)).")
      .def(py::init<>())
      .def_readwrite("extremals", &FieldRecipe::extremals)
      .def_readwrite("sites_per_extremal", &FieldRecipe::sites_per_extremal)
      .def_readwrite("method", &FieldRecipe::method)
      .def_readwrite("sites", &FieldRecipe::sites)
      .def_readwrite("margin", &FieldRecipe::margin)
      .def_readwrite("shooting_guess", &FieldRecipe::shooting_guess,
                     "where shooting starts the nominal extremal (an IndirectGuess; games)")
      .def_readwrite("collocation_start", &FieldRecipe::collocation_start,
                     "the MeshStart the nominal and the open-loop optima are solved from")
      .def("validate", &FieldRecipe::validate);
  m.def("field_options", &field_options, py::arg("recipe"),
        "The FieldOptions of the field a recipe describes.");
  py::class_<Extremal>(m, "Extremal", "One extremal of a field.")
      .def_readonly("index", &Extremal::index)
      .def_readonly("sample", &Extremal::sample)
      .def_readonly("initial_state", &Extremal::initial_state)
      .def_readonly("status", &Extremal::status)
      .def_readonly("detail", &Extremal::detail)
      .def_readonly("start", &Extremal::start)
      .def_readonly("objective", &Extremal::objective)
      .def_readonly("final_time", &Extremal::final_time)
      .def_readonly("trajectory", &Extremal::trajectory)
      .def_property_readonly("ok", &Extremal::ok)
      .def("__repr__", [](const Extremal& e) {
        return "<Extremal " + std::to_string(e.index) + ": " + to_string(e.status) + ">";
      });
  py::class_<ExtremalField>(m, "ExtremalField", "The extremals of a field, in design order.")
      .def_readonly("problem", &ExtremalField::problem)
      .def_readonly("variant", &ExtremalField::variant)
      .def_readonly("extremals", &ExtremalField::extremals)
      .def_readonly("resumed", &ExtremalField::resumed, "extremals read back from the file")
      .def_readonly("method", &ExtremalField::method, "how its extremals were solved")
      .def_property_readonly("failed", &ExtremalField::failed)
      .def("__len__", [](const ExtremalField& f) { return f.extremals.size(); })
      .def(
          "brief_report", [](const ExtremalField& f) { return brief_report(f); },
          "Solved and failed counts, the spread of t_f and J, each failure's reason.")
      .def("__repr__", [](const ExtremalField& f) {
        return "<ExtremalField '" + f.problem + "': " + std::to_string(f.extremals.size()) +
               " extremals, " + std::to_string(f.failed()) + " failed>";
      });
}

// Runs generate_field without the GIL; after each extremal the GIL is taken
// back to call `progress` and to look for Ctrl-C, which stops the field with
// KeyboardInterrupt (what is finished is already in the field file). The
// field's executors turn an exception into an error of their own, so the
// Python exception to raise is kept here rather than carried through them.
ExtremalField generate_field_interruptibly(const Problem& problem, FieldOptions options,
                                           const py::object& progress) {
  std::shared_ptr<py::error_already_set> raised;
  options.progress = [&progress, &raised](int done, int total, const Extremal& e) {
    py::gil_scoped_acquire acquired;
    try {
      if (!progress.is_none()) progress(done, total, e);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (py::error_already_set& error) {
      raised = std::make_shared<py::error_already_set>(std::move(error));
      throw std::runtime_error("stopped by the progress callback or Ctrl-C");
    }
  };
  try {
    py::gil_scoped_release released;
    return generate_field(problem, options);
  } catch (...) {
    if (!raised) throw;
  }
  throw *raised;  // with the GIL held again
}

void bind_field_functions(py::module_& m) {
  m.def(
      "generate_field",
      [](const Problem& p, const std::optional<FieldOptions>& o, const py::object& progress) {
        return generate_field_interruptibly(p, o.value_or(FieldOptions{}), progress);
      },
      py::arg("problem"), py::arg("options") = py::none(), py::arg("progress") = py::none(),
      "Solves (or, with options.path, resumes) a field of extremals. progress(done, total, "
      "extremal) is called after each; Ctrl-C raises KeyboardInterrupt after the extremal in "
      "hand, and rerunning with the same path resumes.");
  m.def("read_field", &read_field, py::arg("path"));
  m.def("field_samples", &field_samples, py::arg("problem"), py::arg("options"),
        "The box samples generate_field would solve, one row each.");
}

std::vector<double> law_state(const FeedbackLaw& law, const py::object& x, const char* what) {
  const std::vector<double> state = as_vector(x, "x");
  if (static_cast<int>(state.size()) != law.state_count())
    throw Error(std::string(what) + ": x has " + std::to_string(state.size()) +
                " values, the law's problem has " + std::to_string(law.state_count()) + " states");
  return state;
}

int checked_arc(const FeedbackLaw& law, int arc) {
  const int arcs = static_cast<int>(law.arcs().size());
  if (arc != 0 && (arc < 0 || arc >= arcs))
    throw Error("FeedbackLaw: arc " + std::to_string(arc) + " does not exist (the law has " +
                std::to_string(arcs) + " arcs)");
  return arc;
}

void bind_law_recipe(py::module_& m) {
  py::enum_<LawForm>(m, "LawForm",
                     "KRIGING: one model of the responses; SWITCH_TIMES: bang-bang arcs, one "
                     "model per arc of the time left to its switch.")
      .value("KRIGING", LawForm::Kriging)
      .value("SWITCH_TIMES", LawForm::SwitchTimes);
  py::class_<LawRecipe>(m, "LawRecipe",
                        "A problem's recommended feedback law: form, inputs, responses, "
                        "correlation, trend degree, published theta, validation jump "
                        "(law_recipe(id)).")
      .def(py::init<>())
      .def_readwrite("form", &LawRecipe::form)
      .def_readwrite("inputs", &LawRecipe::inputs)
      .def_readwrite("responses", &LawRecipe::responses)
      .def_readwrite("correlation", &LawRecipe::correlation)
      .def_readwrite("regression", &LawRecipe::regression)
      .def_readwrite("published_theta", &LawRecipe::published_theta)
      .def_readwrite("validation_jump", &LawRecipe::validation_jump)
      .def("validate", &LawRecipe::validate);
}

void bind_law(py::module_& m) {
  bind_law_recipe(m);
  py::class_<FeedbackLawOptions>(m, "FeedbackLawOptions")
      .def(py::init<>())
      .def_readwrite("form", &FeedbackLawOptions::form)
      .def_readwrite("sites_per_arc", &FeedbackLawOptions::sites_per_arc)
      .def_readwrite("inputs", &FeedbackLawOptions::inputs)
      .def_readwrite("responses", &FeedbackLawOptions::responses)
      .def_readwrite("kriging", &FeedbackLawOptions::kriging)
      .def_readwrite("switching_layer", &FeedbackLawOptions::switching_layer);
  m.def("law_options", &law_options, py::arg("recipe"), py::arg("nugget") = -1.0,
        "The FeedbackLawOptions of the law a recipe describes.");
  py::enum_<LawResponse>(m, "LawResponse")
      .value("CONTROL", LawResponse::Control)
      .value("SWITCHING", LawResponse::Switching)
      .value("TIME_TO_GO", LawResponse::TimeToGo);
  py::class_<FeedbackLaw>(m, "FeedbackLaw", "u = K(t, x): kriging models over a field.")
      .def_static(
          "fit",
          [](const Problem& p, const ExtremalField& f, const std::optional<FeedbackLawOptions>& o) {
            const Interruption stop("FeedbackLaw.fit");
            FeedbackLawOptions options = o.value_or(FeedbackLawOptions{});
            options.kriging.stop_requested = stop.nlp_hook();
            return run_interruptibly(stop, [&] { return FeedbackLaw::fit(p, f, options); });
          },
          py::arg("problem"), py::arg("field"), py::arg("options") = py::none())
      .def(
          "evaluate",
          [](const FeedbackLaw& law, double t, const py::object& x, int arc) {
            const std::vector<double> state = law_state(law, x, "FeedbackLaw.evaluate");
            std::vector<double> u(law.control_count());
            double t_go = 0.0;
            FeedbackLaw::Workspace ws = law.workspace();
            ws.arc = checked_arc(law, arc);
            law.evaluate(t, state, u, t_go, ws);
            return py::make_tuple(u, t_go);
          },
          py::arg("t"), py::arg("x"), py::arg("arc") = 0,
          "(u, t_go) at (t, x); t_go is nan when the law has none. A switch-time law gives the "
          "controls of arc `arc`.")
      .def(
          "time_to_switch",
          [](const FeedbackLaw& law, double t, const py::object& x, int arc) {
            const std::vector<double> state = law_state(law, x, "FeedbackLaw.time_to_switch");
            FeedbackLaw::Workspace ws = law.workspace();
            ws.arc = checked_arc(law, arc);
            return law.time_to_switch(t, state, ws);
          },
          py::arg("t"), py::arg("x"), py::arg("arc"),
          "A switch-time law's predicted time left on arc `arc` at (t, x).")
      .def_property_readonly("form", &FeedbackLaw::form)
      .def_property_readonly(
          "arc_controls",
          [](const FeedbackLaw& l) {
            std::vector<std::vector<double>> c;
            for (const auto& a : l.arcs()) c.push_back(a.control);
            return c;
          },
          "A switch-time law's controls, arc by arc (empty for kriging).")
      .def_property_readonly("has_time_to_go", &FeedbackLaw::has_time_to_go)
      .def_property_readonly("inputs", &FeedbackLaw::inputs)
      .def_property_readonly("responses", &FeedbackLaw::responses)
      .def_property_readonly("response_kinds", &FeedbackLaw::response_kinds)
      .def_property_readonly("switching_layers", &FeedbackLaw::switching_layers)
      .def_property_readonly("problem_id", &FeedbackLaw::problem_id)
      .def_property_readonly("sites", [](const FeedbackLaw& l) { return l.model().sites(); })
      .def_property_readonly("theta", [](const FeedbackLaw& l) { return l.model().theta(); })
      .def_property_readonly("correlation",
                             [](const FeedbackLaw& l) { return l.model().correlation(); })
      .def_property_readonly("regression",
                             [](const FeedbackLaw& l) { return l.model().regression(); })
      .def("to_json", &FeedbackLaw::to_json)
      .def(
          "save",
          [](const FeedbackLaw& l, const std::string& path) {
            write_file_atomic(path, l.to_json());
          },
          py::arg("path"), "Writes the law file `fieldguide fit-law` writes.")
      .def_static("from_json", &FeedbackLaw::from_json, py::arg("problem"), py::arg("text"),
                  py::arg("source") = "<string>")
      .def("__repr__", [](const FeedbackLaw& l) {
        return "<FeedbackLaw for '" + l.problem_id() + "': " + std::to_string(l.model().sites()) +
               " sites, " + to_string(l.model().correlation()) +
               ", d = " + std::to_string(l.model().regression()) + ">";
      });
}

void bind_law_selection(py::module_& m) {
  py::class_<LawValidation>(m, "LawValidation")
      .def_readonly("correlation", &LawValidation::correlation)
      .def_readonly("regression", &LawValidation::regression)
      .def_readonly("score", &LawValidation::score)
      .def_readonly("published_theta", &LawValidation::published_theta);
  py::class_<LawSelectionOptions>(m, "LawSelectionOptions")
      .def(py::init<>())
      .def_readwrite("law", &LawSelectionOptions::law)
      .def_readwrite("correlations", &LawSelectionOptions::correlations)
      .def_readwrite("regressions", &LawSelectionOptions::regressions)
      .def_readwrite("published_theta", &LawSelectionOptions::published_theta)
      .def_readwrite("validation_jump", &LawSelectionOptions::validation_jump)
      .def_readwrite("shooting_guess", &LawSelectionOptions::shooting_guess,
                     "where shooting starts the validation optima's nominal (games)")
      .def_readwrite("collocation_start", &LawSelectionOptions::collocation_start,
                     "the MeshStart the validation optima are re-solved from");
  m.def("selection_options", &selection_options, py::arg("recipe"), py::arg("nugget") = -1.0,
        "The LawSelectionOptions of a recipe: its law, published theta and validation jump.");
  py::class_<LawSelection>(m, "LawSelection", "The law chosen in closed loop and the evidence.")
      .def_readonly("law", &LawSelection::law)
      .def_readonly("status", &LawSelection::status)
      .def_readonly("candidates", &LawSelection::candidates)
      .def_readonly("target", &LawSelection::target)
      .def_readonly("best_score", &LawSelection::best_score)
      .def_readonly("validation_starts", &LawSelection::validation_starts)
      .def_property_readonly("met", &LawSelection::met)
      .def(
          "brief_report", [](const LawSelection& s) { return brief_report(s); },
          "The verdict (the score against the target, or that no validation ran) and the model.")
      .def(
          "full_report", [](const LawSelection& s) { return full_report(s); },
          "The brief report with theta, the model's size, every candidate's score, warnings.")
      .def("__repr__", [](const LawSelection& s) {
        const std::string b = brief_report(s);
        return "<fieldguide.LawSelection " + b.substr(0, b.find('\n')) + ">";
      });
  m.def(
      "select_law",
      [](const Problem& p, const ExtremalField& f, const std::optional<LawSelectionOptions>& o) {
        const Interruption stop("select_law");
        LawSelectionOptions options = o.value_or(LawSelectionOptions{});
        options.law.kriging.stop_requested = stop.nlp_hook();
        return run_interruptibly(stop, [&] { return select_validated_law(p, f, options); });
      },
      py::arg("problem"), py::arg("field"), py::arg("options") = py::none(),
      "Fits a law per candidate model and keeps the one that flies its validation starts best; "
      "`status` says whether it met the guidance target.");
  m.def(
      "export_law_c",
      [](const FeedbackLaw& law, const std::optional<std::string>& name) {
        const CLawSource c = export_law_c(law, name.value_or(default_c_name(law.problem_id())));
        return py::make_tuple(c.header, c.source);
      },
      py::arg("law"), py::arg("name") = py::none(),
      "(header, source): C that computes what law.evaluate does, bit for bit.");
}

void bind_flights(py::module_& m) {
  py::class_<Disturbance>(m, "Disturbance", "x_i += relative_i · x_i at fraction · t_f.")
      .def(py::init([](double fraction, std::vector<double> relative) {
             return Disturbance{fraction, std::move(relative)};
           }),
           py::arg("fraction") = 0.5, py::arg("relative") = std::vector<double>{})
      .def_readwrite("fraction", &Disturbance::fraction)
      .def_readwrite("relative", &Disturbance::relative);
  py::class_<ClosedLoopOptions>(m, "ClosedLoopOptions")
      .def(py::init<>())
      .def_readwrite("disturbances", &ClosedLoopOptions::disturbances)
      .def_readwrite("target_tolerance", &ClosedLoopOptions::target_tolerance)
      .def_readwrite("end", &ClosedLoopOptions::end)
      .def_readwrite("hold_period", &ClosedLoopOptions::hold_period)
      .def_readwrite("ode", &ClosedLoopOptions::ode)
      .def_readwrite("max_time_factor", &ClosedLoopOptions::max_time_factor);
  py::class_<ClosedLoopResult>(m, "ClosedLoopResult", "A flight with the law in the loop.")
      .def_property_readonly(
          "trajectory",
          [](const ClosedLoopResult& r) -> const Trajectory& { return r.flight.trajectory; },
          py::return_value_policy::reference_internal)
      .def_property_readonly("objective",
                             [](const ClosedLoopResult& r) { return r.flight.objective; })
      .def_property_readonly("final_time",
                             [](const ClosedLoopResult& r) { return r.flight.final_time; })
      .def_property_readonly("final_state",
                             [](const ClosedLoopResult& r) { return r.flight.final_state; })
      .def_readonly("predicted_final_time", &ClosedLoopResult::predicted_final_time)
      .def_readonly("end", &ClosedLoopResult::end)
      .def_readonly("status", &ClosedLoopResult::status)
      .def_readonly("miss", &ClosedLoopResult::miss)
      .def_readonly("inequality_violation", &ClosedLoopResult::inequality_violation)
      .def_readonly("tolerance", &ClosedLoopResult::tolerance)
      .def_property_readonly("integrated", &ClosedLoopResult::integrated)
      .def_property_readonly("reached", &ClosedLoopResult::reached);
  m.def(
      "fly_closed_loop",
      [](const Problem& p, const FeedbackLaw& law, const py::object& x0,
         const std::optional<ClosedLoopOptions>& o) {
        const std::vector<double> start = as_vector(x0, "x0");
        py::gil_scoped_release released;
        return fly_closed_loop(p, law, start, o.value_or(ClosedLoopOptions{}));
      },
      py::arg("problem"), py::arg("law"), py::arg("x0"), py::arg("options") = py::none());
}

void bind_evaluation(py::module_& m) {
  py::class_<LawEvaluationOptions>(m, "LawEvaluationOptions", "A Monte Carlo evaluation of a law.")
      .def(py::init<>())
      .def_readwrite("starts", &LawEvaluationOptions::starts, "empty: `trials` random box starts")
      .def_readwrite("trials", &LawEvaluationOptions::trials)
      .def_readwrite("seed", &LawEvaluationOptions::seed)
      .def_readwrite("flight", &LawEvaluationOptions::flight)
      .def_readwrite("journal", &LawEvaluationOptions::journal,
                     "file recording each finished trial; a rerun resumes from it");
  py::class_<LawEvaluation>(m, "LawEvaluation", "Statistics of the flights against their targets.")
      .def_readonly("status", &LawEvaluation::status)
      .def_readonly("tolerance", &LawEvaluation::tolerance)
      .def_readonly("trials", &LawEvaluation::trials)
      .def_readonly("reached", &LawEvaluation::reached)
      .def_readonly("not_completed", &LawEvaluation::not_completed)
      .def_readonly("without_optimum", &LawEvaluation::without_optimum)
      .def_readonly("resumed", &LawEvaluation::resumed, "trials taken from the journal")
      .def_readonly("worst_miss", &LawEvaluation::worst_miss)
      .def_readonly("worst_cost_gap", &LawEvaluation::worst_cost_gap)
      .def_readonly("median_cost_gap", &LawEvaluation::median_cost_gap)
      .def_property_readonly("all_reached", &LawEvaluation::all_reached)
      .def("brief_report", &LawEvaluation::brief_report)
      .def("__repr__",
           [](const LawEvaluation& e) { return "<LawEvaluation: " + e.brief_report() + ">"; });
  m.def(
      "evaluate_law",
      [](const Problem& p, const FeedbackLaw& law, const std::optional<LawEvaluationOptions>& o,
         const std::optional<CollocationOptions>& reference,
         const std::optional<ExtremalField>& field,
         const std::optional<IndirectGuess>& shooting_guess) {
        const Interruption stop("evaluate_law");
        LawEvaluationOptions options = o.value_or(LawEvaluationOptions{});
        options.on_trial = [hook = stop.iteration_hook()](int i, const LawTrial&) { hook(i, 0.0); };
        CollocationOptions collocation = reference.value_or(CollocationOptions{});
        collocation.nlp.stop_requested = stop.nlp_hook();
        return run_interruptibly(stop, [&] {
          // Re-solved as the field's extremals were, when there is one.
          OpenLoopReference optimum(
              p, collocation, field ? std::optional(field->method) : std::nullopt, shooting_guess);
          if (field) optimum.use_field(*field);
          return evaluate_law(p, law, optimum, options);
        });
      },
      py::arg("problem"), py::arg("law"), py::arg("options") = py::none(),
      py::arg("reference") = py::none(), py::arg("field") = py::none(),
      py::arg("shooting_guess") = py::none(),
      "Flies the law from every start and re-solves each start's open-loop optimum (collocation "
      "with `reference` options, warm-started from `field` and solved by its method; shooting "
      "from `shooting_guess`, which a game needs) to judge the cost. Ctrl-C stops it after the "
      "trial in hand.");
  m.def("random_starts", &random_starts, py::arg("problem"), py::arg("trials"),
        py::arg("seed") = 1);
}

}  // namespace

void bind_guidance(py::module_& m) {
  bind_enums(m);
  bind_field(m);
  bind_field_functions(m);
  bind_law(m);
  bind_law_selection(m);
  bind_flights(m);
  bind_evaluation(m);
}

}  // namespace fieldguide::python
