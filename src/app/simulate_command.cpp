#include <iomanip>

#include "commands.hpp"
#include "output.hpp"

namespace fieldguide::app {

namespace {
struct SimulateArgs {
  std::string id, controls, csv, json;
  double final_time = 0.0;
  double rtol = 1e-10, atol = 1e-12, output_step = 0.0;
  std::vector<double> initial_state;
};
}  // namespace

void add_simulate_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand(
      "simulate",
      "Propagate a problem's dynamics under a given control history and report the cost,\n"
      "terminal residuals and path-constraint peaks.");
  cmd->add_option("id", a->id, "Problem id (see 'fieldguide list').")->required();
  cmd->add_option("--controls", a->controls,
                  "CSV with a header row: t, one column per control (named as the problem's\n"
                  "controls), and optionally 'phase'. Linear between rows; two rows with the\n"
                  "same t make a jump. Phase k ends at its last t.")
      ->required();
  cmd->add_option("--final-time", a->final_time,
                  "End of a single-phase run (default: the problem's fixed duration, else the\n"
                  "last t in the CSV).");
  cmd->add_option("--initial-state", a->initial_state,
                  "Initial state, one value per state (default: the problem's nominal x0).")
      ->expected(-1);
  cmd->add_option("--rtol", a->rtol, "Integrator relative tolerance.")->capture_default_str();
  cmd->add_option("--atol", a->atol, "Integrator absolute tolerance.")->capture_default_str();
  cmd->add_option("--output-step", a->output_step,
                  "Spacing of the CSV samples (0 = every integrator step).")
      ->capture_default_str();
  cmd->add_option("--csv", a->csv, "Write the trajectory (phase,t,states...,controls...) here.");
  cmd->add_option("--json", a->json, "Write the outcome as JSON here (keys: docs/cli.md).");
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream& err) {
      const Problem problem = problems.make(a->id);
      if (problem.is_static())
        throw Error("'" + a->id + "' is a static problem: there is nothing to simulate");
      const CsvTable table = read_csv(a->controls);
      const Trajectory controls = controls_from_csv(table, problem.info().control_names);
      const ProblemInfo& info = problem.info();
      std::vector<double> ends;
      for (std::size_t i = 0; i < controls.size(); ++i) {
        const int ph = controls.phase(i);
        if (ph < 0 || ph >= static_cast<int>(info.phases.size()))
          throw Error(a->controls + ": phase " + std::to_string(ph) + " does not exist ('" + a->id +
                      "' has " + std::to_string(info.phases.size()) + " phases)");
        ends.resize(ph + 1, controls.time(i));
        ends[ph] = controls.time(i);
      }
      for (std::size_t k = 1; k < ends.size(); ++k) ends[k] = std::max(ends[k], ends[k - 1]);
      if (ends.size() == 1) {
        if (a->final_time > 0)
          ends[0] = a->final_time;
        else if (info.phases[0].duration.is_fixed())
          ends[0] = info.initial_time + info.phases[0].duration.lower;
      }
      const std::vector<double> x0 =
          a->initial_state.empty() ? info.initial_state : a->initial_state;
      SimulationOptions opt;
      opt.ode.rtol = a->rtol;
      opt.ode.atol = a->atol;
      opt.output_step = a->output_step;
      const SimulationResult r =
          simulate(problem, control_from_trajectory(controls), ends, x0, {}, opt);
      out << "problem      " << problem.id() << "\n"
          << "status       " << to_string(r.status) << (r.message.empty() ? "" : ": ") << r.message
          << "\n"
          << std::setprecision(10) << "final time   " << r.final_time << "\n";
      if (r.ok())
        out << "objective    " << r.objective
            << "  (as the seed reports it: " << info.reported_objective_scale * r.objective << ")\n"
            << "max |Psi|    " << max_abs(r.terminal) << "\n";
      out << "steps        " << r.stats.steps << " accepted, " << r.stats.rejected << " rejected, "
          << r.stats.evaluations << " evaluations\n";
      if (!a->csv.empty()) write_file_atomic(a->csv, trajectory_to_csv(r.trajectory));
      if (!a->json.empty()) write_json(a->json, simulation_json(problem, r));
      if (!r.ok()) {
        err << "fieldguide: simulation failed: " << r.message << "\n";
        return 1;
      }
      return 0;
    };
  });
}

}  // namespace fieldguide::app
