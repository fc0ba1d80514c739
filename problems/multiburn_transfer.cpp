// 3.5 Multi-burn circle-to-circle minimum-propellant transfer (Enright &
// Conway), r = 1 → 3, free final time, finite burns separated by coasts.
// Five phases burn/coast/burn/coast/burn; the two-burn structure is the same
// sequence with a zero-length middle burn. Γ = T/m grows while thrusting
// (Γ' = Γ²/c) and stays constant while coasting.
#include <cmath>
#include <numbers>

#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

constexpr double kTargetRadius = 3.0;

struct MultiburnTransfer {
  double c = 1.5;  // exhaust velocity (canonical units)
  static constexpr int kStates = 5;
  static constexpr int kControls = 1;
  static constexpr int kTerminal = 3;

  static bool thrusting(int phase) { return phase % 2 == 0; }

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "multiburn-transfer";
    i.title = "Multi-burn minimum-propellant circle-to-circle transfer, r 1 -> 3 (§3.5)";
    i.source = "dissertation §3.5";
    i.state_names = {"r", "theta", "v_r", "v_t", "Gamma"};
    i.control_names = {"beta"};
    i.terminal_names = {"r - 3", "v_t - sqrt(mu/r)", "v_r"};
    const fieldguide::Interval phase_time{0.0, 25.0};
    const std::vector<fieldguide::Interval> beta{{-pi, pi}};
    i.phases = {{"burn 1", phase_time, beta, {}},
                {"coast 1", phase_time, beta, {}},
                {"burn 2", phase_time, beta, {}},
                {"coast 2", phase_time, beta, {}},
                {"burn 3", phase_time, beta, {}}};
    i.initial_state = {1.0, 0.0, 0.0, 1.0, 0.1};
    i.notes = {
        "[A][V] exhaust velocity printed 0.15; 1.5 reproduces the published solution",
        "search bounds for coefficients, switching times and t_f are not given (chosen here)",
        "published n_b is only known to be >= 0 (3 burns); 0.0 stored"};
    return i;
  }

  template <typename T>
  void dynamics(int phase, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const T &r = x[0], &vr = x[2], &vt = x[3], &G = x[4];
    const T thrust = thrusting(phase) ? G : T(0.0);
    dx[0] = vr;
    dx[1] = vt / r;
    dx[2] = vt * vt / r - 1.0 / (r * r) + thrust * sin(u[0]);
    dx[3] = -vr * vt / r + thrust * cos(u[0]);
    dx[4] = thrusting(phase) ? G * G / c : T(0.0);
  }
  /// ΔV accumulates as ∫Γ dt over the burns.
  template <typename T>
  T lagrange(int phase, const T&, std::span<const T> x, std::span<const T>,
             std::span<const T>) const {
    return thrusting(phase) ? x[4] : T(0.0);
  }
  /// The minimum principle's steering: thrust against the velocity
  /// costates (the primer vector) while burning; a coast has no control to choose.
  template <typename T>
  void optimal_control(int phase, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fieldguide::math;
    u[0] = thrusting(phase) ? atan2(-lam[2], -lam[3]) : T(0.0);
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    using namespace fieldguide::math;
    psi[0] = xf[0] - kTargetRadius;
    psi[1] = xf[3] - sqrt(1.0 / xf[0]);
    psi[2] = xf[2];
  }
};

}  // namespace

fieldguide::MeshStart multiburn_transfer_collocation_start() {
  return {1, 20};
}

fieldguide::SwarmSolveOptions multiburn_transfer_swarm() {
  fieldguide::SwarmSolveOptions o;  // D = 21
  auto& s = o.shooting.parameterization;
  s.control = fieldguide::ControlKind::BurnCoast;
  o.swarm.swarm_size = 300;
  o.swarm.iterations = 100;
  o.swarm.inertia = fieldguide::InertiaKind::Linear;
  o.swarm.w_up = 2.0;
  o.swarm.w_low = 0.1;
  o.shooting.penalty.stages = {10, 20, 100, 300};
  s.coefficients_per_control = 4;
  s.coefficient_bounds = {{-std::numbers::pi / 2, std::numbers::pi / 2}};
  s.degree_gene = {-2.0, 1.0};
  s.knots[1] = {0, 0, 0.25, 0.5, 1, 1};
  s.knots[3] = {0, 0, 0, 0, 1, 1, 1, 1};  // the p = 2 vector is not given (uniform, L = 2)
  s.time_search = {0.0, 25.0};
  return o;
}

fieldguide::ShootingDecision multiburn_transfer_published() {
  // Table 3.7 ordered [α (4 per burn) | n_b, m_11, m_12, m_13 | t1, t2, t3, t4, t_f].
  return {multiburn_transfer_swarm().shooting.parameterization,
          {0.05805, 0.2618, 0.2588,   0.08594,  0.2618,   -0.08727, -0.08042,
           0.2562,  0.2548, -0.06841, -0.02446, -0.05625, 0.0,      -1.598,
           0.7028,  -1.935, 0.9227,   8.000,    9.257,    17.04,    18.37}};
}

fieldguide::Problem make_multiburn_transfer(MultiburnOptions options) {
  if (!(options.exhaust_velocity > 0))
    throw fieldguide::Error("multiburn-transfer: exhaust velocity must be positive");
  return fieldguide::Problem{MultiburnTransfer{options.exhaust_velocity}};
}

std::vector<fieldguide::PublishedFigure> multiburn_transfer_figures() {
  return {{"J_pso", 0.3999, "Table 3.8"},
          {"tf_pso", 18.37, "Table 3.8"},
          {"J_snopt", 0.3955, "Table 3.8"},
          {"tf_snopt", 19.45, "Table 3.8"},
          {"J_hohmann", 0.3938, "§3.5"},
          {"J_2burn_sqp", 0.3995, "§3.5"},
          {"J_published_simulated", 0.39982, "problems.md §3.5 [V]"}};
}

}  // namespace fieldguide::seed
