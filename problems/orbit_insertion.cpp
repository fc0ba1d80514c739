// 5.2 Minimum-time orbit-insertion guidance (Bryson & Ho): flat Earth,
// constant gravity and thrust acceleration; reach altitude Y_f with
// horizontal speed U_f and no vertical speed.
#include <cmath>
#include <numbers>

#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

constexpr double kThrust = 2.0;  // a
constexpr double kGravity = 1.0;
constexpr double kTargetAltitude = 0.4;
constexpr double kTargetSpeed = 2.0;

struct OrbitInsertion {
  static constexpr int kStates = 4;
  static constexpr int kControls = 1;
  static constexpr int kTerminal = 3;

  fieldguide::ProblemInfo info() const {
    using std::numbers::pi;
    fieldguide::ProblemInfo i;
    i.id = "orbit-insertion";
    i.title = "Minimum-time orbit insertion, flat Earth, feedback by kriging (§5.2)";
    i.source = "dissertation §5.2";
    i.state_names = {"X", "Y", "U", "V"};
    i.control_names = {"beta"};
    i.terminal_names = {"Y - Y_f", "U - U_f", "V"};
    i.phases = {{"ascent", {0.0, 10.0}, {{-pi, pi}}, {}}};
    i.initial_state = {0.0, 0.0, 0.0, 0.0};
    i.field.box = {{0.0, 0.2}, {0.0, 0.1}, {0.0, 0.0}, {0.0, 0.0}};
    i.field.box_names = {"X", "Y", "U", "V"};
    return i;
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = kThrust * cos(u[0]);
    dx[3] = kThrust * sin(u[0]) - kGravity;
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[1] - kTargetAltitude;
    psi[1] = xf[2] - kTargetSpeed;
    psi[2] = xf[3];
  }
};

}  // namespace

fieldguide::FieldRecipe orbit_insertion_field() {
  // §5.2: 21 extremals of 30 sites; the seed's Chebyshev pseudospectral
  // extremals are solved by our Gauss collocation.
  fieldguide::FieldRecipe r;
  r.extremals = 21;
  r.sites_per_extremal = 30;
  r.method = fieldguide::ExtremalMethod::Collocation;
  return r;
}

fieldguide::LawRecipe orbit_insertion_law() {
  // Table 5.3.
  fieldguide::LawRecipe r;
  r.inputs = {"Y", "U", "V"};
  r.responses = {"beta", "t_go"};
  r.correlation = fieldguide::Correlation::Spline;
  r.regression = 2;
  r.published_theta = {3.85e-4, 0.0303, 0.0081};
  return r;
}

fieldguide::Problem make_orbit_insertion() {
  return fieldguide::Problem{OrbitInsertion{}};
}

std::vector<fieldguide::PublishedFigure> orbit_insertion_figures() {
  return {{"p", 630, "Table 5.3"}, {"M_kB", 9.92, "Table 5.3"}};
}

}  // namespace fieldguide::seed
