// How a problem's field of extremals is best made: how many extremals, how
// many sites each, solved how, the sites placed how, sampled how far past
// the box. Typed data kept beside a problem, as a LawRecipe is
// (guidance/law_recipe.hpp): the problems library gives Ghosh's (2013) recipes
// (`seed::field_recipe`), a registry entry carries one for every command
// (`app::RegisteredProblem::field`), and `field_options(recipe)`
// (guidance/extremal_field.hpp) makes the options generate_field takes.
// The uncertainty box itself is the problem's (ProblemInfo::field.box).
#pragma once

#include <optional>
#include <string>

#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/indirect_guess.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"

namespace fieldguide {

/// Where an extremal's observation sites go [A] (Ghosh (2013) gives only their
/// number): evenly in time (collocation: the LG nodes), or evenly in arc
/// length of the curve (t/t_f, u_k/range_k), which moves sites to where the
/// control turns fast (collocation: taken from its control polynomial flown
/// through the dynamics, costates interpolated from the nodes).
/// Where the control turns fast in a short part of the flight, sites evenly
/// in time describe that turn too coarsely for a law to follow it
/// (docs/benchmarks.md measures it on the orbit transfer).
enum class SiteSpacing { Time, ControlArcLength };

/// How extremals are solved: a field's, and the open-loop optima that flights
/// are judged against (OpenLoopReference).
enum class ExtremalMethod {
  Collocation,  ///< Gauss pseudospectral collocation on IPOPT, warm-started along the field
  /// Indirect shooting on the minimum principle, continued from the nominal's
  /// unknowns; needs the problem's optimal_control(t, x, λ). A game's
  /// semi-direct extremals are solved this way too (the same saddle point).
  Indirect,
};
/// "gpm", "indirect" (the command line's and the field file's words).
const char* to_string(ExtremalMethod method);
/// Inverse of to_string; throws Error naming the choices.
ExtremalMethod extremal_method_from_string(const std::string& text);

/// A problem's recommended field (see the file comment). A default-constructed
/// recipe is a complete one: 20 extremals of the collocation's own node
/// count, solved by the problem's kind (extremal_method), sites in time, the
/// box itself.
struct FieldRecipe {
  int extremals = 20;  ///< maximin Latin hypercube samples of the box
  /// Sites per extremal: collocation on this many − 2 LG nodes (so each
  /// extremal gives this many sites with τ = ±1), shooting output at this
  /// many points; 0: the collocation options' nodes and shooting's 201 points.
  int sites_per_extremal = 0;
  /// Empty: extremal_method(problem), indirect for a game, collocation otherwise.
  std::optional<ExtremalMethod> method;
  SiteSpacing sites = SiteSpacing::Time;
  /// Extremals sampled this fraction of each side's width past the box (a
  /// law is least accurate at its field's edge); the law is flown inside it.
  double margin = 0.0;
  /// Where the nominal extremal starts when collocation fails from its naive
  /// start: this swarm decision (e.g. the source's printed best) flown from
  /// the nominal initial state. Empty: none.
  std::optional<ShootingDecision> nominal_fallback;
  /// Where shooting starts the nominal extremal (ExtremalMethod::Indirect);
  /// empty: collocation's costates, or for a game (collocation has no
  /// saddle-point costates) the max–min swarm's checked saddle point, found
  /// again by every consumer: state one to save that. The open-loop optima a
  /// law is judged against use it as well: pass it to
  /// LawSelectionOptions::shooting_guess and OpenLoopReference (field_options
  /// copies it into FieldOptions::shooting_guess).
  std::optional<IndirectGuess> shooting_guess;
  /// The collocation mesh the nominal extremal is solved on first, and the
  /// extremals' node count when sites_per_extremal leaves it open (see
  /// FieldOptions::collocation); the open-loop optima a law is judged
  /// against are re-solved from it too: pass it to
  /// LawSelectionOptions::collocation_start and to the CollocationOptions of
  /// OpenLoopReference (field_options copies it into
  /// FieldOptions::collocation.start). Empty: collocation's own defaults.
  std::optional<MeshStart> collocation_start;

  /// Throws Error as FieldOptions::validate does for the options it makes.
  void validate() const;
};

}  // namespace fieldguide
