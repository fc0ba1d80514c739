#include "fieldguide/transcribe/solution_reports.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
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

namespace {

// The brief report in three parts, so the full report can add between them.
std::string collocation_head(const CollocationSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "Gauss collocation: " << verdict(s) << "\n"
    << "  NLP         " << to_string(s.nlp.status) << " (" << s.nlp.message << ") after "
    << s.nlp.iterations << " iterations\n"
    << "  objective   " << s.objective << "\n";
  if (!s.phase_end.empty()) o << "  final time  " << s.phase_end.back() << "\n";
  return o.str();
}

std::string collocation_mesh_line(const CollocationSolution& s) {
  return "  " + mesh_words(s) + ", " + std::to_string(s.mesh_history.size()) + " NLP solves\n";
}

std::string collocation_tail(const CollocationSolution& s) {
  std::ostringstream o;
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

}  // namespace

std::string brief_report(const CollocationSolution& s) {
  return collocation_head(s) + collocation_mesh_line(s) + collocation_tail(s);
}

namespace {

double largest_magnitude(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::isnan(x) ? x : std::max(m, std::abs(x));
  return m;
}

// The NLP's own residuals and the problem's constraints at the answer.
std::string residual_lines(const CollocationSolution& s) {
  std::ostringstream o;
  o.precision(3);
  o << "  residuals   constraint violation " << s.nlp.constraint_violation
    << ", dual infeasibility " << s.nlp.dual_infeasibility << ", scaling "
    << to_string(s.nlp.scaling) << "\n";
  if (!s.terminal_residual.empty())
    o << "  max |Psi|   " << largest_magnitude(s.terminal_residual) << "\n";
  if (!s.junction_residual.empty())
    o << "  junctions   " << largest_magnitude(s.junction_residual) << "\n";
  if (std::isfinite(s.path_max)) o << "  max path C  " << s.path_max << "\n";
  if (s.naive_start) o << "  start       naive (" << to_string(*s.naive_start) << ")\n";
  if (s.presolved_nodes > 0)
    o << "  presolve    " << s.presolved_nodes << " nodes per segment first\n";
  return o.str();
}

std::string mesh_history_lines(const CollocationSolution& s) {
  std::ostringstream o;
  o.precision(3);
  for (std::size_t i = 0; i < s.mesh_history.size(); ++i) {
    const MeshIteration& m = s.mesh_history[i];
    o << "    " << std::setw(2) << i + 1 << ": " << std::setw(3) << m.segments << " segments "
      << std::setw(4) << m.nodes << " nodes  error " << std::setw(9) << m.max_error << "  "
      << std::setw(3) << m.nlp_iterations << " IPOPT iterations  " << to_string(m.nlp_status)
      << "  " << m.wall_seconds << " s\n";
  }
  return o.str();
}

}  // namespace

std::string full_report(const CollocationSolution& s) {
  return collocation_head(s) + residual_lines(s) + collocation_mesh_line(s) +
         mesh_history_lines(s) + collocation_tail(s);
}

std::string one_line(const SwarmSolution& s) {
  std::ostringstream o;
  o.precision(6);
  o << to_string(s.status) << ": J = " << s.objective << ", worst violation " << s.worst_violation;
  if (!s.program.structure.empty()) o << ", " << s.program.structure;
  return o.str();
}

namespace {

std::string swarm_head(const SwarmSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "Particle swarm: " << to_string(s.status) << "\n"
    << "  structure   " << (s.program.structure.empty() ? "-" : s.program.structure) << "\n"
    << "  objective   " << s.objective << "\n";
  return o.str();
}

std::string swarm_tail(const SwarmSolution& s) {
  std::ostringstream o;
  o.precision(3);
  o << "  violation   " << s.worst_violation
    << (s.violation.empty() ? std::string() : " (" + s.violation + ")") << ", tolerance "
    << s.feasibility_tolerance << "\n"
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

}  // namespace

std::string brief_report(const SwarmSolution& s) {
  return swarm_head(s) + swarm_tail(s);
}

namespace {

std::string swarm_detail_lines(const SwarmSolution& s) {
  std::ostringstream o;
  o.precision(10);
  if (!s.flight.trajectory.empty()) o << "  final time  " << s.flight.final_time << "\n";
  o.precision(3);
  o << "  max |Psi|   " << largest_magnitude(s.terminal_residual) << "\n";
  if (!s.path_violation.empty())
    o << "  path/bounds largest violation " << largest_magnitude(s.path_violation) << "\n";
  if (!s.junction_violation.empty())
    o << "  junctions   " << largest_magnitude(s.junction_violation) << "\n";
  o.precision(10);
  if (s.polish.applied)
    o << "  polish      applied: J " << s.polish.objective_before << " -> " << s.objective << " in "
      << s.polish.flights << " flights, structure was " << s.polish.structure_before << "\n";
  else if (s.polish.tried || !s.polish.message.empty())
    o << "  polish      not applied: " << s.polish.message << "\n";
  return o.str();
}

}  // namespace

std::string full_report(const SwarmSolution& s) {
  return swarm_head(s) + swarm_detail_lines(s) + swarm_tail(s);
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

namespace {

// The root finder's status, unless it converged to something that is not
// the problem's answer (a duration or constraint broken, a failed flight).
std::string indirect_status(const IndirectSolution& s) {
  if (!s.root.ok() || s.ok()) return to_string(s.root.status);
  return std::string(to_string(s.root.status)) + ", not the problem's answer";
}

}  // namespace

std::string one_line(const IndirectSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << indirect_status(s) << ": J = " << s.objective << ", t_f = " << s.final_time;
  o.precision(3);
  o << ", |residual| " << s.root.residual_norm;
  if (s.duration_violation > 0.0)
    o << ", a phase duration " << s.duration_violation << " outside its bounds";
  if (s.constraint_violation > 0.0)
    o << ", breaks its " << s.violated_constraint << " by " << s.constraint_violation;
  return o.str();
}

namespace {

// The brief report's lines before its warning, which the full report keeps last.
std::string indirect_head(const IndirectSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "Indirect shooting: " << indirect_status(s) << "\n"
    << "  objective   " << s.objective << "\n"
    << "  final time  " << s.final_time << "\n";
  if (s.phase_end.size() > 1) {
    o << "  phase ends ";
    for (double t : s.phase_end) o << " " << t;
    o << "\n";
  }
  o.precision(3);
  o << "  residual    max |F| " << s.root.residual_norm << " against " << s.tolerance << " after "
    << s.root.iterations << " iterations (" << s.unknowns << " unknowns)\n";
  if (s.hamiltonian_drift >= 0.0) o << "  H drift     " << s.hamiltonian_drift << "\n";
  return o.str();
}

std::string indirect_warning(const IndirectSolution& s) {
  return s.ok() ? std::string() : "warning: " + s.failure() + "\n";
}

}  // namespace

std::string brief_report(const IndirectSolution& s) {
  return indirect_head(s) + indirect_warning(s);
}

std::string full_report(const IndirectSolution& s) {
  double psi = 0.0;
  for (double v : s.terminal_residual) psi = std::max(psi, std::abs(v));
  std::ostringstream o;
  o.precision(3);
  o << "  max |Psi|   " << psi << "\n"
    << "  flights     " << s.root.evaluations << " (residual evaluations, " << s.segments
    << (s.segments == 1 ? " segment" : " segments") << ")\n"
    << "  wall time   " << s.wall_seconds << " s\n";
  return indirect_head(s) + o.str() + indirect_warning(s);
}

}  // namespace fieldguide
