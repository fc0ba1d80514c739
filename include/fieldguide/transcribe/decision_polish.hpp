// A swarm's decision refined in its own parameterization: the structure
// genes (spline degrees, burn counts, start levels, switch counts) held, the
// continuous genes (B-spline coefficients, burn and switch times, phase
// durations, static parameters) optimized by IPOPT within the swarm's search
// box, min J subject to the terminal constraints Ψ = 0 and g ≤ 0. Every value
// comes from a flight of the decoded program, the derivatives from central
// differences of those flights (optimize/difference_nlp.hpp). The answer is
// a local optimum of the parameterization, not the noisy point near one that
// a swarm stops at.
#pragma once

#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/numerics/ode.hpp"
#include "fieldguide/optimize/nlp.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"

namespace fieldguide {

struct DecisionPolishOptions {
  NlpOptions nlp = [] {
    NlpOptions o;
    o.exact_hessian = false;  // finite differences give first derivatives only
    o.max_iterations = 200;
    // Differences of adaptive flights carry noise of about rtol / step in
    // the gradient, which stalls the dual infeasibility near 1e-4 (measured
    // on the solar sail): the objective is then settled to 1e-7, and that
    // is accepted after IPOPT's 15 acceptable iterations.
    o.tolerance = 1e-8;
    o.acceptable_tolerance = 1e-3;
    o.constraint_tolerance = 1e-9;
    return o;
  }();
  /// Central-difference step as a fraction of each gene's search width.
  double relative_step = 1e-7;
  /// Tight enough that the differences see the genes, not the step control.
  OdeOptions ode = {1e-12, 1e-12};
  /// Each control saturated at its bounds, as ShootingOptions::clamp_controls.
  bool clamp_controls = false;
  void validate() const;  ///< throws Error naming the option
};

struct DecisionPolish {
  NlpSummary nlp;
  /// The polished decision (the given one where IPOPT ended without a usable point).
  std::vector<double> decision;
  double objective_before = 0.0, objective = 0.0;  ///< J flown before and after
  long flights = 0;                                ///< integrations, the differences included
};

/// Why the problem's decisions cannot be polished, empty when they can: a
/// static problem (no flight), path constraints or state bounds (a peak
/// along a flight is not a smooth function of the genes), junction
/// conditions (not among the NLP's constraints yet).
std::string decision_polish_refusal(const Problem& problem);

/// Polishes `decision` (of decode_decision's layout). Throws Error with
/// decision_polish_refusal's reason, or for a decision of the wrong length.
DecisionPolish polish_decision(const Problem& problem, const ShootingParameterization& shooting,
                               const std::vector<double>& decision,
                               const DecisionPolishOptions& options = {});

}  // namespace fieldguide
