// The test problems of P. Ghosh's dissertation (Ghosh 2013, "the
// dissertation" below; docs/methods.md [G13]), each written in its own file
// against the public API only — exactly as a user writes a problem of their
// own.
//
// Every factory returns a fieldguide::Problem: its statement (bounds, phases,
// uncertainty box). What the dissertation printed about it and how it solved
// it are typed data beside it, not in the problem: its figures
// (published_figures(id)) and closed-loop flights (published_flights(id)),
// the swarm's settings and parameterization (the
// *_swarm() functions, swarm_options(id)), its printed best swarm decision
// (published_decision(id)), the field and the feedback law (the *_field()
// and *_law() functions, field_recipe(id), law_recipe(id)).
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/guidance/field_recipe.hpp"
#include "fieldguide/guidance/law_recipe.hpp"
#include "fieldguide/problems/published_figure.hpp"
#include "fieldguide/problems/published_flight.hpp"
#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/semi_direct.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace fieldguide::seed {

// ---- options for the spec's [A] choices (defaults = the spec's reading) ----

/// 3.4 lift above 12°: the printed law is linear in (α − 12°); Bryson's own
/// code uses the square.
enum class LiftLaw { Linear, Quadratic };
/// How collocation sees the linear law's kink at 12° [A]: as printed
/// (nonsmooth: IPOPT stalls where the optimum rides the kink), or exactly as
/// its epigraph, with the lift coefficient a third control bounded by both
/// lines (smooth; exact wherever the bound is active, which the solution shows).
enum class LiftForm { Kinked, Epigraph };
struct B727Options {
  LiftLaw lift = LiftLaw::Linear;
  LiftForm form = LiftForm::Kinked;
  /// > 0 rounds the linear law's kink at 12° over this width (rad), so that
  /// collocation converges; decrease it towards 0 by continuation.
  double lift_smoothing = 0.0;
};

/// 3.5 exhaust velocity: printed 0.15, with which the published burns do not
/// reach the published solution; 1.5 does, so 1.5 is the default and the
/// printed value a variant (`exhaust-velocity`).
struct MultiburnOptions {
  double exhaust_velocity = 1.5;
};

/// 6: how a sampled de-orbit impulse sets the entry state; the text admits
/// both readings [A], Increment is the default.
enum class EntryMode {
  Increment,  ///< Table 6.2 entry plus the change that (6.18)–(6.19) predict
  Absolute    ///< entry state straight from (6.18)–(6.19)
};
struct AotvOptions {
  bool heat_rate_limit = true;  ///< false: the unconstrained problem of §6a
  EntryMode entry = EntryMode::Increment;
  /// Lowest flight-path angle at the exit (rad), as the terminal inequality
  /// γ_min − γ(t_f) ≤ 0; NaN (the dissertation's problem) leaves γ(t_f) free [A].
  /// The free problem's optimum grazes h0, so half its extremals climb
  /// above h0 and sink back, and a flight with a slightly low apogee never
  /// leaves the atmosphere: a floor gives the exit a margin.
  double exit_gamma_min = std::numeric_limits<double>::quiet_NaN();
  /// The limit the extremals are solved under (BTU/ft²/s; Table 6.2: 280).
  /// A lower one leaves a margin for the law's error at the heat peak.
  double heat_rate_max = 280.0;
};

struct AckleyOptions {
  int dimension = 2;
};

// ---- factories ----
fieldguide::Problem make_ackley(AckleyOptions options = {});
fieldguide::Problem make_ackley_constrained();
fieldguide::Problem make_max_energy_orbit();
fieldguide::Problem make_solar_sail();
fieldguide::Problem make_b727_climb(B727Options options = {});
fieldguide::Problem make_multiburn_transfer(MultiburnOptions options = {});
fieldguide::Problem make_two_link_arm();
fieldguide::Problem make_orbit_insertion();
fieldguide::Problem make_orbit_transfer();
fieldguide::Problem make_hcv_no_fly();
fieldguide::Problem make_ballistic_pursuit();
/// §5.5 in the semi-direct form (states x_P, y_P, μ − μ0, x_E, y_E; control
/// w_E; parameter μ0; the pursuer flies w_P = atan μ).
fieldguide::Problem make_ballistic_pursuit_semidirect();
fieldguide::Problem make_orbital_pursuit();
/// §5.5's and §5.6's games in the semi-direct form derived from their own
/// structs (fieldguide::semi_direct_form; layout in semi_direct.hpp).
fieldguide::Problem make_ballistic_pursuit_semi_direct(
    const fieldguide::SemiDirectOptions& options = {});
fieldguide::Problem make_orbital_pursuit_semi_direct(
    const fieldguide::SemiDirectOptions& options = {});
/// The semi-direct form derived from the game's own struct
/// (fieldguide::semi_direct_form) for the games that can take it,
/// "ballistic-pursuit" and "orbital-pursuit"; nullopt for any other id.
std::optional<fieldguide::Problem> derived_semi_direct_form(
    const std::string& id, const fieldguide::SemiDirectOptions& options = {});
fieldguide::Problem make_aotv(AotvOptions options = {});

/// AOTV entry state [h, φ, v (m/s), γ (rad)] for a de-orbit impulse ΔV1 (m/s)
/// from energy and angular momentum conservation, Eqs. (6.18)–(6.19).
struct EntryState {
  double speed;  ///< m/s
  double gamma;  ///< rad (negative: descending)
};
EntryState aotv_entry_from_deorbit(double delta_v1);

// ---- the swarms the dissertation ran (chapters 2, 3 and 6: N, n_iter,
// inertia, penalty stages, the control parameterization and its search
// box), and the best decisions it printed ----
fieldguide::SwarmSolveOptions ackley_swarm();
fieldguide::SwarmSolveOptions max_energy_orbit_swarm();
fieldguide::SwarmSolveOptions solar_sail_swarm();
fieldguide::SwarmSolveOptions b727_climb_swarm();
fieldguide::SwarmSolveOptions multiburn_transfer_swarm();
fieldguide::SwarmSolveOptions two_link_arm_swarm();
fieldguide::SwarmSolveOptions aotv_swarm();
// ---- the collocation mesh each problem starts from where the default
// (refinement's 10 × 4) is not the right start: the mesh the source used,
// or one that measured better ----
fieldguide::MeshStart max_energy_orbit_collocation_start();
fieldguide::MeshStart solar_sail_collocation_start();
fieldguide::MeshStart b727_climb_collocation_start();
fieldguide::MeshStart multiburn_transfer_collocation_start();
fieldguide::MeshStart two_link_arm_collocation_start();
fieldguide::MeshStart orbit_transfer_collocation_start();
fieldguide::MeshStart hcv_no_fly_collocation_start();
fieldguide::MeshStart ballistic_pursuit_collocation_start();
fieldguide::MeshStart aotv_collocation_start();

fieldguide::ShootingDecision max_energy_orbit_published();
fieldguide::ShootingDecision solar_sail_published();
fieldguide::ShootingDecision multiburn_transfer_published();
fieldguide::ShootingDecision two_link_arm_published();
fieldguide::ShootingDecision aotv_published();

// ---- the fields of extremals the dissertation built (§5.2–§5.6, §6: the
// extremal count, sites per extremal, method) and the two-link arm's ----
fieldguide::FieldRecipe two_link_arm_field();
fieldguide::FieldRecipe orbit_insertion_field();
fieldguide::FieldRecipe orbit_transfer_field();
fieldguide::FieldRecipe hcv_no_fly_field();
fieldguide::FieldRecipe ballistic_pursuit_field();
fieldguide::FieldRecipe orbital_pursuit_field();
fieldguide::FieldRecipe aotv_field();

// ---- the feedback laws the dissertation used (Tables 5.3, 5.5, 5.8, 5.10,
// 5.12 and 6.5: inputs, responses, correlation, trend degree, θ̂), and the
// two-link arm's, which reads the switching functions ----
fieldguide::LawRecipe two_link_arm_law();
fieldguide::LawRecipe orbit_insertion_law();
fieldguide::LawRecipe orbit_transfer_law();
fieldguide::LawRecipe hcv_no_fly_law();
fieldguide::LawRecipe ballistic_pursuit_law();
fieldguide::LawRecipe orbital_pursuit_law();
fieldguide::LawRecipe aotv_law();

// ---- what the dissertation printed about each problem (its tables' optima,
// residuals, site counts, memory), for the reproduction report and tests ----
std::vector<fieldguide::PublishedFigure> ackley_figures();
std::vector<fieldguide::PublishedFigure> ackley_constrained_figures();
std::vector<fieldguide::PublishedFigure> max_energy_orbit_figures();
std::vector<fieldguide::PublishedFigure> solar_sail_figures();
std::vector<fieldguide::PublishedFigure> b727_climb_figures();
std::vector<fieldguide::PublishedFigure> multiburn_transfer_figures();
std::vector<fieldguide::PublishedFigure> two_link_arm_figures();
std::vector<fieldguide::PublishedFigure> orbit_insertion_figures();
std::vector<fieldguide::PublishedFigure> orbit_transfer_figures();
std::vector<fieldguide::PublishedFigure> hcv_no_fly_figures();
std::vector<fieldguide::PublishedFigure> ballistic_pursuit_figures();
std::vector<fieldguide::PublishedFigure> orbital_pursuit_figures();
std::vector<fieldguide::PublishedFigure> aotv_figures();
/// The closed-loop flights chapters 5 and 6 print about each law (Tables
/// 5.1-5.2, 5.4, 5.7, 5.9, 5.11, 6.6-6.7).
std::vector<fieldguide::PublishedFlight> orbit_insertion_flights();
std::vector<fieldguide::PublishedFlight> orbit_transfer_flights();
std::vector<fieldguide::PublishedFlight> hcv_no_fly_flights();
std::vector<fieldguide::PublishedFlight> ballistic_pursuit_flights();
std::vector<fieldguide::PublishedFlight> orbital_pursuit_flights();
std::vector<fieldguide::PublishedFlight> aotv_flights();

struct Entry {
  std::string id;
  std::string title;
  std::function<fieldguide::Problem()> make;
  /// The field and the law its source recommends; default recipes where
  /// none is stated.
  fieldguide::FieldRecipe field;
  fieldguide::LawRecipe law;
  /// The swarm it was solved with; empty: none stated (solve it by collocation).
  std::optional<fieldguide::SwarmSolveOptions> swarm;
  /// The best swarm decision the dissertation printed; empty: none.
  std::optional<fieldguide::ShootingDecision> published;
  /// The figures the dissertation printed about it (the *_figures() function).
  std::vector<fieldguide::PublishedFigure> figures;
  /// The mesh collocation starts from (the *_collocation_start() function;
  /// also field.collocation_start); empty: collocation's defaults.
  std::optional<fieldguide::MeshStart> collocation_start;
  /// The closed-loop flights it printed (the *_flights() function); empty: none.
  std::vector<fieldguide::PublishedFlight> flights;
};
/// All seed problems in the order of the dissertation.
std::vector<Entry> seed_problems();
/// Looks an id up; throws fieldguide::Error listing the known ids.
fieldguide::Problem make_seed_problem(const std::string& id);
/// The field and law recipes of seed problem `id` (Entry::field, Entry::law);
/// throw fieldguide::Error listing the known ids.
fieldguide::FieldRecipe field_recipe(const std::string& id);
/// CollocationOptions that start from seed problem `id`'s mesh
/// (Entry::collocation_start; the defaults where it states none); throws
/// fieldguide::Error listing the known ids.
fieldguide::CollocationOptions collocation_options(const std::string& id);
fieldguide::LawRecipe law_recipe(const std::string& id);
/// Entry::swarm and Entry::published of seed problem `id`; throw
/// fieldguide::Error listing the known ids.
std::optional<fieldguide::SwarmSolveOptions> swarm_options(const std::string& id);
std::optional<fieldguide::ShootingDecision> published_decision(const std::string& id);
/// Entry::figures of seed problem `id`, and the one of `key` among them
/// (nullopt when it printed none); throw fieldguide::Error listing the known ids.
std::vector<fieldguide::PublishedFigure> published_figures(const std::string& id);
std::optional<fieldguide::PublishedFigure> published_figure(const std::string& id,
                                                            const std::string& key);
/// Entry::flights of seed problem `id`; throws fieldguide::Error listing the known ids.
std::vector<fieldguide::PublishedFlight> published_flights(const std::string& id);

/// The spec's [A] alternatives by name, e.g. {"lift", "quadratic"} for
/// b727-climb. Keys: ackley dimension=D; b727-climb lift=linear|quadratic,
/// lift-smoothing=radians, lift-form=kinked|epigraph;
/// multiburn-transfer exhaust-velocity=c; aotv heat-rate-limit=true|false,
/// entry=increment|absolute, heat-rate-max=BTU/ft²/s, exit-gamma-min=radians. An unknown key or
/// value throws Error naming it.
using Variants = std::map<std::string, std::string>;
fieldguide::Problem make_seed_problem(const std::string& id, const Variants& variants);
/// Reads "KEY=VALUE[,KEY=VALUE]" (a ProblemInfo::variant, as field and law
/// files record it; empty: none).
Variants parse_variant_text(const std::string& text);
/// Reads command-line --variant values, one "KEY=VALUE" each.
Variants parse_variant_list(const std::vector<std::string>& list);
/// Text listing the variant keys (for --help).
std::string variants_help();
/// The variant keys problem `id` takes, e.g. "dimension=D" (empty: none).
std::string variants_help(const std::string& id);

/// Degrees (and minutes) to radians: dms(80, 38) = 80°38′.
inline double dms(double degrees, double minutes = 0.0) {
  return (degrees + minutes / 60.0) * 3.14159265358979323846 / 180.0;
}

}  // namespace fieldguide::seed
