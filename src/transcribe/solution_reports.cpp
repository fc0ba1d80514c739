#include "fieldguide/transcribe/solution_reports.hpp"

#include <sstream>

namespace fieldguide {
namespace {

// Collocation's trust in one word: the NLP first, then mesh and re-flight.
const char* verdict(const CollocationSolution& s) {
  if (!s.ok()) return "failed";
  return s.accurate() ? "accurate" : "inaccurate";
}

std::string mesh_words(const CollocationSolution& s) {
  std::ostringstream o;
  o.precision(3);
  o << "mesh " << to_string(s.mesh_status) << " (" << s.mesh.segments() << " segments, "
    << s.mesh.total_nodes() << " nodes, error estimate " << s.mesh_error;
  if (s.mesh_status != MeshStatus::Fixed) o << " against " << s.mesh_tolerance;
  o << ")";
  return o.str();
}

// Why the answer is not to be trusted, or empty when it is.
std::string collocation_warning(const CollocationSolution& s) {
  if (!s.ok())
    return "warning: the NLP did not converge (" + s.nlp.message +
           "); try a swarm start (solve_guess_free) or another mesh\n";
  std::string w;
  if (s.mesh_status == MeshStatus::IterationLimit || s.mesh_status == MeshStatus::SegmentLimit)
    w += "warning: mesh refinement stopped at its " + std::string(to_string(s.mesh_status)) +
         " above its tolerance; raise refinement.max_iterations or max_segments\n";
  if (s.mesh_status == MeshStatus::NlpFailed)
    w += "warning: the NLP failed on a refined mesh; this is the last mesh that converged\n";
  if (!s.verified)
    w += "warning: the re-flown control does not reproduce the NLP's states or cost: the mesh "
         "is likely too coarse (leave nodes empty to refine it)\n";
  return w;
}

}  // namespace

std::string one_line(const CollocationSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << verdict(s) << ": J = " << s.objective;
  if (!s.phase_end.empty()) o << ", t_f = " << s.phase_end.back();
  o << ", " << mesh_words(s);
  return o.str();
}

std::string brief_report(const CollocationSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "Gauss collocation: " << verdict(s) << "\n"
    << "  NLP         " << to_string(s.nlp.status) << " (" << s.nlp.message << ") after "
    << s.nlp.iterations << " iterations\n"
    << "  objective   " << s.objective << "\n";
  if (!s.phase_end.empty()) o << "  final time  " << s.phase_end.back() << "\n";
  o << "  " << mesh_words(s) << ", " << s.mesh_history.size() << " NLP solves\n";
  o.precision(3);
  if (s.added_terms > 0)
    o << "  added       " << s.added_terms << (s.added_terms == 1 ? " term" : " terms")
      << ": constraints within " << s.added_constraint_violation << " of their bounds, cost "
      << s.added_cost << "\n";
  if (s.verification_error >= 0.0)
    o << "  re-flight   " << (s.verified ? "agrees" : "DISAGREES") << ": states within "
      << s.verification_error << ", objective within " << s.objective_error << " (tolerance "
      << s.verification_tolerance << ")\n";
  else
    o << "  re-flight   not run\n";
  o << "  wall time   " << s.wall_seconds << " s\n" << collocation_warning(s);
  return o.str();
}

std::string one_line(const SwarmSolution& s) {
  std::ostringstream o;
  o.precision(6);
  o << to_string(s.status) << ": J = " << s.objective << ", worst violation " << s.worst_violation;
  if (!s.program.structure.empty()) o << ", " << s.program.structure;
  return o.str();
}

std::string brief_report(const SwarmSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "Particle swarm: " << to_string(s.status) << "\n"
    << "  structure   " << (s.program.structure.empty() ? "-" : s.program.structure) << "\n"
    << "  objective   " << s.objective << "\n";
  o.precision(3);
  o << "  violation   " << s.worst_violation
    << (s.violation.empty() ? std::string() : " (" + s.violation + ")") << "\n"
    << "  swarm       " << s.swarm.iterations << " iterations, " << s.swarm.evaluations
    << " evaluations (" << s.swarm.failed_evaluations << " failed), " << s.swarm.termination
    << "\n  wall time   " << s.wall_seconds << " s\n";
  if (s.status == SwarmStatus::Infeasible)
    o << "warning: a constraint is violated beyond the feasibility tolerance; hand the answer "
         "to collocation (solve_guess_free) or give the swarm more iterations\n";
  if (s.status == SwarmStatus::Failed)
    o << "warning: the best decision could not be flown: " << s.flight.message << "\n";
  return o.str();
}

std::string brief_report(const GuessFreeSolution& s) {
  int accurate = 0;
  for (const GuessFreeCandidate& c : s.candidates) accurate += c.accurate();
  std::ostringstream o;
  o << "Guess-free pipeline: " << s.swarms << " swarms, " << s.candidates.size()
    << " collocation starts (" << accurate << " accurate); the best from " << s.start << "\n"
    << brief_report(s.best);
  return o.str();
}

std::string one_line(const IndirectSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << to_string(s.root.status) << ": J = " << s.objective << ", t_f = " << s.final_time;
  o.precision(3);
  o << ", |residual| " << s.root.residual_norm;
  return o.str();
}

std::string brief_report(const IndirectSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "Indirect shooting: " << to_string(s.root.status) << "\n"
    << "  objective   " << s.objective << "\n"
    << "  final time  " << s.final_time << "\n";
  o.precision(3);
  o << "  residual    " << s.root.residual_norm << " after " << s.root.iterations << " iterations ("
    << s.unknowns << " unknowns)\n";
  if (s.hamiltonian_drift >= 0.0) o << "  H drift     " << s.hamiltonian_drift << "\n";
  if (!s.ok()) o << "warning: " << s.root.message << "\n";
  return o.str();
}

}  // namespace fieldguide
