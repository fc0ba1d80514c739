// 6 Aero-assisted orbital transfer vehicle (AOTV): the unpowered aeroglide of
// a LEO-to-LEO plane change, steered by lift coefficient and bank angle,
// maximizing the exit speed under a stagnation-point heat-rate limit.
// Non-dimensional form of problems.md §6: l̄ = h0 = 111.3 km, t̄ = 14.1832 s.
#include <cmath>
#include <numbers>
#include <string>

#include "fieldguide/core/io.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

using fieldguide::shortest_text;

constexpr double kPi = std::numbers::pi;
// Table 6.1 (SI units).
constexpr double kEarthRadius = 6378.4e3;
constexpr double kMu = 3.986e14;
constexpr double kArea = 11.69;
constexpr double kCd0 = 0.032;
constexpr double kInducedDrag = 1.4;
constexpr double kRho0 = 1.225;
constexpr double kScaleHeight = 7357.5;
constexpr double kMass = 4837.9;
// Table 6.2.
constexpr double kClMax = 0.4;
constexpr double kEntryAltitude = 111.3e3;
constexpr double kCircularAltitude = 185.2e3;  // 100 nm
constexpr double kEntrySpeed = 7847.291;
constexpr double kEntryGamma = -0.55 * kPi / 180.0;
constexpr double kFinalInclination = 5.0 * kPi / 180.0;
constexpr double kHeatRateLimit = 280.0;     // BTU/ft²/s
constexpr double kNominalDeorbit = 38.4256;  // ΔV1, m/s
// Scales (6.16)–(6.17).
constexpr double kLength = kEntryAltitude;
constexpr double kTime = 14.1832;
constexpr double kSpeed = kLength / kTime;
const double kR = kEarthRadius / kLength;
const double kMuS = kMu * kTime * kTime / (kLength * kLength * kLength);
const double kAero = kRho0 * kArea * kLength / (2.0 * kMass);
const double kHs = kLength / kScaleHeight;
const double kHeatSpeed = kSpeed * std::sqrt(kEarthRadius / kMu);

struct Aotv {
  AotvOptions options;
  static constexpr int kStates = 6;
  static constexpr int kControls = 2;
  static constexpr int kTerminal = 2;
  int num_path() const { return options.heat_rate_limit ? 1 : 0; }
  bool has_exit_floor() const { return !std::isnan(options.exit_gamma_min); }
  int num_terminal_inequality() const { return has_exit_floor() ? 1 : 0; }

  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "aotv";
    i.title = "AOTV aeroglide plane change under a heat-rate limit (chapter 6)";
    i.source = "dissertation chapter 6";
    i.state_names = {"h", "phi", "v", "gamma", "psi", "theta"};
    i.control_names = {"c_l", "sigma"};
    i.terminal_names = {"h - h0", "cos(phi)cos(psi) - cos(i_f)"};
    if (options.heat_rate_limit) i.path_names = {"Qdot - Qdot_max"};
    if (has_exit_floor()) i.terminal_inequality_names = {"gamma_min - gamma"};
    i.phases = {{"aeroglide", {0.0, 150.0}, {{0.0, kClMax}, {0.0, 2.0 * kPi}}, {}}};
    i.initial_state = {1.0, 0.0, kEntrySpeed / kSpeed, kEntryGamma, 0.0, 0.0};
    i.field.box = {{0.9 * kNominalDeorbit, 1.1 * kNominalDeorbit}, {0.0, kPi / 180.0}};
    i.field.box_names = {"delta_v1 (m/s)", "psi0 (rad)"};
    // The vehicle has left the atmosphere when it climbs back through h0
    // (Ψ1 = h − h0): `guide --end manifold` ends flights there.
    i.terminal_event = {0, +1};
    // With an exit floor every extremal climbs through h0, and so should a
    // flight: it ends there (the free problem's grazing exit makes t_go and
    // the crossing both uncertain).
    i.terminal_event.ends_flight = has_exit_floor();
    i.notes = {"[A] swarm knot vector, penalty stages, inertia and bounds not given",
               "[A] D = 15 leaves no room for degree genes: cubic splines fixed",
               "[A] Table 6.2 entry and nominal delta-V1 differ slightly from (6.18)-(6.19)",
               "collocation node count not given: 40 (20 misses the heat-rate peak between "
               "nodes)"};
    if (!options.heat_rate_limit) i.notes.push_back("heat-rate limit removed (§6a)");
    i.variant = variant_text();
    if (options.heat_rate_limit && options.heat_rate_max != kHeatRateLimit)
      i.notes.push_back("[A] heat-rate limit " + shortest_text(options.heat_rate_max) +
                        " BTU/ft^2/s instead of Table 6.2's 280: a design margin");
    if (has_exit_floor())
      i.notes.push_back("[A] exit flight-path angle at least " +
                        shortest_text(options.exit_gamma_min) + " rad (not the seed's problem)");
    i.reported_objective_scale = -1.0;  // the seed reports v_s(τ_f) = −J
    return i;
  }

  /// The options that differ from the seed's problem, as make_seed_problem reads them.
  std::string variant_text() const {
    std::string v;
    auto add = [&v](const std::string &kv) { v += (v.empty() ? "" : ",") + kv; };
    if (!options.heat_rate_limit) add("heat-rate-limit=false");
    if (options.entry == EntryMode::Absolute) add("entry=absolute");
    if (options.heat_rate_max != kHeatRateLimit)
      add("heat-rate-max=" + shortest_text(options.heat_rate_max));
    if (has_exit_floor()) add("exit-gamma-min=" + shortest_text(options.exit_gamma_min));
    return v;
  }

  /// Entry state for a sampled (ΔV1, ψ0), per the chosen EntryMode.
  std::vector<double> initial_state_from(std::span<const double> sample) const {
    const EntryState e = aotv_entry_from_deorbit(sample[0]);
    double v = e.speed, g = e.gamma;
    if (options.entry == EntryMode::Increment) {
      const EntryState nom = aotv_entry_from_deorbit(kNominalDeorbit);
      v = kEntrySpeed + (e.speed - nom.speed);
      g = kEntryGamma + (e.gamma - nom.gamma);
    }
    return {1.0, 0.0, v / kSpeed, g, sample[1], 0.0};
  }

  template <typename T>
  void dynamics(int, const T &, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const T &h = x[0], &phi = x[1], &v = x[2], &gam = x[3], &psi = x[4];
    const T &cl = u[0], &sigma = u[1];
    const T rho = exp(-h * kHs);
    const T r = kR + h;
    const T lift = kAero * rho * cl * v * v;
    const T drag = kAero * rho * (kCd0 + kInducedDrag * cl * cl) * v * v;
    const T cg = cos(gam);
    dx[0] = v * sin(gam);
    dx[1] = v * cg * sin(psi) / r;
    dx[2] = -drag - kMuS * sin(gam) / (r * r);
    dx[3] = lift * cos(sigma) / v + (v / r - kMuS / (v * r * r)) * cg;
    dx[4] = lift * sin(sigma) / (v * cg) - v * cg * cos(psi) * tan(phi) / r;
    dx[5] = v * cg * cos(psi) / (r * cos(phi));
  }
  template <typename T>
  T mayer(const T &, std::span<const T> xf, std::span<const T>) const {
    return -xf[2];
  }
  template <typename T>
  void terminal(const T &, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    using namespace fieldguide::math;
    psi[0] = xf[0] - 1.0;
    psi[1] = cos(xf[1]) * cos(xf[4]) - std::cos(kFinalInclination);
  }
  template <typename T>
  void terminal_inequality(const T &, std::span<const T> xf, std::span<const T>,
                           std::span<T> g) const {
    if (has_exit_floor()) g[0] = options.exit_gamma_min - xf[3];
  }
  /// Stagnation-point heat rate Q̇ = 17600 √(ρ/ρ0) (v/√(μ/R⊕))^3.15 in BTU/ft²/s.
  template <typename T>
  void path(int, const T &, std::span<const T> x, std::span<const T>, std::span<const T>,
            std::span<T> c) const {
    using namespace fieldguide::math;
    if (!options.heat_rate_limit) return;
    c[0] = 17600.0 * exp(-0.5 * kHs * x[0]) * pow(kHeatSpeed * x[2], 3.15) - options.heat_rate_max;
  }
};

}  // namespace

// The node count is not printed; 20 misses the heat-rate peak between nodes.
fieldguide::MeshStart aotv_collocation_start() {
  return {1, 40};
}

EntryState aotv_entry_from_deorbit(double delta_v1) {
  const double rc = kEarthRadius + kCircularAltitude;
  const double r0 = kEarthRadius + kEntryAltitude;
  const double vc = std::sqrt(kMu / rc);
  const double va = vc - delta_v1;  // speed after the de-orbit impulse at apogee
  const double v0 = std::sqrt(va * va - 2.0 * kMu / rc + 2.0 * kMu / r0);
  const double cos_g = std::min(1.0, rc * va / (r0 * v0));
  return {v0, -std::acos(cos_g)};
}

fieldguide::FieldRecipe aotv_field() {
  // Table 6.5: p = 1456 = 26 extremals × 56 sites.
  fieldguide::FieldRecipe r;
  r.extremals = 26;
  r.sites_per_extremal = 56;
  r.method = fieldguide::ExtremalMethod::Collocation;
  // Collocation alone fails on the nominal from a naive start (chapter 6):
  // the dissertation's swarm answer flown through the dynamics starts it.
  r.nominal_fallback = aotv_published();
  return r;
}

fieldguide::LawRecipe aotv_law() {
  // Table 6.5.
  fieldguide::LawRecipe r;
  r.inputs = {"h", "phi", "v", "gamma", "psi"};
  r.responses = {"c_l", "sigma", "t_go"};
  r.correlation = fieldguide::Correlation::Exponential;
  r.regression = 1;
  r.published_theta = {0.5124, 3.31e-2, 1.43e-2, 2, 1.8858};
  // A 3 % jump would be 240 m/s of speed and 3 km of altitude: the seed flies
  // the AOTV law without disturbances, and so does the model choice.
  r.validation_jump = 0.0;
  return r;
}

fieldguide::SwarmSolveOptions aotv_swarm() {
  fieldguide::SwarmSolveOptions o;  // D = 15
  auto &s = o.shooting.parameterization;
  s.control = fieldguide::ControlKind::BSpline;
  o.swarm.swarm_size = 300;
  o.swarm.iterations = 100;
  s.coefficients_per_control = 7;
  s.coefficient_bounds = {{0.0, kClMax}, {0.0, 2.0 * kPi}};
  s.fixed_degree = 3;  // cubic for both controls, no degree genes (D = 15)
  s.time_search = {50.0, 120.0};
  // Ψ2 = cos φ cos ψ − cos i_f is small in these units: missing the whole 5°
  // plane change leaves only 0.0038.
  o.feasibility_tolerance = 1e-4;
  return o;
}

fieldguide::ShootingDecision aotv_published() {
  // Table 6.3 (c_l α1..α7, σ α1..α7) and τ_f; knot vector not given [A].
  return {aotv_swarm().shooting.parameterization,
          {0.12766, 0.126922, 0.164337, 0.0608648, 0.289999, 0.324826, 0.132565, 2.17851, 2.24912,
           2.28148, 1.66691, 0.192458, 0.40649, 1.66062, 78.7483}};
}

fieldguide::Problem make_aotv(AotvOptions options) {
  return fieldguide::Problem{Aotv{options}};
}

std::vector<fieldguide::PublishedFigure> aotv_figures() {
  return {{"tauf_pso", 78.7483, "Table 6.4"},
          {"tauf_gpm", 78.5611, "Table 6.4"},
          {"vf_pso", 0.94999, "Table 6.4"},
          {"vf_gpm", 0.950618, "Table 6.4"},
          {"psi1_pso", 0.0547962, "Table 6.4"},
          {"psi2_pso", 0.0004767, "Table 6.4"},
          {"Qdot_max", kHeatRateLimit, "Table 6.2"},
          {"p", 1456, "Table 6.5"},
          {"M_kB", 35.09, "Table 6.5"},
          {"t_pred_ms", 4.35, "Table 6.5"}};
}

std::vector<fieldguide::PublishedFlight> aotv_flights() {
  // Table 6.6 (feedback) and 6.7 (the nominal program flown): the entry
  // altitude off nominal by a percentage, and the heading psi0 in degrees.
  // The table prints Psi_1 in metres (here in units of l = 111.3 km) and the
  // cost gap in % of the nominal cost (here in v_s: J_nom = 0.9494).
  constexpr double l = 111.3e3, j_percent = 0.9494e-2;
  const fieldguide::Problem p = make_aotv();
  auto start = [&](const char *label, double pct, double psi0_deg, double psi1_m, double psi2,
                   double gap_percent, double peak, double program_psi1_m, double program_psi2,
                   double program_peak) {
    fieldguide::PublishedFlight f =
        fieldguide::published_flight("Table 6.6", label,
                                     p.initial_state_from(std::vector<double>{
                                         38.4256 * (1 + pct / 100), psi0_deg * kPi / 180.0}),
                                     {psi1_m / l, psi2}, gap_percent * j_percent);
    f.path_peak = peak;
    f.program_miss = {program_psi1_m / l, program_psi2};
    f.program_peak = program_peak;
    return f;
  };
  return {start("{+6.9 %, 0.3258 deg}", 6.9, 0.3258, 34.09, 1.49e-4, 0.130, 291.95, 7381.3, 0.0203,
                509.56),
          start("{-3.7 %, 0.7548 deg}", -3.7, 0.7548, 75.52, 1.21e-4, 0.095, 289.60, 6325.1, 0.0017,
                213.08),
          start("{+2.32 %, 0.5830 deg}", 2.32, 0.5830, 69.10, 1.30e-4, 0.099, 290.50, 1706.6,
                0.0034, 347.63),
          start("{-2.56 %, 0.6260 deg}", -2.56, 0.6260, 36.94, 1.13e-4, 0.073, 290.80, 4521.5,
                0.0014, 231.57)};
}

}  // namespace fieldguide::seed
