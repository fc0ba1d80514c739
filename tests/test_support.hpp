// Small helpers shared by the test files.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/guidance/feedback_law.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/simulate.hpp"

// Expects `statement` to throw fieldguide::Error whose message (what(), with
// its hint) contains `text`.
#define EXPECT_THROW_MSG(statement, text)                                         \
  do {                                                                            \
    try {                                                                         \
      statement;                                                                  \
      ADD_FAILURE() << #statement " did not throw";                               \
    } catch (const ::fieldguide::Error& e) {                                      \
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what(); \
    }                                                                             \
  } while (false)

namespace fieldguide::testing {

// The dissertation's printed swarm decision flown through the dynamics.
inline Trajectory published_flight(const Problem& p, const ShootingDecision& published) {
  const OpenLoopProgram prog = decode_decision(p, published.parameterization, published.decision);
  SimulationOptions o;
  o.ode = {1e-10, 1e-12};
  return simulate(p, prog.law, prog.phase_end, p.info().initial_state, {}, o).trajectory;
}

inline double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// An extremal's own sites flown open loop, the control linear between them:
// max |Ψ| at its final time says how well the sites describe the extremal.
inline double flown_sites_miss(const Problem& problem, const Extremal& e) {
  const std::vector<double> end = {e.final_time};
  const SimulationResult r =
      simulate(problem, control_from_trajectory(e.trajectory), end, e.initial_state, {}, {});
  return max_abs(r.terminal);
}

// A law of one kriging model, no closed-loop choice: the recipe's law with
// this correlation and trend degree, θ by maximum likelihood.
inline FeedbackLawOptions fixed_model(const LawRecipe& recipe, Correlation correlation,
                                      int regression) {
  FeedbackLawOptions o = law_options(recipe);
  o.kriging.correlation = correlation;
  o.kriging.regression = regression;
  return o;
}

}  // namespace fieldguide::testing
