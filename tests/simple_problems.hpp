// Small problems with known answers, shared by the solver tests.
#pragma once

#include <numbers>
#include <span>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/guidance/field_recipe.hpp"
#include "fieldguide/guidance/law_recipe.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace fieldguide::testing {

// min ∫ u²/2 dt, x' = u, x(0) = 0, x(1) = 1: u = 1, J = 1/2, costate λ ≡ −1
// (so ν = −1); optimal_control from the minimum principle, u = −λ.
struct MinimumEnergy {
  static constexpr int kStates = 1, kControls = 1, kTerminal = 1;
  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "minimum-energy";
    i.phases = {{"one", fieldguide::Interval::fixed(1.0), {{-10, 10}}, {}}};
    i.initial_state = {0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - 1.0;
  }
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    u[0] = -lam[0];
  }
};

// A ballistic hop: h' = v, v' = u − 1, u ∈ [0, 0.5], from the ground (h = 0)
// back to it in minimum time: u* = 0 and t_f = 2 v0. A field over v0 ∈
// [1, 1.2]; the flight starts on its terminal manifold (h = 0, falling
// through zero is the terminal event) and must leave it first.
struct BallisticHop {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 1;
  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "hop";
    i.state_names = {"h", "v"};
    i.control_names = {"u"};
    i.phases = {{"flight", {0.5, 5.0}, {{0.0, 0.5}}, {}}};
    i.initial_state = {0.0, 1.1};
    i.field.box = {{0.0, 0.0}, {1.0, 1.2}};
    i.terminal_event = {0, -1};
    return i;
  }
  // Its field: 5 extremals by collocation.
  static fieldguide::FieldRecipe field() {
    fieldguide::FieldRecipe r;
    r.extremals = 5;
    r.method = fieldguide::ExtremalMethod::Collocation;
    r.collocation_start = fieldguide::MeshStart{1, 12};
    return r;
  }
  // Its feedback law: Gaussian, linear trend.
  static fieldguide::LawRecipe law() {
    fieldguide::LawRecipe r;
    r.correlation = fieldguide::Correlation::Gaussian;
    r.regression = 1;
    return r;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = u[0] - 1.0;
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0];
  }
};

// Minimum time to rest for a double integrator, |u| ≤ 1, from (1, 0):
// t_f = 2 with one switch at t = 1 (u = −1, then +1).
struct DoubleIntegratorMinTime {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 2;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "double-integrator";
    i.state_names = {"x", "v"};
    i.control_names = {"u"};
    i.terminal_names = {"x", "v"};
    i.phases = {{"only", {0.1, 10.0}, {{-1.0, 1.0}}, {}}};
    i.initial_state = {1.0, 0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0];
    psi[1] = xf[1];
  }
};

// A static parameter with an interior optimum: x' = p + u, x(0) = 0,
// x(1) = 1, J = ∫₀¹ u² dt + p², p ∈ [0, 2]. The cheapest u is constant,
// u = 1 − p, so J(p) = (1 − p)² + p²: p* = 1/2, u* = 1/2, J* = 1/2.
struct ParameterInTheDynamics {
  static constexpr int kStates = 1, kControls = 1, kParameters = 1, kTerminal = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "parameter-in-the-dynamics";
    i.state_names = {"x"};
    i.control_names = {"u"};
    i.parameter_names = {"p"};
    i.phases = {{"only", Interval::fixed(1.0), {{-5.0, 5.0}}, {}}};
    i.initial_state = {0.0};
    i.parameter_bounds = {{0.0, 2.0}};
    return i;
  }
  // Its swarm: one linear spline (the optimal u is constant).
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    ShootingParameterization& s = o.shooting.parameterization;
    s.control = ControlKind::BSpline;
    s.fixed_degree = 1;
    s.coefficients_per_control = 2;
    s.coefficient_bounds = {{-2.0, 2.0}};
    o.swarm.swarm_size = 30;
    o.swarm.iterations = 100;
    return o;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T> p,
                std::span<T> dx) const {
    dx[0] = p[0] + u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return u[0] * u[0];
  }
  template <typename T>
  T mayer(const T&, std::span<const T>, std::span<const T> p) const {
    return p[0] * p[0];
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - 1.0;
  }
};

// Two phases of one rest-to-rest move: x'' = u from (0, 0) to (1, 0),
// J = ∫ u² dt + t_f, phase 0 lasting 1, phase 1 free in [0.5, 2]. Over a
// total time T the cheapest move costs 12/T³, so J(T) = 12/T³ + T:
// T* = √6 (phase 1 lasts √6 − 1), J* = 8/√6. The optimal u is linear in t,
// so one linear spline per phase represents it exactly.
struct TwoPhaseMove {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 2;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "two-phase-move";
    i.state_names = {"x", "v"};
    i.control_names = {"u"};
    i.terminal_names = {"x - 1", "v"};
    i.phases = {{"first", Interval::fixed(1.0), {{-10.0, 10.0}}, {}},
                {"second", {0.5, 2.0}, {{-10.0, 10.0}}, {}}};
    i.initial_state = {0.0, 0.0};
    return i;
  }
  // Its swarm: one linear spline per phase (which represents the optimum exactly).
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    ShootingParameterization& s = o.shooting.parameterization;
    s.control = ControlKind::BSpline;
    s.fixed_degree = 1;
    s.coefficients_per_control = 2;
    s.coefficient_bounds = {{-3.0, 3.0}};
    o.swarm.swarm_size = 40;
    o.swarm.iterations = 150;
    return o;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return u[0] * u[0];
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - 1.0;
    psi[1] = xf[1];
  }
};

// Through a waypoint with least effort: x'' = u from rest at x = 0 to rest
// at x = 0, passing x = 1 at the junction of two legs, J = ∫u² (+ t_f when
// `time_cost`). With legs of length T each leg is x = 3s² − 2s³, s = t/T:
// J = 24/T³ (+ 2T). Fixed legs of 1: J = 24, λ_x = −24 then +24, so the
// junction's ν = −48, λ(0) = (−24, −12). Free legs: T⁴ = 36, T = √6,
// J = 16/√6.
struct Waypoint {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 2, kJunction = 1;
  bool time_cost = false;
  fieldguide::Interval leg = fieldguide::Interval::fixed(1.0);
  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "waypoint";
    i.state_names = {"x", "v"};
    i.control_names = {"u"};
    i.terminal_names = {"x", "v"};
    i.junction_names = {"x - 1"};
    i.phases = {{"out", leg, {}, {}}, {"back", leg, {}, {}}};
    i.initial_state = {0.0, 0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return u[0] * u[0];
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return time_cost ? tf : T(0.0);
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0];
    psi[1] = xf[1];
  }
  template <typename T>
  void junction(int, const T&, std::span<const T> x, std::span<const T>, std::span<T> c) const {
    c[0] = x[0] - 1.0;
  }
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    u[0] = -0.5 * lam[1];
  }
};

// There and back: from rest at x = 0 to rest at x = 0 in minimum time,
// |u| ≤ 1, passing x = 1 at the junction of its two phases (a junction
// condition). Each leg is a rest-to-rest move of length 1 (full thrust,
// then full braking: 2 time units), so t_1 = 2 and t_f = 4, with u = +1 on
// [0, 1), −1 on [1, 3), +1 on [3, 4].
struct ThereAndBack : DoubleIntegratorMinTime {
  static constexpr int kJunction = 1;
  ProblemInfo info() const {
    ProblemInfo i = DoubleIntegratorMinTime::info();
    i.id = "there-and-back";
    i.junction_names = {"x - 1"};
    i.phases = {{"out", {0.5, 5.0}, {{-1.0, 1.0}}, {}}, {"back", {0.5, 5.0}, {{-1.0, 1.0}}, {}}};
    i.initial_state = {0.0, 0.0};
    return i;
  }
  // Its swarm: bang-bang, switches searched over the whole flight (t_f = 4).
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    ShootingParameterization& s = o.shooting.parameterization;
    s.control = ControlKind::BangBang;
    s.max_switches = 2;
    s.switch_search = {0.0, 6.0};
    o.swarm.swarm_size = 40;
    o.swarm.iterations = 150;
    return o;
  }
  template <typename T>
  void junction(int, const T&, std::span<const T> x, std::span<const T>, std::span<T> c) const {
    c[0] = x[0] - 1.0;
  }
};

// Simple motion in the plane: P (speed 2) from the origin, E (speed 1) from
// (1, 1). E runs straight away along the line of sight, so the saddle-point
// capture time is d / (v_P − v_E) = √2.
struct SimpleMotionPursuit {
  static constexpr int kStates = 4;
  static constexpr int kControls = 2;
  static constexpr int kTerminal = 2;
  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "simple-motion-pursuit";
    i.state_names = {"x_P", "y_P", "x_E", "y_E"};
    i.control_names = {"theta_P", "theta_E"};
    i.terminal_names = {"x_P - x_E", "y_P - y_E"};
    i.phases = {{"chase", {0.05, 10.0}, {{-pi, pi}, {-pi, pi}}, {}}};
    i.initial_state = {0.0, 0.0, 1.0, 1.0};
    i.control_player = {0, 1};
    i.state_player = {0, 0, 1, 1};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    dx[0] = 2.0 * cos(u[0]);
    dx[1] = 2.0 * sin(u[0]);
    dx[2] = cos(u[1]);
    dx[3] = sin(u[1]);
  }
  // P minimizes H = λᵀf, E maximizes it.
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fieldguide::math;
    u[0] = atan2(-lam[1], -lam[0]);
    u[1] = atan2(lam[3], lam[2]);
  }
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

/// The same dynamics and cost with no player roles: an ordinary problem.
struct SimpleMotionWithoutPlayers : SimpleMotionPursuit {
  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i = SimpleMotionPursuit::info();
    i.control_player.clear();
    i.state_player.clear();
    return i;
  }
};

/// The simple pursuit with the evader's heading unbounded: no swarm box.
struct SimpleMotionUnboundedEvader : SimpleMotionPursuit {
  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i = SimpleMotionPursuit::info();
    i.phases[0].control_bounds[1] = fieldguide::Interval{};
    return i;
  }
};

}  // namespace fieldguide::testing
