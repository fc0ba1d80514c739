// What each fuzz target does with one input, shared by the libFuzzer targets
// (fuzz/) and by the regression test that replays every input the fuzzers
// ever crashed on (tests/test_fuzz_regressions.cpp). Bad input must end in
// fieldguide::Error; anything else (a crash, another exception, undefined
// behaviour under the sanitizers) is a bug.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <stdexcept>
#include <string>
#include <vector>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/guidance/feedback_law.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/surrogate/kriging.hpp"
#include "src/app/commands.hpp"
#include "src/app/config.hpp"

namespace fieldguide::fuzz {

/// The TOML run-config loader against the real commands' options.
inline void config(const std::string& text) {
  static const app::ProblemRegistry problems = app::builtin_problems();
  CLI::App app("fuzz");
  app::Action action;
  app::add_solve_command(app, action, problems);
  app::add_field_command(app, action, problems);
  app::add_fit_law_command(app, action, problems);
  app::add_guide_command(app, action, problems);
  app::add_reproduce_command(app, action, problems);
  try {
    app::apply_config_text(*app.get_subcommand("solve"), text, "fuzz.toml");
  } catch (const Error&) {
  }
}

/// The kriging model and feedback-law loaders; what loads must predict.
inline void model(const std::string& text) {
  try {
    const KrigingModel m = KrigingModel::from_json(text, "fuzz.json");
    std::vector<double> x(m.dims(), 0.1), y(m.responses());
    auto ws = m.workspace();
    m.predict(x, y, ws);
  } catch (const Error&) {
  }
  try {
    static const Problem problem = seed::make_orbit_insertion();
    const FeedbackLaw law = FeedbackLaw::from_json(problem, text, "law.json");
    std::vector<double> u(1);
    double t_go = 0;
    const std::vector<double> x = {0.1, 0.05, 0.5, 0.1};
    FeedbackLaw::Workspace ws = law.workspace();
    law.evaluate(0.0, x, u, t_go, ws);
    for (ws.arc = 0; ws.arc < static_cast<int>(law.arcs().size()); ++ws.arc) {
      law.evaluate(0.0, x, u, t_go, ws);
      (void)law.time_to_switch(0.0, x, ws);
    }
  } catch (const Error&) {
  }
}

/// The field-of-extremals loader (JSON lines).
inline void field(const std::string& text) {
  try {
    const ExtremalField f = parse_field(text, "fuzz.jsonl");
    for (const auto& e : f.extremals)
      if (!e.trajectory.empty()) (void)e.trajectory.state_at(e.trajectory.final_time());
  } catch (const Error&) {
  }
}

/// True when every name could be read as a number (what parse_csv refuses
/// as a header: such a row is data).
inline bool all_numbers(const std::vector<std::string>& names) {
  for (const auto& n : names) {
    double v;
    const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
    if (n.empty() || ec != std::errc() || p != n.data() + n.size()) return false;
  }
  return true;
}

/// The CSV reader and the trajectory / control-history builders on it.
/// Besides not crashing, the reader must never take a row of numbers as the
/// header: that row would be silently lost.
inline void csv(const std::string& text) {
  try {
    const CsvTable t = parse_csv(text, "fuzz.csv");
    if (all_numbers(t.columns)) throw std::logic_error("a row of numbers was read as the header");
    try {
      const Trajectory tr = trajectory_from_csv(t, {"r", "theta", "v_r", "v_t"}, {"beta"});
      if (!tr.empty()) {
        const double mid = 0.5 * (tr.initial_time() + tr.final_time());
        (void)tr.state_at(mid);
        (void)tr.control_at(mid);
      }
    } catch (const Error&) {
    }
    const Trajectory u = controls_from_csv(t, {"beta"});
    if (!u.empty()) (void)u.control_at(u.final_time());
  } catch (const Error&) {
  }
}

}  // namespace fieldguide::fuzz
