// `fieldguide suite`: the classic benchmark problems (problems/classic/),
// each solved by collocation from the naive start with mesh refinement, and
// guess-free (swarm, then collocation), against its published optimum.
#include "commands.hpp"
#include "fieldguide/problems/classic_suite_run.hpp"
#include "output.hpp"

namespace fieldguide::app {
namespace {

struct SuiteArgs {
  std::string json, filter;
  bool fast_only = false;
  classic::SuiteOptions options;
};

nlohmann::json attempt_json(const classic::SuiteAttempt& a) {
  if (!a.ran) return nullptr;
  return {{"status", a.status},
          {"objective", a.objective},
          {"relative_difference", a.relative_difference},
          {"mesh_error", a.mesh_error},
          {"mesh_iterations", a.mesh_iterations},
          {"nlp_iterations", a.nlp_iterations},
          {"nodes", a.nodes},
          {"accurate", a.accurate},
          {"wall_seconds", a.wall_seconds}};
}

nlohmann::json row_json(const classic::SuiteRow& r) {
  return {{"problem", r.id},
          {"covers", r.covers},
          {"reference", r.reference},
          {"reference_source", r.reference_source},
          {"reference_digits", r.reference_digits},
          {"naive", attempt_json(r.naive)},
          {"guess_free", attempt_json(r.guess_free)}};
}

// Each row is printed as soon as it is solved: the suite takes minutes.
int run_suite(const SuiteArgs& args, std::ostream& out, std::ostream& err) {
  args.options.validate();
  nlohmann::json rows = nlohmann::json::array();
  out << classic::suite_report_header();
  int inaccurate = 0, solved = 0;
  for (const classic::ClassicEntry& e : classic::classic_suite()) {
    if (!args.filter.empty() && e.id.find(args.filter) == std::string::npos) continue;
    if (args.fast_only && !e.fast) continue;
    const classic::SuiteRow row = classic::solve_classic(e, args.options);
    out << classic::brief_report(row) << std::flush;
    ++solved;
    inaccurate += !row.naive.accurate;
    rows.push_back(row_json(row));
  }
  if (solved == 0) {
    err << "fieldguide: no classic problem matches --filter '" << args.filter << "'\n";
    return 2;
  }
  if (!args.json.empty())
    write_json(args.json, {{"mesh_tolerance", args.options.mesh_tolerance}, {"problems", rows}});
  if (inaccurate > 0) {
    err << "fieldguide: " << inaccurate << " of " << solved
        << " problems did not reach an accurate answer from the naive start\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_suite_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<SuiteArgs>();
  CLI::App* cmd = app.add_subcommand(
      "suite",
      "Solve the classic benchmark problems (boundary layer, singular arcs, state constraint,\n"
      "bang-bang, phases, parameters, many states) and compare with their published optima.");
  cmd->add_option("--json", a->json, "Write every row as JSON here.");
  cmd->add_option("--filter", a->filter, "Only problems whose id contains this text.");
  cmd->add_flag("--fast", a->fast_only, "Only the quick subset (each well under 2 s).");
  cmd->add_flag(
      "--no-guess-free", [a](std::int64_t) { a->options.guess_free = false; },
      "Skip the guess-free (swarm, then collocation) row of each problem.");
  cmd->add_option("--mesh-tolerance", a->options.mesh_tolerance,
                  "Mesh refinement tolerance of every collocation solve.")
      ->capture_default_str();
  add_naive_start_option(*cmd, a->options.naive_start);
  cmd->add_option("--max-restarts", a->options.max_restarts,
                  "Guess-free rows: while no start is accurate, run more swarms, up to this many.")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->callback([a, &action] {
    action = [a](std::ostream& out, std::ostream& err) { return run_suite(*a, out, err); };
  });
}

}  // namespace fieldguide::app
