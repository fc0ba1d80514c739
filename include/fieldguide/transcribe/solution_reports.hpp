// Human-readable summaries of the transcription layer's answers, in the
// spirit of Ceres' Summary::BriefReport(): what ended the solve, how accurate
// the answer is, and a warning line when it is not to be trusted. Every line
// of a brief report ends with '\n'; one_line gives the same in one line
// without a newline (for a repr).
#pragma once

#include <string>

#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace fieldguide {

/// Status, objective, final time, mesh (status, size, error estimate against
/// its tolerance), re-flight, and "warning: ..." when not accurate().
std::string brief_report(const CollocationSolution& solution);
/// The brief report with the NLP's residuals and scaling, the problem's
/// constraint residuals (largest |Ψ|, junction residual and path value),
/// the start without a guess, and one line per mesh solve (segments, nodes,
/// error estimate, IPOPT iterations, seconds).
std::string full_report(const CollocationSolution& solution);
/// Status, structure, objective, largest violation and which constraint it is.
std::string brief_report(const SwarmSolution& solution);
/// The brief report with the final time, the terminal, path/bound and
/// junction residuals, and what the polish did.
std::string full_report(const SwarmSolution& solution);
/// Which start won, then the winner's collocation report and the candidates' count.
std::string brief_report(const GuessFreeSolution& solution);
/// Root status, residual against its tolerance, objective, t_f and the
/// Hamiltonian's drift.
std::string brief_report(const IndirectSolution& solution);
/// The brief report with the largest |Ψ|, the flights the root finder made,
/// the shooting segments and the wall time.
std::string full_report(const IndirectSolution& solution);

/// e.g. "accurate: J = 0.8, t_f = 1.2, mesh converged (4 segments, error 3e-07)".
std::string one_line(const CollocationSolution& solution);
/// e.g. "converged: J = 0.81, worst violation 2e-3, 2 burns".
std::string one_line(const SwarmSolution& solution);
/// e.g. "converged: J = 0.8, t_f = 1.2, |residual| 1e-11".
std::string one_line(const IndirectSolution& solution);

}  // namespace fieldguide
