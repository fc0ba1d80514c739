// The brachistochrone with fieldguide: a bead slides without friction from
// rest to a point below and to the right; find the fastest wire shape, then a
// feedback law that steers from starts no one solved for.
//
// Not one of the dissertation's problems: its exact answer is a cycloid, so
// every step below is checked against the analytic minimum time.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "brachistochrone.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/c_export.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

int run() {
  const fg::Problem problem{Brachistochrone{}};
  const double exact = cycloid_time(0.0, 0.0);
  int failures = 0;
  auto check = [&failures](const char* what, double ours, double truth, double tol) {
    const bool ok = std::abs(ours - truth) <= tol;
    std::printf("%-34s %.8f  (exact %.8f, |diff| %.1e) %s\n", what, ours, truth,
                std::abs(ours - truth), ok ? "ok" : "FAILED");
    failures += !ok;
  };

  // 2. Guess-free: the particle swarm needs nothing but the bounds.
  fg::SwarmSolveOptions swarm = brachistochrone_swarm();
  swarm.swarm.seed = 1;
  swarm.swarm.velocity_limit = 0.2;  // a fifth of each search width per step
  const fg::SwarmSolution s = fg::solve_by_swarm(problem, swarm);
  std::printf("swarm: %s, structure '%s', %ld evaluations\n", fg::to_string(s.status),
              s.program.structure.c_str(), s.swarm.evaluations);
  // The swarm's answer is a near-optimal start, not the optimum: here it
  // lands a few per cent above the exact time (docs/tutorial.md).
  check("t_f by the swarm", s.flight.final_time, exact, 0.2 * exact);
  failures += !s.converged();  // the terminal point reached to 1e-2

  // 2b. The same answer polished in its own parameterization: the spline
  //     coefficients and t_f optimized by IPOPT with the degree held. The
  //     optimal wire angle is linear in time, so a spline holds it exactly.
  fg::SwarmSolveOptions polished = swarm;
  polished.polish = fg::SwarmPolish::Decision;
  const fg::SwarmSolution sp = fg::solve_by_swarm(problem, polished);
  if (!sp.polish.applied) std::printf("polish not applied: %s\n", sp.polish.message.c_str());
  failures += !sp.polish.applied || !sp.converged();
  check("t_f by the polished swarm", sp.flight.final_time, exact, 1e-8);  // measured 5e-12

  // 3. The truth: Gauss collocation on IPOPT, started from the swarm's flight.
  const fg::CollocationSolution c =
      fg::solve_gauss_collocation(problem, s.flight.trajectory, fg::CollocationOptions{});
  std::printf("collocation: %s after %d IPOPT iterations\n", fg::to_string(c.nlp.status).c_str(),
              c.nlp.iterations);
  check("t_f by collocation", c.phase_end.back(), exact, 1e-5);

  // 4. A field of extremals over the start box, and the kriging feedback law.
  const fg::ExtremalField field =
      fg::generate_field(problem, fg::field_options(brachistochrone_field()));
  const fg::LawSelection selection =
      fg::select_validated_law(problem, field, fg::selection_options(brachistochrone_law()));
  if (!selection.met())
    std::printf("law selection: %s, best score %.2e against %.0e\n",
                fg::to_string(selection.status), selection.best_score, selection.target);
  const fg::FeedbackLaw& law = selection.law;
  std::printf("field: %zu extremals (%d failed); law: %d sites, %s correlation\n",
              field.extremals.size(), field.failed(), law.model().sites(),
              fg::to_string(law.model().correlation()).c_str());

  // 5. Closed loop from starts that are not in the field.
  // This example's target is looser than the library's 1e-3: the second
  // start lies near the box's edge, where a 240-site law is weakest.
  fg::ClosedLoopOptions target;
  target.target_tolerance = 2e-3;
  for (const auto& start : {std::vector<double>{0.03, 0.04, 0.0}, {0.08, 0.01, 0.0}}) {
    const fg::ClosedLoopResult fb = fg::fly_closed_loop(problem, law, start, target);
    std::printf("feedback from (%.2f, %.2f): miss %.1e\n", start[0], start[1], fb.miss);
    failures += !fb.reached();
    check("  t_f by feedback", fb.flight.final_time, cycloid_time(start[0], start[1]), 2e-3);
  }
  // 6. The law for a flight computer: dependency-free C99 that returns the
  //    same values as law.evaluate, bit for bit.
  const fg::CLawSource c_law = fg::export_law_c(law, "brachistochrone_law");
  for (const auto& [name, text] :
       {std::pair{c_law.name + ".h", &c_law.header}, std::pair{c_law.name + ".c", &c_law.source}}) {
    std::FILE* f = std::fopen(name.c_str(), "w");
    if (!f || std::fputs(text->c_str(), f) < 0 || std::fclose(f) != 0) {
      std::fprintf(stderr, "cannot write %s\n", name.c_str());
      return 2;
    }
  }
  std::printf("wrote %s.h and %s.c (%zu kB)\n", c_law.name.c_str(), c_law.name.c_str(),
              c_law.source.size() / 1024);
  std::printf(failures ? "FAILED: %d check(s)\n" : "all checks passed\n", failures);
  return failures ? 1 : 0;
}

int main() {
  try {
    return run();
  } catch (const fg::Error& e) {  // bad setup or input: what went wrong and what to try
    std::fprintf(stderr, "error: %s\n  hint: %s\n", e.what(), e.hint().c_str());
    return 2;
  }
}
