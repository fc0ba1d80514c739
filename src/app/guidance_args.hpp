// Internal: the flags of `fieldguide field`, `fit-law` and `guide`, the
// library options they stand for, and the command line that states them.
// The commands and `reproduce` both build their runs from these, so the
// command a report prints for a row is the run that produced it.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fieldguide/app/problem_registry.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/guidance/feedback_law.hpp"
#include "fieldguide/guidance/law_evaluation.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/guidance/open_loop_reference.hpp"

namespace fieldguide::app {

struct FieldArgs {
  std::string config;  // --config: a TOML run file (applied after parsing)
  std::string id, out, guess, method, sites = "problem", shard;
  std::vector<std::string> variants;
  int extremals = 0, nodes = 0, sweeps = 0, threads = 1;
  double margin = -1.0;
  std::uint64_t seed = 1;
  bool quiet = false;
};

struct LawArgs {
  std::string config;  // --config: a TOML run file (applied after parsing)
  std::string field, out, json, correlation = "auto";
  std::string form;                    // --form: empty, the recipe's
  std::vector<std::string> responses;  // --responses: empty, the problem's
  int regression = -1;
  double theta0 = 0, lower = 0, upper = 0, nugget = -1;
  double switching_layer = FeedbackLawOptions{}.switching_layer;
  bool force = false;  // --force: write the law even when it missed its validation target
};

struct GuideArgs {
  std::string config;  // --config: a TOML run file (applied after parsing)
  std::string id, model, json, csv, end = "problem", field, journal;
  std::vector<double> initial_state;
  std::vector<std::string> disturb;
  int trials = 0, nodes = 0;
  std::uint64_t seed = 1;
  double hold = 0.0;
  bool quiet = false;
};

/// The commands' flags, bound to their Args (the help text is the manual):
/// `field`, `fit-law` and `guide` register them, and `reproduce` reads run
/// configs through them.
void add_field_flags(CLI::App& command, FieldArgs& args, const ProblemRegistry& problems);
void add_fit_law_flags(CLI::App& command, LawArgs& args);
void add_guide_flags(CLI::App& command, GuideArgs& args);

/// The field's options from the flags (progress and workers aside),
/// starting from the problem's recipe.
FieldOptions field_from_flags(const FieldArgs& a, const Problem& problem,
                              const FieldRecipe& recipe);

/// The law selection the fit-law flags ask for, from the problem's recipe.
LawSelectionOptions selection_from_flags(const LawArgs& a, const RegisteredProblem& entry);

/// `--disturb FRACTION:r1,...,rn` for a problem of `states` states, and the
/// text of a disturbance as that flag reads it (exactly the same numbers).
Disturbance parse_disturbance(const std::string& text, int states);
std::string disturbance_text(const Disturbance& disturbance);

/// A law file's problem id and variant, read before the law itself so the
/// problem can be built as the law was fitted.
std::pair<std::string, std::string> law_problem(const std::string& path, const std::string& text);

/// What every rank of a guide run builds alike from the flags: the problem,
/// the law (read from --model), the yardstick (re-solves as the field was
/// solved, warm-started by --field's extremals) and the trials.
struct GuideSetup {
  Problem problem;
  FeedbackLaw law;
  OpenLoopReference reference;
  LawEvaluationOptions evaluation;
};
GuideSetup guide_setup(const GuideArgs& a, const ProblemRegistry& problems);

/// The commands these flags state, every non-default flag written out
/// ("fieldguide field ID --variant K=V --out F ..."); numbers in the shortest
/// form that reads back to the same double, so the line reruns the same run.
/// Progress, config and output-only flags (--quiet, --json, --csv) are left out.
std::string command_line(const FieldArgs& a);
std::string command_line(const LawArgs& a);
std::string command_line(const GuideArgs& a);

}  // namespace fieldguide::app
