// Lunar soft landing (Meditch 1964, in the constant-mass form of the
// GPOPS-II examples): ḣ = v, v̇ = −g + u, 0 ≤ u ≤ 3, g = 1.5, from h = 10,
// v = −2 to h = v = 0 with least ∫u dt. The minimum principle gives free fall,
// then full thrust; here the two arcs are two phases with free durations,
// linked by continuous states: a coast with the thrust held at 0, then a
// burn with it held at 3 (a burn free to throttle would let the coast slide
// into it, leaving the switch time undetermined, and bring the jump back).
// Neither phase holds a jump, so collocation converges spectrally.
// Closed form: the burn starts at speed −√17 at height 17/3, lasts √17/1.5,
// and J = 3 √17/1.5 = 2√17.
#include <cmath>

#include "fieldguide/problems/classic_problems.hpp"

namespace fieldguide::classic {
namespace {

constexpr double kGravity = 1.5;
constexpr double kThrustMax = 3.0;

struct MoonLander {
  static constexpr int kStates = 2;
  static constexpr int kControls = 1;
  static constexpr int kTerminal = 2;

  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "moon-lander";
    i.title = "Lunar soft landing as two phases, coast then burn: minimum fuel";
    i.source =
        "Meditch, IEEE Trans. Automat. Contr. 9 (1964) 477-484; constant-mass form "
        "of the GPOPS-II example set";
    i.state_names = {"h", "v"};
    i.control_names = {"u"};
    i.terminal_names = {"h", "v"};
    // h ∈ [0, 10] and v ∈ [−√17, 0] on the optimum.
    const std::vector<fieldguide::Interval> states{{0.0, 20.0}, {-10.0, 10.0}};
    i.phases = {{"coast", {0.0, 5.0}, {{0.0, 0.0}}, states},
                {"burn", {0.0, 5.0}, {{kThrustMax, kThrustMax}}, states}};
    i.initial_state = {10.0, -2.0};
    return i;
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = -kGravity + u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return u[0];
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0];
    psi[1] = xf[1];
  }
  /// Each phase's thrust is fixed by its bounds; shooting then finds the
  /// switch from the Hamiltonian's continuity there (λ_v = −1).
  template <typename T>
  void optimal_control(int phase, const T&, std::span<const T>, std::span<const T>,
                       std::span<const T>, std::span<T> u) const {
    u[0] = phase == 0 ? T(0.0) : T(kThrustMax);
  }
};

}  // namespace

fieldguide::MeshStart moon_lander_collocation_start() {
  return {1, 20};
}

fieldguide::SwarmSolveOptions moon_lander_swarm() {
  fieldguide::SwarmSolveOptions o;
  auto& s = o.shooting.parameterization;
  s.control = fieldguide::ControlKind::BSpline;
  s.time_search = {0.0, 5.0};
  // Each phase's control is fixed by its bounds (coast 0, burn full
  // thrust): one linear spline, saturated onto them; only the durations
  // are searched in effect.
  s.fixed_degree = 1;
  s.coefficients_per_control = 2;
  s.coefficient_bounds = {{0.0, kThrustMax}};
  o.shooting.clamp_controls = true;
  return o;
}

fieldguide::Problem make_moon_lander() {
  return fieldguide::Problem{MoonLander{}};
}

fieldguide::PublishedFigure moon_lander_optimum() {
  return fieldguide::PublishedFigure{
      "J_ref", 2.0 * std::sqrt(17.0),
      "analytic, J = 2 sqrt(17) = 8.246211 (coast then full thrust, t_f = "
      "4.164); stated to 7 significant digits"};
}

}  // namespace fieldguide::classic
