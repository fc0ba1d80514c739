// 5.5 Ballistic pursuit-evasion game (Horie & Conway): two point masses in
// uniform gravity, each steering its flight-path angle, speeds from energy
// conservation. P minimizes the capture time, E maximizes it.
#include <cmath>
#include <numbers>

#include "problems/seed_problems.hpp"

namespace seed {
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
    i.field.method = "semi-direct";
    i.kriging.regression = 0;
    i.kriging.correlation = "spline";
    i.kriging.inputs = {"x_P", "y_P", "x_E", "y_E"};
    i.kriging.responses = {"w_P", "w_E", "t_go"};
    i.kriging.theta_seed = {0.0159, 0.0534, 0.0178, 0.0534};
    i.kriging.p = 702;
    i.references = {{"p", 702, "Table 5.10"}, {"M_kB", 16.78, "Table 5.10"}};
    i.notes = {"[A] box read as x_E(0) in [1, 1.5], y_E(0) in [-0.5, 0]"};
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

}  // namespace

fieldguide::Problem make_ballistic_pursuit() {
  return fieldguide::Problem{BallisticPursuit{}};
}

}  // namespace seed
