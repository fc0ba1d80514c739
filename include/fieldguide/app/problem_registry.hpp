// The problems the fieldguide command line can name. Every command that takes
// a problem id (solve, field, fit-law, guide, simulate, replay, list) looks it
// up here, so a problem of your own gets every command by being registered:
//
//     #include <iostream>
//     #include "fieldguide/app/cli.hpp"
//
//     int main(int argc, char** argv) {
//       fieldguide::app::ProblemRegistry problems = fieldguide::app::builtin_problems();
//       problems.add("my-problem", [] { return fieldguide::Problem{MyProblem{}}; });
//       return fieldguide::app::run_cli(argc, argv, problems);
//     }
//
// then `./my-tool solve my-problem --method pso+gpm`, `./my-tool field
// my-problem --out f.jsonl`, and so on (docs/tutorial.md, section 8). Field
// and law files record the problem's id, so they are read back through the
// same registry.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/guidance/field_recipe.hpp"
#include "fieldguide/guidance/law_recipe.hpp"
#include "fieldguide/transcribe/semi_direct.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace fieldguide::app {

/// Named alternatives of a problem's statement, KEY → VALUE (`--variant
/// KEY=VALUE` on the command line; ProblemInfo::variant in field and law files).
using ProblemVariants = std::map<std::string, std::string>;

/// One problem the command line can name.
struct RegisteredProblem {
  /// What commands take (`fieldguide solve ID`). The problem it makes must
  /// report the same info().id: field and law files are bound to it.
  std::string id;
  /// One line for `fieldguide list`; empty: the problem's info().title.
  std::string title;
  /// Builds the problem for the given variants. Called once per command.
  std::function<Problem(const ProblemVariants&)> make;
  /// The variants `make` understands, for --help (e.g. "dimension=D");
  /// empty: the problem takes none, and the registry refuses any given.
  std::string variants;
  /// Where the problem comes from, shown by `list`: "seed", "classic", or
  /// the label a user gives (default "user").
  std::string group = "user";
  /// The field `field` builds for it unless told otherwise (and the method
  /// `guide` re-solves its open-loop optima with); the default recipe: 20
  /// extremals, the method by the problem's kind, sites in time.
  FieldRecipe field;
  /// The feedback law `fit-law` builds for it unless told otherwise; the
  /// default recipe reads every state and predicts every control (and
  /// t_go), its kriging model chosen in closed loop.
  LawRecipe law;
  /// The swarm `solve --method pso` and `pso+gpm` run on it unless told
  /// otherwise: its control parameterization (which a dynamic problem needs
  /// for the swarm) and the swarm's settings. Empty: none stated; `solve`
  /// then defaults to collocation, and `--method pso` runs PsoOptions'
  /// defaults, which only a static problem can use.
  std::optional<SwarmSolveOptions> swarm;
  /// The mesh `solve`, `suite` and the guess-free pipeline's collocation
  /// start from (CollocationOptions::start) unless --nodes fixes one; empty:
  /// collocation's defaults. The field's own is field.collocation_start.
  std::optional<MeshStart> collocation_start;
  /// `solve` without --method runs this swarm (Ghosh's (2013) swarm
  /// problems) when it can parameterize the problem as built, rather than
  /// collocation. Needs `swarm`.
  bool swarm_by_default = false;
  /// A game's semi-direct form derived from its struct (semi_direct_form in
  /// transcribe/semi_direct.hpp), which `solve --method semi-direct` solves
  /// guess-free and checks by both best responses. Empty: none.
  std::function<Problem(const SemiDirectOptions&)> semi_direct;
};

/// An ordered set of problems with unique ids. Cheap to copy; not modified
/// by the commands, so one registry may serve several run_cli calls.
class ProblemRegistry {
 public:
  /// Adds a problem without variants. Throws Error for an empty id, an id
  /// already registered, or an empty factory.
  ProblemRegistry& add(std::string id, std::function<Problem()> make, std::string title = {},
                       std::string group = "user");
  /// Adds a problem with variants or recipes (or any entry built by hand);
  /// the same checks, and the recipes' (FieldRecipe and LawRecipe::validate).
  ProblemRegistry& add(RegisteredProblem entry);

  /// The entry with this id, or nullptr.
  const RegisteredProblem* find(const std::string& id) const;
  bool contains(const std::string& id) const { return find(id) != nullptr; }

  /// Builds problem `id` with `variants`. Throws Error listing the known ids
  /// for an unknown id, naming the problem when it takes no variants but
  /// some were given, and when the problem made reports another info().id.
  Problem make(const std::string& id, const ProblemVariants& variants = {}) const;

  /// Every entry, in the order added.
  const std::vector<RegisteredProblem>& entries() const { return entries_; }
  /// "variants: ID KEYS; ID KEYS" over the entries that take any (for --help).
  std::string variants_help() const;

 private:
  std::vector<RegisteredProblem> entries_;
};

/// The problems the `fieldguide` command knows: the problems of Ghosh
/// (2013) (group "seed") then the classic benchmarks (group "classic").
ProblemRegistry builtin_problems();

/// "KEY=VALUE[,KEY=VALUE]" (as field and law files record a variant; empty:
/// none). Throws Error for an item without '='.
ProblemVariants variants_from_text(const std::string& text);
/// One "KEY=VALUE" per item (repeated --variant options).
ProblemVariants variants_from_list(const std::vector<std::string>& items);

}  // namespace fieldguide::app
