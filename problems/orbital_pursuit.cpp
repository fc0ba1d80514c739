// 5.6 Orbital pursuit-evasion game (Horie & Conway): two constant-thrust
// spacecraft in coplanar orbits; P (lower orbit, A_P = 0.05) minimizes the
// capture time, E (A_E = 0.0025) maximizes it. Capture: equal radius and angle.
#include <cmath>
#include <numbers>

#include "fieldguide/core/io.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

constexpr double kPursuerThrust = 0.05;
constexpr double kEvaderThrust = 0.0025;
constexpr double kEvaderRadius = 1.08;

struct OrbitalPursuit {
  static constexpr int kStates = 8;
  static constexpr int kControls = 2;
  static constexpr int kTerminal = 2;

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "orbital-pursuit";
    i.title = "Orbital pursuit-evasion game between two thrusting spacecraft (§5.6)";
    i.source = "dissertation §5.6";
    i.state_names = {"r_P", "u_P", "v_P", "theta_P", "r_E", "u_E", "v_E", "theta_E"};
    i.control_names = {"alpha_P", "alpha_E"};
    i.terminal_names = {"r_P - r_E", "theta_P - theta_E"};
    i.phases = {{"engagement", {0.0, 20.0}, {{-pi, pi}, {-pi, pi}}, {}}};
    i.initial_state = initial_state_from(std::vector<double>{1.0, dms(20)});
    i.control_player = {0, 1};
    i.state_player = {0, 0, 0, 0, 1, 1, 1, 1};
    i.field.box = {{1.0, 1.02}, {dms(15), dms(25)}};
    i.field.box_names = {"r_P0", "theta_E0"};
    i.notes = {"[R] box r_P0 in [1, 1.02], theta_E0 in [15, 25] deg, r_E0 = 1.08"};
    return i;
  }

  /// Circular orbits at the sampled pursuer radius and evader angle.
  std::vector<double> initial_state_from(std::span<const double> sample) const {
    const double rp = sample[0];
    return {
        rp,       0.0, std::sqrt(1.0 / rp), 0.0, kEvaderRadius, 0.0, std::sqrt(1.0 / kEvaderRadius),
        sample[1]};
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const double thrust[2] = {kPursuerThrust, kEvaderThrust};
    for (int k = 0; k < 2; ++k) {
      const T &r = x[4 * k], &ur = x[4 * k + 1], &v = x[4 * k + 2];
      dx[4 * k] = ur;
      dx[4 * k + 1] = v * v / r - 1.0 / (r * r) + thrust[k] * sin(u[k]);
      dx[4 * k + 2] = -ur * v / r + thrust[k] * cos(u[k]);
      dx[4 * k + 3] = v / r;
    }
  }
  /// Saddle point of H = λᵀf: P steers against its (λ_u, λ_v) to minimize H,
  /// E along its own to maximize it (Eqs. 5.71–5.72 with the costate sign of
  /// H = L + λᵀf, i.e. the source's costates negated).
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fieldguide::math;
    u[0] = atan2(-lam[1], -lam[2]);
    u[1] = atan2(lam[5], lam[6]);
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - xf[4];
    psi[1] = xf[3] - xf[7];
  }
};

}  // namespace

fieldguide::FieldRecipe orbital_pursuit_field() {
  // §5.6: 21 extremals of 61 sites by indirect shooting.
  fieldguide::FieldRecipe r;
  r.extremals = 21;
  r.sites_per_extremal = 61;
  r.method = fieldguide::ExtremalMethod::Indirect;
  // Transversality (5.68)–(5.70) in shape: λ_u = λ_v = 0, λ_rE = −λ_rP,
  // λ_ϑE = −λ_ϑP; shooting converges from t_f anywhere in [2, 4].
  r.shooting_guess =
      fieldguide::IndirectGuess{{1.0, 0, 0, 1.0, -1.0, 0, 0, -1.0}, {1.0, 1.0}, 3.0, std::nullopt};
  return r;
}

fieldguide::LawRecipe orbital_pursuit_law() {
  // Table 5.12.
  fieldguide::LawRecipe r;
  r.inputs = {"r_P", "u_P", "v_P", "theta_P", "r_E", "u_E", "v_E", "theta_E"};
  r.responses = {"alpha_P", "alpha_E", "t_go"};
  r.correlation = fieldguide::Correlation::Spline;
  r.regression = 1;
  r.published_theta = {0.1035, 0.0568, 0.0312, 2, 1.6673, 0.0052, 0.0031, 1.9445};
  return r;
}

fieldguide::Problem make_orbital_pursuit_semi_direct(const fieldguide::SemiDirectOptions& options) {
  return fieldguide::semi_direct_form(OrbitalPursuit{}, options);
}

fieldguide::Problem make_orbital_pursuit() {
  return fieldguide::Problem{OrbitalPursuit{}};
}

std::vector<fieldguide::PublishedFigure> orbital_pursuit_figures() {
  return {
      {"p", 1281, "Table 5.12"}, {"M_kB", 30.86, "Table 5.12"}, {"t_pred_ms", 7.86, "Table 5.12"}};
}

std::vector<fieldguide::PublishedFlight> orbital_pursuit_flights() {
  // Table 5.11: the pursuer's radius and the evader's angle (deg) vary.
  const fieldguide::Problem p = make_orbital_pursuit();
  auto start = [&p](double rp, double theta_e, std::vector<double> psi, double gap) {
    return fieldguide::published_flight(
        "Table 5.11",
        // append, not +: GCC 12 warns falsely (-Wrestrict) on "..." + std::string.
        std::string("{")
            .append(fieldguide::shortest_text(rp))
            .append(", 0, 1.08, ")
            .append(fieldguide::shortest_text(theta_e))
            .append(" deg}"),
        p.initial_state_from(std::vector<double>{rp, theta_e * std::numbers::pi / 180.0}),
        std::move(psi), gap);
  };
  return {start(1.0125, 21.79, {5.70e-5, 5.09e-5}, 4.91e-4),
          start(1.0024, 24.39, {7.02e-4, 4.28e-4}, 4.9e-3),
          start(1.011, 17.3, {4.86e-5, 3.05e-5}, 3.77e-4),
          start(1.0069, 21.6, {3.70e-4, 3.40e-5}, 1.80e-3)};
}

}  // namespace fieldguide::seed
