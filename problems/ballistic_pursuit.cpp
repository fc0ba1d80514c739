// 5.5 Ballistic pursuit-evasion game (Horie & Conway): two point masses in
// uniform gravity, each steering its flight-path angle, speeds from energy
// conservation. P minimizes the capture time, E maximizes it.
#include <cmath>
#include <numbers>

#include "fieldguide/core/io.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

constexpr double kGravity = 1.0;
constexpr double kPursuerSpeed = 2.0;  // launch speeds; v_P > v_E ensures capture
constexpr double kEvaderSpeed = 1.0;

struct BallisticPursuit {
  static constexpr int kStates = 4;
  static constexpr int kControls = 2;
  static constexpr int kTerminal = 2;

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "ballistic-pursuit";
    i.title = "Ballistic pursuit-evasion game in uniform gravity (§5.5)";
    i.source = "dissertation §5.5";
    i.state_names = {"x_P", "y_P", "x_E", "y_E"};
    i.control_names = {"w_P", "w_E"};
    i.terminal_names = {"x_P - x_E", "y_P - y_E"};
    i.phases = {{"engagement", {0.0, 10.0}, {{-pi, pi}, {-pi, pi}}, {}}};
    i.initial_state = {0.0, 0.0, 1.0, 0.0};
    i.control_player = {0, 1};
    i.state_player = {0, 0, 1, 1};
    i.field.box = {{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.5}, {-0.5, 0.0}};
    i.field.box_names = {"x_P", "y_P", "x_E", "y_E"};
    // P closes on E from behind: capture is where x_P − x_E rises through zero
    // (`guide --end manifold` ends flights there; y_P − y_E is then the miss).
    i.terminal_event = {0, +1};
    i.notes = {"[A] box read as x_E(0) in [1, 1.5], y_E(0) in [-0.5, 0]",
               "[A] 26 extremals x 27 sites for the seed's p = 702 (count not stated)"};
    return i;
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const T sp = sqrt(kPursuerSpeed * kPursuerSpeed - 2.0 * kGravity * x[1]);
    const T se = sqrt(kEvaderSpeed * kEvaderSpeed - 2.0 * kGravity * x[3]);
    dx[0] = sp * cos(u[0]);
    dx[1] = sp * sin(u[0]);
    dx[2] = se * cos(u[1]);
    dx[3] = se * sin(u[1]);
  }
  /// Saddle point of H = λᵀf: P heads against (λ_xP, λ_yP), E along (λ_xE, λ_yE).
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fieldguide::math;
    u[0] = atan2(-lam[1], -lam[0]);
    u[1] = atan2(lam[3], lam[2]);
  }
  /// The game's value: capture time (P minimizes).
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - xf[2];
    psi[1] = xf[1] - xf[3];
  }
};

/// The semi-direct (semi-DCNLP) form of the same game, Eqs. (5.47)–(5.52):
/// the pursuer's optimal response is built in through its necessary
/// conditions (its control w_P = atan μ from the costate ratio μ = λ_yP/λ_xP,
/// which becomes a state), and the NLP maximizes t_f over the evader's
/// control only. μ(0) is free: it is the static parameter μ0 and the state
/// carries s = μ − μ0, so that every state starts at a fixed value.
struct BallisticPursuitSemiDirect {
  static constexpr int kStates = 5;  // x_P, y_P, s, x_E, y_E
  static constexpr int kControls = 1;
  static constexpr int kParameters = 1;
  static constexpr int kTerminal = 2;

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "ballistic-pursuit-semidirect";
    i.title = "Ballistic pursuit-evasion game, semi-direct form: max t_f over w_E (§5.5)";
    i.source = "dissertation §5.5, Eqs. (5.47)-(5.52)";
    i.state_names = {"x_P", "y_P", "mu_minus_mu0", "x_E", "y_E"};
    i.control_names = {"w_E"};
    i.parameter_names = {"mu0"};
    i.terminal_names = {"x_P - x_E", "y_P - y_E"};
    i.phases = {{"engagement", {0.05, 10.0}, {{-pi, pi}}, {}}};
    i.initial_state = {0.0, 0.0, 0.0, 1.0, 0.0};
    i.parameter_bounds = {{-10.0, 10.0}};
    i.reported_objective_scale = -1.0;  // the value is t_f = −J
    i.notes = {"[R] pursuer's x-costate normalized to 1 (source's sign convention)"};
    return i;
  }

  /// w_P = atan(μ) with μ = s + μ0.
  template <typename T>
  static T pursuer_angle(std::span<const T> x, std::span<const T> p) {
    using namespace fieldguide::math;
    return atan(x[2] + p[0]);
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T> p,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const T sp = sqrt(kPursuerSpeed * kPursuerSpeed - 2.0 * kGravity * x[1]);
    const T se = sqrt(kEvaderSpeed * kEvaderSpeed - 2.0 * kGravity * x[4]);
    const T mu = x[2] + p[0];
    const T wp = atan(mu);
    dx[0] = sp * cos(wp);
    dx[1] = sp * sin(wp);
    dx[2] = kGravity / sp * (cos(wp) + mu * sin(wp));
    dx[3] = se * cos(u[0]);
    dx[4] = se * sin(u[0]);
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return -tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - xf[3];
    psi[1] = xf[1] - xf[4];
  }
};

}  // namespace

fieldguide::MeshStart ballistic_pursuit_collocation_start() {
  return {1, 30};
}

fieldguide::FieldRecipe ballistic_pursuit_field() {
  // The seed's semi-direct extremals, solved by indirect shooting (the same
  // saddle point). [A] the count is not stated; p = 702 = 26 extremals × 27
  // sites.
  fieldguide::FieldRecipe r;
  r.extremals = 26;
  r.sites_per_extremal = 27;
  r.method = fieldguide::ExtremalMethod::Indirect;
  // P heads along +x (λ_xP < 0), E away from P (λ_xE > 0), t_f ≈ 1.
  r.shooting_guess =
      fieldguide::IndirectGuess{{-1.0, 0.0, 1.0, 0.0}, {-1.0, 0.0}, 1.0, std::nullopt};
  return r;
}

fieldguide::LawRecipe ballistic_pursuit_law() {
  // Table 5.10.
  fieldguide::LawRecipe r;
  r.inputs = {"x_P", "y_P", "x_E", "y_E"};
  r.responses = {"w_P", "w_E", "t_go"};
  r.correlation = fieldguide::Correlation::Spline;
  r.regression = 0;
  r.published_theta = {0.0159, 0.0534, 0.0178, 0.0534};
  return r;
}

fieldguide::Problem make_ballistic_pursuit_semi_direct(
    const fieldguide::SemiDirectOptions& options) {
  return fieldguide::semi_direct_form(BallisticPursuit{}, options);
}

fieldguide::Problem make_ballistic_pursuit() {
  return fieldguide::Problem{BallisticPursuit{}};
}

fieldguide::Problem make_ballistic_pursuit_semidirect() {
  return fieldguide::Problem{BallisticPursuitSemiDirect{}};
}

std::vector<fieldguide::PublishedFigure> ballistic_pursuit_figures() {
  return {
      {"p", 702, "Table 5.10"}, {"M_kB", 16.78, "Table 5.10"}, {"t_pred_ms", 3.695, "Table 5.10"}};
}

std::vector<fieldguide::PublishedFlight> ballistic_pursuit_flights() {
  // Table 5.9: the evader's start (the pursuer at the origin).
  auto start = [](double xe, double ye, std::vector<double> psi, double gap) {
    return fieldguide::published_flight("Table 5.9",
                                        std::string("E at {") + fieldguide::shortest_text(xe) +
                                            ", " + fieldguide::shortest_text(ye) + "}",
                                        {0, 0, xe, ye}, std::move(psi), gap);
  };
  std::vector<fieldguide::PublishedFlight> f = {
      start(1.3541, -0.0377, {3.07e-5, 2.52e-4}, 6.9e-5),
      start(1.1758, -0.3466, {3.30e-5, 1.84e-4}, 2.96e-6),
      start(1.1082, -0.2393, {3.07e-5, 2.17e-4}, 8.51e-6),
      start(1.4445, -0.2501, {8.35e-5, 1.53e-4}, 1.44e-4)};
  // Table 5.9's disturbance tests: +2 % in every position component at 0.3,
  // 0.5 and 0.7 t_f. Their start and sign are not printed [A]: the nominal
  // start and a positive jump.
  const std::vector<double> x0 = make_ballistic_pursuit().info().initial_state;
  const double at[3] = {0.3, 0.5, 0.7};
  const std::vector<double> psi[3] = {{3.0e-4, 1.9e-3}, {1.10e-4, 4.32e-4}, {2.0e-4, 1.8e-3}};
  for (int i = 0; i < 3; ++i) {
    fieldguide::PublishedFlight d = fieldguide::published_flight(
        "Table 5.9",
        std::string("+2 % in every position component at ") + fieldguide::shortest_text(at[i]) +
            " t_f, nominal start [A]",
        x0, psi[i], NAN);
    d.disturbances = {{at[i], {0.02, 0.02, 0.02, 0.02}}};
    f.push_back(d);
  }
  return f;
}

}  // namespace fieldguide::seed
