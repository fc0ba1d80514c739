// A field of extremals (docs/methods.md §5; Ghosh 2013, chapters 4–6): maximin Latin
// hypercube samples of the problem's uncertain initial box, one optimal
// trajectory per sample, by Gauss collocation warm-started from the nominal
// or by indirect shooting continued from the nominal's unknowns.
//
// The field file is JSON lines: a header line, then one line per finished
// extremal, appended and flushed as soon as it is solved, so an interrupted
// run resumes where it stopped without recomputing or duplicating anything.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/guidance/field_recipe.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"

namespace fieldguide {

/// What became of one extremal; only Solved ones become sites of a law.
enum class ExtremalStatus {
  Solved,             ///< converged (collocation: and its re-flight agreed)
  ReflightDisagrees,  ///< collocation converged, but its control flown does not reproduce it
  NlpFailed,          ///< collocation did not converge
  ShootingFailed,     ///< indirect shooting did not converge
  NotSolved           ///< not attempted yet
};
/// "solved", "reflight-disagrees", "nlp-failed", "shooting-failed", "not-solved".
const char* to_string(ExtremalStatus status);
/// The status named by to_string; nullopt for any other text.
std::optional<ExtremalStatus> extremal_status_from_string(const std::string& text);

struct Extremal {
  int index = 0;                      ///< position in the LHS design
  std::vector<double> sample;         ///< the box sample
  std::vector<double> initial_state;  ///< x0 it implies
  ExtremalStatus status = ExtremalStatus::NotSolved;
  /// The solver's own words and numbers, e.g. "NLP converged" or
  /// "re-flight states 2.1e-02, cost 3.0e-04".
  std::string detail;
  std::string start;       ///< "nominal", "neighbour", "naive"
  double objective = 0.0;  ///< minimized J
  double final_time = 0.0;
  Trajectory trajectory;  ///< nodes with costates
  bool ok() const { return status == ExtremalStatus::Solved; }
};

/// CollocationOptions with a field's default start (x0 held).
inline CollocationOptions field_collocation_defaults() {
  CollocationOptions o;
  o.naive_start = NaiveStart::Constant;
  return o;
}

class RemoteWorkers;  // guidance/remote_workers.hpp
class TaskSource;

/// How generate_field makes a field. The defaults are a complete choice for
/// any problem with a box; field_options(recipe) gives a problem's
/// recommended one.
struct FieldOptions {
  int extremals = 20;       ///< maximin Latin hypercube samples of the box
  std::uint64_t seed = 1;   ///< LHS seed
  int candidates = 100;     ///< best-of-P maximin designs
  int exchange_sweeps = 0;  ///< maximin exchange improvement sweeps
  /// Widen every side of the box by this fraction of its width, in [0, 1]: a
  /// law is least accurate at the edge of its field, so extremals a little
  /// past the box the law is flown in help there.
  double margin = 0.0;
  /// Sites per extremal where the solver's options leave it open: > 2,
  /// collocation on this many − 2 LG nodes (so each extremal gives this many
  /// sites with τ = ±1) unless collocation.nodes is given, and shooting
  /// output at this many points unless indirect.output_points is given. 0:
  /// collocation.start's nodes (else 20) and 201 points.
  int sites_per_extremal = 0;
  /// Collocation settings. Without nodes given, the nominal is solved first
  /// on collocation.start (when given) and then on the field's nodes from it: a
  /// start good on a coarse mesh can wander to another local optimum on a
  /// fine one (§5.4).
  /// The nominal starts from x0 held (NaiveStart::Constant): the fields and
  /// laws of docs/benchmarks.md were built that way, and the straight-line
  /// start moves some fields enough to change their closed-loop model choice
  /// (docs/reliability.md).
  CollocationOptions collocation = field_collocation_defaults();
  std::string path;  ///< field file (JSON lines); empty = keep in memory only
  /// Empty: extremal_method(problem). Indirect on a problem without
  /// optimal_control is refused.
  std::optional<ExtremalMethod> method;
  /// Shooting settings for Indirect (output_points: see sites_per_extremal).
  IndirectOptions indirect;
  SiteSpacing sites = SiteSpacing::Time;
  /// Start of the nominal solve (e.g. a swarm or replay trajectory); empty:
  /// collocation's naive start. Problems with several local optima need one.
  std::optional<Trajectory> nominal_guess;
  /// Tried when the nominal fails from the naive start (no nominal_guess):
  /// this swarm decision flown from the nominal initial state (FieldRecipe::nominal_fallback).
  std::optional<ShootingDecision> nominal_fallback;
  /// Where shooting starts the nominal (FieldRecipe::shooting_guess); empty:
  /// the costates of a collocation solve, or for a game, which collocation
  /// cannot give them, the max–min swarm's checked saddle point
  /// (starting_guess: seconds of work).
  std::optional<IndirectGuess> shooting_guess;
  /// Extremals solved at once; the field is the same for any count. Shooting
  /// uses threads; collocation uses forked worker processes (IPOPT 3.11 with
  /// MUMPS is not thread-safe), each result returned through a pipe.
  int threads = 1;
  /// Solve only one slice of the field, for a scheduler's job array: the
  /// extremals whose design index i has i mod shards == shard (each from the
  /// nominal, then the failed ones again from their slice's neighbours). The
  /// file holds that slice (its header says which); merge_field_shards joins
  /// the slices. 1: the whole field.
  int shard = 0, shards = 1;
  /// Workers in other processes (MPI ranks) that solve the extremals, one at
  /// a time each, instead of `threads` here; not owned, and each must be
  /// running serve_field with these options. The field is the same.
  RemoteWorkers* workers = nullptr;
  /// Called after each extremal (from one thread at a time): (finished, total, the extremal).
  std::function<void(int, int, const Extremal&)> progress;

  /// Throws Error naming the field: fewer than 1 extremal, 1 or 2 (or a
  /// negative count of) sites per extremal, a margin outside [0, 1].
  void validate() const;
};

/// The options of the field a recipe describes: its extremals, sites per
/// extremal, method, spacing and margin. Throws Error as FieldOptions::validate.
FieldOptions field_options(const FieldRecipe& recipe);

struct ExtremalField {
  std::string problem;
  std::string variant;  ///< the problem's info().variant (empty: as stated)
  /// How its extremals were solved (the field file records it): the open-loop
  /// optima a law built on it is judged against are solved the same way.
  ExtremalMethod method = ExtremalMethod::Collocation;
  std::vector<Extremal> extremals;  ///< in design order, successful or not
  int resumed = 0;                  ///< extremals read back from the file
  int failed() const;
};

/// How many extremals were solved and by which method, the spread of their
/// final times and costs, each failure's status and reason (the first 5),
/// and a warning line when any failed.
std::string brief_report(const ExtremalField& field);

/// How the problem's extremals are solved when nothing says otherwise:
/// Indirect for a game that states optimal_control (collocation cannot find
/// a saddle point directly), else Collocation.
ExtremalMethod extremal_method(const Problem& problem);

/// The LHS samples of the box (rows), as generate_field draws them.
std::vector<std::vector<double>> field_samples(const Problem& problem, const FieldOptions& options);

/// Generates (or resumes) the field. Throws Error when the problem has no
/// box, the nominal cannot be solved, or the field file belongs to another
/// problem or other settings.
ExtremalField generate_field(const Problem& problem, const FieldOptions& options);

/// Joins the slices of one field (FieldOptions::shard, shards), one file
/// each, into `out` as generate_field writes a whole field: the header
/// without the slice, every extremal in design order, each line as its
/// slice holds it. Throws Error, writing nothing, when the slices were made
/// with other settings, a slice is given twice or is missing, or an extremal
/// is missing (an unfinished slice: rerun it, it resumes) or appears twice.
ExtremalField merge_field_shards(const std::vector<std::string>& slices, const std::string& out);

/// The worker's side of a field whose coordinator runs generate_field with
/// FieldOptions::workers (remote_workers.hpp): the same samples and nominal
/// solve (so `problem` and `options` must equal the coordinator's;
/// options.path is not read), then each extremal `source` names, solved
/// from the nominal, until released. Throws Error for a task outside the field.
void serve_field(const Problem& problem, const FieldOptions& options, TaskSource& source);

/// Reads a field file; validates every line (a truncated last line, as a
/// kill leaves it, is ignored and reported in resumed/extremals).
ExtremalField read_field(const std::string& path);
/// The same for a field file's text; `source` names it in messages. Throws
/// Error naming source:line for a damaged line, a wrong header or bad values.
ExtremalField parse_field(const std::string& text, const std::string& source);

}  // namespace fieldguide
