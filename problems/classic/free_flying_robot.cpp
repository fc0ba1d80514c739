// Free-flying robot (Sakawa 1999; Betts 2010, §6.13): a planar space robot
// with two thrusters of unit-bounded magnitude, each split into a forward and
// a reverse part (u1 − u2, u3 − u4 ≥ −1), moves from (−10, −10) pointing
// up to rest at the origin in t_f = 12 with least fuel ∫Σu. Writing each
// |thrust| as u⁺ + u⁻ with u± ≥ 0 and u⁺ + u⁻ ≤ 1 makes the cost smooth and
// the thrust limit a pair of mixed path constraints. The optimal thrusts
// are bang-off-bang.
#include <numbers>

#include "fieldguide/problems/classic_problems.hpp"

namespace fieldguide::classic {
namespace {

constexpr double kAlpha = 0.2, kBeta = 0.2;  // thruster lever arms / inertia
constexpr double kFinalTime = 12.0;

struct FreeFlyingRobot {
  static constexpr int kStates = 6;
  static constexpr int kControls = 4;
  static constexpr int kTerminal = 6;
  static constexpr int kPath = 2;

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "free-flying-robot";
    i.title = "Free-flying robot, minimum fuel in 12 s: bang-off-bang thrusters";
    i.source =
        "Sakawa, Optim. Control Appl. Meth. 20 (1999) 235-248; Betts, Practical "
        "Methods for Optimal Control (2nd ed., 2010) sec. 6.13";
    i.state_names = {"x", "y", "theta", "vx", "vy", "omega"};
    i.control_names = {"u1", "u2", "u3", "u4"};
    i.terminal_names = {"x", "y", "theta", "vx", "vy", "omega"};
    i.path_names = {"u1 + u2 - 1", "u3 + u4 - 1"};
    const fieldguide::Interval thrust{0.0, 1.0};
    i.phases = {{"manoeuvre",
                 fieldguide::Interval::fixed(kFinalTime),
                 {thrust, thrust, thrust, thrust},
                 {{-10.0, 10.0}, {-10.0, 10.0}, {-pi, pi}, {-3.0, 3.0}, {-3.0, 3.0}, {-2.0, 2.0}}}};
    i.initial_state = {-10.0, -10.0, pi / 2, 0.0, 0.0, 0.0};
    i.notes = {
        "Two local optima: Betts' 7.910 (theta turning monotonically to 0) and a lower "
        "7.6886 (theta past 0 to -0.69, y overshooting to 0.13), both re-flown within "
        "the target; collocation from a straight line reaches the first, from x0 held "
        "the second (docs/benchmarks.md)"};
    return i;
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    const T thrust1 = u[0] - u[1], thrust2 = u[2] - u[3];
    dx[0] = x[3];
    dx[1] = x[4];
    dx[2] = x[5];
    dx[3] = (thrust1 + thrust2) * cos(x[2]);
    dx[4] = (thrust1 + thrust2) * sin(x[2]);
    dx[5] = kAlpha * thrust1 - kBeta * thrust2;
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return u[0] + u[1] + u[2] + u[3];
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    for (int r = 0; r < kStates; ++r) psi[r] = xf[r];
  }
  template <typename T>
  void path(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
            std::span<T> c) const {
    c[0] = u[0] + u[1] - 1.0;
    c[1] = u[2] + u[3] - 1.0;
  }
};

}  // namespace

fieldguide::MeshStart free_flying_robot_collocation_start() {
  return {1, 60};
}

fieldguide::SwarmSolveOptions free_flying_robot_swarm() {
  fieldguide::SwarmSolveOptions o;
  auto& s = o.shooting.parameterization;
  s.control = fieldguide::ControlKind::BangBang;
  s.max_switches = 3;
  return o;
}

fieldguide::Problem make_free_flying_robot() {
  return fieldguide::Problem{FreeFlyingRobot{}};
}

fieldguide::PublishedFigure free_flying_robot_optimum() {
  return fieldguide::PublishedFigure{
      "J_ref", 7.910, "Betts (2010) sec. 6.13, J* = 7.910 (four significant digits)"};
}

}  // namespace fieldguide::classic
