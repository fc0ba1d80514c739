// A feedback law as dependency-free C99: the kriging coefficients embedded as
// static constant arrays, one function that evaluates the law with no
// allocation and no global state, and no library call but fabs (pow as well
// for the general-exponential correlation; exp is portable_exp, inline). For
// flight computers and other targets where the C++ library cannot go.
#pragma once

#include <string>

#include "fieldguide/guidance/feedback_law.hpp"

namespace fieldguide {

struct CLawSource {
  std::string name;    ///< the C identifier prefix; files are name.h and name.c
  std::string header;  ///< name.h: sizes, the function's contract, the model's provenance
  std::string source;  ///< name.c: coefficients and the evaluator
};

/// Generates C for `law`. The emitted function is
///   int NAME_evaluate(double t, const double x[NAME_STATES],
///                     double u[NAME_CONTROLS], double* t_go);
/// which writes the controls the law predicts (saturated at the law's bounds,
/// or set from a switching function's sign as FeedbackLaw::evaluate does;
/// other entries of u are left as they are) and the time-to-go (NaN when the
/// law has none; t_go may be NULL), and returns 0, or −1 without writing
/// anything when t or a state the law reads is not finite. It computes what
/// FeedbackLaw::evaluate does, operation for operation, so compiled without
/// fused multiply-add contraction the two agree bit for bit.
/// `name` must be a C identifier (letters, digits, '_', not starting with a
/// digit); throws Error otherwise.
CLawSource export_law_c(const FeedbackLaw& law, const std::string& name);

/// A default `name` for a law of `problem_id`: "law_" + the id with every
/// character that cannot appear in a C identifier replaced by '_'.
std::string default_c_name(const std::string& problem_id);

}  // namespace fieldguide
