#include <cmath>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "fieldguide/transcribe/structure.hpp"
#include "output.hpp"
#include "problems/seed_problems.hpp"

namespace fieldguide::app {

namespace {
struct ReplayArgs {
  std::vector<std::string> ids;
  std::string json, csv_dir;
};

// The seed figure each replay is compared with (the spec's [V] re-simulations).
struct Check {
  const char* id;
  const char* what;
  const char* reference;
  double (*ours)(const SimulationResult&);
};
const Check kChecks[] = {
    {"max-energy-orbit", "J1 = final energy", "J1_published_simulated",
     [](const SimulationResult& r) { return -r.objective; }},
    {"solar-sail", "r(t_f)", "rf_published_simulated",
     [](const SimulationResult& r) { return r.final_state[0]; }},
    {"multiburn-transfer", "delta-V", "J_published_simulated",
     [](const SimulationResult& r) { return r.objective; }},
    // t_f is an input of the bang-bang decision; the residual is the real check
    // (the printed switching times are rounded to 4 digits, problems.md §3.6).
    {"two-link-arm", "Psi1 = x1(t_f)", "psi1_pso",
     [](const SimulationResult& r) { return r.terminal[0]; }},
    {"aotv", "v_s(tau_f)", "vf_pso", [](const SimulationResult& r) { return r.final_state[2]; }},
};
}  // namespace

void add_replay_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Fly the seed dissertation's printed optimal decision vectors through our dynamics and\n"
      "compare with the seed's figures. With no id, every problem with a printed solution.");
  cmd->add_option("ids", a->ids, "Problem ids (default: all with a printed solution).");
  cmd->add_option("--json", a->json, "Write the results as JSON here.");
  cmd->add_option("--csv-dir", a->csv_dir, "Write each replayed trajectory as ID.csv here.");
  cmd->callback([&action, a] {
    action = [a](std::ostream& out, std::ostream&) {
      std::vector<std::string> ids = a->ids;
      if (ids.empty())
        for (const auto& e : seed::seed_problems())
          if (!e.make().info().shooting.published_decision.empty()) ids.push_back(e.id);
      nlohmann::json runs = nlohmann::json::array();
      char line[512];
      std::snprintf(line, sizeof line, "%-20s %-12s %14s %14s %10s %10s  %s\n", "problem",
                    "quantity", "seed", "ours", "rel.diff", "max|Psi|", "structure");
      out << line;
      for (const auto& id : ids) {
        const Problem problem = seed::make_seed_problem(id);
        const auto& decision = problem.info().shooting.published_decision;
        if (decision.empty())
          throw Error("'" + id + "' has no published decision vector to replay");
        const OpenLoopProgram prog = decode_decision(problem, decision);
        SimulationOptions opt;
        opt.ode.rtol = 1e-10;
        opt.ode.atol = 1e-12;
        const SimulationResult r =
            simulate(problem, prog.law, prog.phase_end, problem.info().initial_state, {}, opt);
        nlohmann::json j = simulation_json(problem, r);
        j["structure"] = prog.structure;
        for (const Check& c : kChecks) {
          if (id != c.id) continue;
          const double seed_value = problem.info().reference(c.reference).value_or(NAN);
          const double ours = r.ok() ? c.ours(r) : NAN;
          const double rel = std::abs(ours - seed_value) / std::abs(seed_value);
          std::snprintf(line, sizeof line, "%-20s %-12s %14.6g %14.6g %10.2e %10.2e  %s\n",
                        id.c_str(), c.what, seed_value, ours, rel, max_abs(r.terminal),
                        prog.structure.c_str());
          out << line;
          j["check"] = {{"quantity", c.what},
                        {"reference", c.reference},
                        {"seed", seed_value},
                        {"ours", ours},
                        {"relative_difference", rel}};
        }
        if (!r.ok()) out << "  " << id << ": " << r.message << "\n";
        if (!a->csv_dir.empty()) {
          std::filesystem::create_directories(a->csv_dir);
          write_file_atomic(std::filesystem::path(a->csv_dir) / (id + ".csv"),
                            trajectory_to_csv(r.trajectory));
        }
        runs.push_back(j);
      }
      out << "notes: two-link-arm - the printed switching times are rounded to 4 digits; the "
             "spec's\n"
             "  own re-simulation also gives Psi1 = -0.0042 (problems.md §3.6).\n"
             "  aotv - the seed does not print the swarm's knot vector, so Table 6.3 cannot be\n"
             "  replayed faithfully; uniform breakpoints are used (problems.md §6a).\n";
      if (!a->json.empty()) write_json(a->json, {{"command", "replay"}, {"runs", runs}});
      return 0;
    };
  });
}

}  // namespace fieldguide::app
