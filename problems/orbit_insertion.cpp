// 5.2 Minimum-time orbit-insertion guidance (Bryson & Ho): flat Earth,
// constant gravity and thrust acceleration; reach altitude Y_f with
// horizontal speed U_f and no vertical speed.
#include <cmath>
#include <numbers>

#include "fieldguide/core/io.hpp"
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
  return {{"p", 630, "Table 5.3"}, {"M_kB", 9.92, "Table 5.3"}, {"t_pred_ms", 3.36, "Table 5.3"}};
}

std::vector<fieldguide::PublishedFlight> orbit_insertion_flights() {
  // Table 5.1: |Psi_i| of the feedback flights and |t_f,fb - t_f,ol|.
  auto start = [](double x, double y) {
    fieldguide::PublishedFlight f;
    f.where = "Table 5.1";
    // append, not +: GCC 12 warns falsely (-Wrestrict) on "..." + std::string.
    f.label = std::string("{")
                  .append(fieldguide::shortest_text(x))
                  .append(", ")
                  .append(fieldguide::shortest_text(y))
                  .append(", 0, 0}");
    f.initial_state = {x, y, 0, 0};
    return f;
  };
  std::vector<fieldguide::PublishedFlight> f = {start(0.1265, 0.0906), start(0.1094, 0.0278),
                                                start(0.1941, 0.0485), start(0.0763, 0.0766)};
  const double psi[4][3] = {{4.14e-6, 3.7e-4, 1.54e-4},
                            {2.44e-5, 4.27e-4, 1.97e-4},
                            {1.96e-5, 3.72e-4, 2.50e-4},
                            {9.97e-6, 3.99e-4, 3.98e-4}};
  const double gap[4] = {1.75e-7, 2.23e-8, 3.15e-9, 8.06e-8};
  for (int i = 0; i < 4; ++i) {
    f[i].terminal_miss.assign(psi[i], psi[i] + 3);
    f[i].cost_gap = gap[i];
  }
  // Table 5.2: +5 % in position and +10 % in velocity at 0.6 t_f.
  fieldguide::PublishedFlight d = start(0.1265, 0.0906);
  d.where = "Table 5.2";
  d.label = "+5 % position, +10 % velocity at 0.6 t_f (Table 5.2)";
  d.disturbances = {{0.6, {0.05, 0.05, 0.1, 0.1}}};
  d.terminal_miss = {1.54e-5, 1.29e-4, 1.58e-4};
  d.program_miss = {3.21e-2, 9.81e-2, 3.72e-2};
  f.push_back(d);
  return f;
}

}  // namespace fieldguide::seed
