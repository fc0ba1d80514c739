// 5.3 Minimum-time orbit-transfer guidance (Bryson & Ho): planar transfer
// between circular orbits with constant thrust and mass flow (m0 = 1),
// r_f = 1.5237 (Earth → Mars radius ratio). Non-autonomous: the mass depends on t.
#include <cmath>
#include <numbers>

#include "fieldguide/core/io.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

constexpr double kThrust = 0.1405;
constexpr double kMassFlow = 0.07487;
constexpr double kInitialMass = 1.0;  // [R] Bryson & Ho's normalization
constexpr double kTargetRadius = 1.5237;

struct OrbitTransfer {
  static constexpr int kStates = 3;
  static constexpr int kControls = 1;
  static constexpr int kTerminal = 3;

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "orbit-transfer";
    i.title = "Minimum-time low-thrust orbit transfer r 1 -> 1.5237, time-varying mass (§5.3)";
    i.source = "dissertation §5.3";
    i.state_names = {"r", "u", "v"};
    i.control_names = {"alpha"};
    i.terminal_names = {"r - r_f", "u", "v - sqrt(mu/r)"};
    // The radial speed climbs from 0 and returns to 0 at t_f, falling: a
    // transversal crossing (r only touches r_f, it does not cross it).
    i.terminal_event = {1, -1};
    // The thrust turns from outward (≈ 25°) through inward to ≈ 310°: bounds
    // [0, 2π] keep that one smooth arc (with ±π it would jump by 2π, which
    // neither a collocation polynomial nor a kriging model can follow).
    i.phases = {{"transfer", {0.0, 10.0}, {{0.0, 2 * pi}}, {}}};
    i.initial_state = {1.0, 0.0, 1.0};
    i.autonomous = false;
    i.field.box = {{1.0, 1.1}};
    i.field.box_names = {"r0"};
    i.notes = {"[R] m0 = 1 (not stated)", "[A] order of the theta components not stated"};
    return i;
  }

  /// Circular start at the sampled radius: u0 = 0, v0 = √(μ/r0).
  std::vector<double> initial_state_from(std::span<const double> sample) const {
    return {sample[0], 0.0, std::sqrt(1.0 / sample[0])};
  }

  template <typename T>
  void dynamics(int, const T& t, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const T &r = x[0], &ur = x[1], &v = x[2];
    const T accel = kThrust / (kInitialMass - kMassFlow * t);
    dx[0] = ur;
    dx[1] = v * v / r - 1.0 / (r * r) + accel * sin(u[0]);
    dx[2] = -ur * v / r + accel * cos(u[0]);
  }
  /// Thrust opposite to (λ_u, λ_v): Eqs. (5.15)–(5.17), as an angle in [0, 2π).
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fieldguide::math;
    u[0] = atan2(-lam[1], -lam[2]);
    if (fieldguide::value_of(u[0]) < 0.0) u[0] += 2 * std::numbers::pi;
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    using namespace fieldguide::math;
    psi[0] = xf[0] - kTargetRadius;
    psi[1] = xf[1];
    psi[2] = xf[2] - sqrt(1.0 / xf[0]);
  }
};

}  // namespace

// The thrust turns fast mid-transfer: 4 segments × 20 nodes agree with
// indirect shooting on t_f to 1e-9, one 60-node polynomial only to 1e-5.
fieldguide::MeshStart orbit_transfer_collocation_start() {
  return {4, 20};
}

fieldguide::FieldRecipe orbit_transfer_field() {
  // §5.3: 21 extremals of 52 sites by indirect shooting.
  fieldguide::FieldRecipe r;
  r.extremals = 21;
  r.sites_per_extremal = 52;
  r.method = fieldguide::ExtremalMethod::Indirect;
  // The thrust swings by 2.9 rad in 15 % of the flight: 52 sites evenly in
  // time leave it so coarse that an extremal's own sites, flown open loop,
  // miss r_f by 1.3e-3 (and every law by as much). Evenly along the (t, α)
  // curve [A]: 300 random flights all within 7.5e-5 (time: 187 of 300
  // within 1e-3).
  r.sites = fieldguide::SiteSpacing::ControlArcLength;
  // Extremals from 20 % past the box [A]: of 300 random flights in the box
  // the worst misses by 7.5e-5, against 1.2e-4 from the box alone.
  r.margin = 0.2;
  return r;
}

fieldguide::LawRecipe orbit_transfer_law() {
  // Table 5.5.
  fieldguide::LawRecipe r;
  r.inputs = {"r", "u", "v", "t"};
  r.responses = {"alpha", "t_go"};
  r.correlation = fieldguide::Correlation::Linear;
  r.regression = 2;
  r.published_theta = {0.0168, 1.2986, 3.0844e-4, 2.394};
  return r;
}

fieldguide::Problem make_orbit_transfer() {
  return fieldguide::Problem{OrbitTransfer{}};
}

std::vector<fieldguide::PublishedFigure> orbit_transfer_figures() {
  return {
      {"p", 1092, "Table 5.5"}, {"M_kB", 17.71, "Table 5.5"}, {"t_pred_ms", 2.836, "Table 5.5"}};
}

std::vector<fieldguide::PublishedFlight> orbit_transfer_flights() {
  // Table 5.4: starts on circular orbits of radius r0.
  auto start = [](double r0, std::vector<double> psi, double gap) {
    return fieldguide::published_flight("Table 5.4",
                                        std::string("r0 = ") + fieldguide::shortest_text(r0),
                                        {r0, 0.0, std::sqrt(1.0 / r0)}, std::move(psi), gap);
  };
  return {start(1.0815, {2.05e-4, 4.94e-4, 4.92e-4}, 6.16e-7),
          start(1.0599, {6.10e-4, 1.05e-4, 4.81e-4}, 4.02e-7),
          start(1.0423, {3.98e-4, 3.21e-5, 4.52e-4}, 6.48e-7),
          start(1.0278, {3.33e-4, 5.09e-5, 4.04e-4}, 2.32e-7)};
}

}  // namespace fieldguide::seed
