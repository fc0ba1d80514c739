#include "fieldguide/problems/seed_problems.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace fieldguide::seed {

std::vector<Entry> seed_problems() {
  // Titles are read from each problem's info() so there is one source of truth.
  using Make = std::function<fieldguide::Problem()>;
  struct Recipes {
    Make make;
    fieldguide::FieldRecipe field;
    fieldguide::LawRecipe law;
    std::optional<fieldguide::SwarmSolveOptions> swarm;
    std::optional<fieldguide::ShootingDecision> published;
    std::vector<fieldguide::PublishedFigure> figures;
    std::optional<fieldguide::MeshStart> collocation_start = {};
    std::vector<fieldguide::PublishedFlight> flights = {};
  };
  const std::vector<Recipes> makers = {
      {[] { return make_ackley(); }, {}, {}, ackley_swarm(), {}, ackley_figures()},
      // Its swarm settings are not given: PsoOptions' defaults.
      {make_ackley_constrained,
       {},
       {},
       fieldguide::SwarmSolveOptions{},
       {},
       ackley_constrained_figures()},
      {make_max_energy_orbit,
       {},
       {},
       max_energy_orbit_swarm(),
       max_energy_orbit_published(),
       max_energy_orbit_figures(),
       max_energy_orbit_collocation_start()},
      {make_solar_sail,
       {},
       {},
       solar_sail_swarm(),
       solar_sail_published(),
       solar_sail_figures(),
       solar_sail_collocation_start()},
      {[] { return make_b727_climb(); },
       {},
       {},
       b727_climb_swarm(),
       {},
       b727_climb_figures(),
       b727_climb_collocation_start()},
      {[] { return make_multiburn_transfer(); },
       {},
       {},
       multiburn_transfer_swarm(),
       multiburn_transfer_published(),
       multiburn_transfer_figures(),
       multiburn_transfer_collocation_start()},
      {make_two_link_arm, two_link_arm_field(), two_link_arm_law(), two_link_arm_swarm(),
       two_link_arm_published(), two_link_arm_figures(), two_link_arm_collocation_start()},
      {make_orbit_insertion,
       orbit_insertion_field(),
       orbit_insertion_law(),
       {},
       {},
       orbit_insertion_figures(),
       {},
       orbit_insertion_flights()},
      {make_orbit_transfer,
       orbit_transfer_field(),
       orbit_transfer_law(),
       {},
       {},
       orbit_transfer_figures(),
       orbit_transfer_collocation_start(),
       orbit_transfer_flights()},
      {make_hcv_no_fly,
       hcv_no_fly_field(),
       hcv_no_fly_law(),
       {},
       {},
       hcv_no_fly_figures(),
       hcv_no_fly_collocation_start(),
       hcv_no_fly_flights()},
      {make_ballistic_pursuit,
       ballistic_pursuit_field(),
       ballistic_pursuit_law(),
       {},
       {},
       ballistic_pursuit_figures(),
       ballistic_pursuit_collocation_start(),
       ballistic_pursuit_flights()},
      {make_ballistic_pursuit_semidirect, {}, {}, {}, {}, {}},
      {make_orbital_pursuit,
       orbital_pursuit_field(),
       orbital_pursuit_law(),
       {},
       {},
       orbital_pursuit_figures(),
       {},
       orbital_pursuit_flights()},
      {[] { return make_aotv(); }, aotv_field(), aotv_law(), aotv_swarm(), aotv_published(),
       aotv_figures(), aotv_collocation_start(), aotv_flights()}};
  std::vector<Entry> entries;
  for (const Recipes& m : makers) {
    const fieldguide::Problem p = m.make();
    // The field's extremals and the open-loop optima its law is judged
    // against start from the same mesh as the problem's own solves.
    fieldguide::FieldRecipe field = m.field;
    field.collocation_start = m.collocation_start;
    entries.push_back({p.id(), p.info().title, m.make, field, m.law, m.swarm, m.published,
                       m.figures, m.collocation_start, m.flights});
  }
  return entries;
}

namespace {
const Entry& seed_entry(const std::string& id, const std::vector<Entry>& entries) {
  std::string known;
  for (const auto& e : entries) {
    if (e.id == id) return e;
    known += (known.empty() ? "" : ", ") + e.id;
  }
  throw fieldguide::Error("unknown problem id '" + id + "'", "known ids: " + known);
}
}  // namespace

fieldguide::Problem make_seed_problem(const std::string& id) {
  return seed_entry(id, seed_problems()).make();
}

fieldguide::FieldRecipe field_recipe(const std::string& id) {
  return seed_entry(id, seed_problems()).field;
}

fieldguide::LawRecipe law_recipe(const std::string& id) {
  return seed_entry(id, seed_problems()).law;
}

fieldguide::CollocationOptions collocation_options(const std::string& id) {
  fieldguide::CollocationOptions o;
  o.start = seed_entry(id, seed_problems()).collocation_start;
  return o;
}

std::optional<fieldguide::SwarmSolveOptions> swarm_options(const std::string& id) {
  return seed_entry(id, seed_problems()).swarm;
}

std::optional<fieldguide::Problem> derived_semi_direct_form(
    const std::string& id, const fieldguide::SemiDirectOptions& options) {
  if (id == "ballistic-pursuit") return make_ballistic_pursuit_semi_direct(options);
  if (id == "orbital-pursuit") return make_orbital_pursuit_semi_direct(options);
  return std::nullopt;
}

std::optional<fieldguide::ShootingDecision> published_decision(const std::string& id) {
  return seed_entry(id, seed_problems()).published;
}

std::vector<fieldguide::PublishedFigure> published_figures(const std::string& id) {
  return seed_entry(id, seed_problems()).figures;
}

std::vector<fieldguide::PublishedFlight> published_flights(const std::string& id) {
  return seed_entry(id, seed_problems()).flights;
}

std::optional<fieldguide::PublishedFigure> published_figure(const std::string& id,
                                                            const std::string& key) {
  return fieldguide::find_figure(published_figures(id), key);
}

namespace {

std::string take(Variants& v, const std::string& key) {
  auto it = v.find(key);
  if (it == v.end()) return {};
  std::string value = it->second;
  v.erase(it);
  return value;
}

[[noreturn]] void bad_value(const std::string& id, const std::string& key, const std::string& value,
                            const std::string& allowed) {
  throw fieldguide::Error("problem '" + id + "': variant " + key + "=" + value + " is not valid",
                          "allowed: " + allowed);
}

double number(const std::string& id, const std::string& key, const std::string& value) {
  try {
    std::size_t used = 0;
    const double x = std::stod(value, &used);
    if (used == value.size() && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  bad_value(id, key, value, "a finite number");
}

}  // namespace

fieldguide::Problem make_seed_problem(const std::string& id, const Variants& variants) {
  if (variants.empty()) return make_seed_problem(id);
  Variants v = variants;
  fieldguide::Problem p = [&] {
    if (id == "ackley") {
      AckleyOptions o;
      if (auto d = take(v, "dimension"); !d.empty()) {
        const double x = number(id, "dimension", d);
        if (x < 1 || x != std::floor(x)) bad_value(id, "dimension", d, "a positive integer");
        o.dimension = static_cast<int>(x);
      }
      return make_ackley(o);
    }
    if (id == "b727-climb") {
      B727Options o;
      if (auto l = take(v, "lift"); !l.empty()) {
        if (l == "linear")
          o.lift = LiftLaw::Linear;
        else if (l == "quadratic")
          o.lift = LiftLaw::Quadratic;
        else
          bad_value(id, "lift", l, "linear, quadratic");
      }
      if (auto f = take(v, "lift-form"); !f.empty()) {
        if (f == "kinked")
          o.form = LiftForm::Kinked;
        else if (f == "epigraph")
          o.form = LiftForm::Epigraph;
        else
          bad_value(id, "lift-form", f, "kinked, epigraph");
      }
      if (auto e = take(v, "lift-smoothing"); !e.empty()) {
        o.lift_smoothing = number(id, "lift-smoothing", e);
        if (o.lift_smoothing < 0) bad_value(id, "lift-smoothing", e, "a non-negative number");
      }
      return make_b727_climb(o);
    }
    if (id == "multiburn-transfer") {
      MultiburnOptions o;
      if (auto c = take(v, "exhaust-velocity"); !c.empty()) {
        o.exhaust_velocity = number(id, "exhaust-velocity", c);
        if (!(o.exhaust_velocity > 0)) bad_value(id, "exhaust-velocity", c, "a positive number");
      }
      return make_multiburn_transfer(o);
    }
    if (id == "aotv") {
      AotvOptions o;
      if (auto h = take(v, "heat-rate-limit"); !h.empty()) {
        if (h != "true" && h != "false") bad_value(id, "heat-rate-limit", h, "true, false");
        o.heat_rate_limit = h == "true";
      }
      if (auto e = take(v, "entry"); !e.empty()) {
        if (e == "increment")
          o.entry = EntryMode::Increment;
        else if (e == "absolute")
          o.entry = EntryMode::Absolute;
        else
          bad_value(id, "entry", e, "increment, absolute");
      }
      if (auto q = take(v, "heat-rate-max"); !q.empty()) {
        o.heat_rate_max = number(id, "heat-rate-max", q);
        if (!(o.heat_rate_max > 0)) bad_value(id, "heat-rate-max", q, "a positive heat rate");
      }
      if (auto g = take(v, "exit-gamma-min"); !g.empty()) {
        o.exit_gamma_min = number(id, "exit-gamma-min", g);
        if (std::abs(o.exit_gamma_min) >= 0.5)
          bad_value(id, "exit-gamma-min", g, "an angle in radians, |angle| < 0.5");
      }
      return make_aotv(o);
    }
    return make_seed_problem(id);
  }();
  if (!v.empty())
    throw fieldguide::Error("problem '" + id + "' has no variant '" + v.begin()->first + "'",
                            variants_help());
  return p;
}

Variants parse_variant_text(const std::string& text) {
  std::vector<std::string> list;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    list.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return parse_variant_list(list);
}

Variants parse_variant_list(const std::vector<std::string>& list) {
  Variants v;
  for (const auto& kv : list) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw fieldguide::Error("variant '" + kv + "' is not KEY=VALUE", variants_help());
    v[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return v;
}

namespace {
// Each problem's variant keys, in the order of the dissertation.
const std::vector<std::pair<std::string, std::string>>& variant_keys() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"ackley", "dimension=D"},
      {"b727-climb", "lift=linear|quadratic, lift-smoothing=rad, lift-form=kinked|epigraph"},
      {"multiburn-transfer", "exhaust-velocity=c"},
      {"aotv",
       "heat-rate-limit=true|false, entry=increment|absolute, heat-rate-max=BTU/ft^2/s, "
       "exit-gamma-min=rad"}};
  return keys;
}
}  // namespace

std::string variants_help(const std::string& id) {
  for (const auto& [key_id, keys] : variant_keys())
    if (key_id == id) return keys;
  return {};
}

std::string variants_help() {
  std::string text = "variants:";
  for (const auto& [id, keys] : variant_keys())
    text += (text.back() == ':' ? " " : "; ") + id + " " + keys;
  return text;
}

}  // namespace fieldguide::seed
