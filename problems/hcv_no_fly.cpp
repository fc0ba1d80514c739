// 5.4 Hypersonic cruise vehicle with two no-fly zones (Jorris & Cobb): level
// flight at constant altitude on a flat Earth, constant deceleration, bank
// limited to 20°. x, y are longitude and latitude in radians ([R] problems.md).
#include <cmath>
#include <numbers>

#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

constexpr double kDeceleration = -0.01029;  // α (scaled)
constexpr double kControlWeight = 0.8;      // ε in J = τ_f + ε ∫ w²
const double kTanBankMax = std::tan(20.0 * std::numbers::pi / 180.0);

struct Zone {
  double x, y, radius;
};

struct HcvNoFly {
  static constexpr int kStates = 4;
  static constexpr int kControls = 1;
  static constexpr int kTerminal = 2;
  static constexpr int kPath = 2;

  double xf = dms(29, 34), yf = dms(33, 46);
  Zone zone1{-dms(40, 6.6), dms(34, 22.8), 0.1};
  Zone zone2{dms(11, 3), dms(22, 39), 0.25};

  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "hcv-no-fly";
    i.title = "Hypersonic cruise vehicle around two no-fly zones (§5.4)";
    i.source = "dissertation §5.4";
    i.state_names = {"x", "y", "v", "psi"};
    i.control_names = {"w"};
    i.terminal_names = {"x - x_f", "y - y_f"};
    i.path_names = {"C1 (no-fly zone 1)", "C2 (no-fly zone 2)"};
    i.phases = {{"cruise", {0.0, 20.0}, {{-1.0, 1.0}}, {}}};
    const double x0 = -dms(80, 38), y0 = dms(28, 34), v0 = 0.292;
    i.initial_state = {x0, y0, v0, 0.0};
    i.field.box = {{x0 - dms(4), x0 + dms(4)},
                   {y0 - dms(1.4), y0 + dms(1.4)},
                   {0.95 * v0, 1.05 * v0},
                   {-dms(2), dms(2)}};
    i.field.box_names = {"x", "y", "v", "psi"};
    i.notes = {"[R] x, y = longitude, latitude in radians",
               "[A] the speed floor V_min is never active and not imposed",
               "[A] field size not printed: 21 extremals x 66 sites (p = 1386)",
               "extremals sampled 20 % past each side of the box (the law is flown inside it)"};
    return i;
  }

  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    dx[0] = x[2] * cos(x[3]);
    dx[1] = x[2] * sin(x[3]);
    dx[2] = T(kDeceleration);
    dx[3] = kTanBankMax * u[0] / x[2];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return kControlWeight * u[0] * u[0];
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf_, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf_[0] - xf;
    psi[1] = xf_[1] - yf;
  }
  /// C_i = r_i² − (x − x_ci)² − (y − y_ci)² ≤ 0: outside the cylinder.
  template <typename T>
  void path(int, const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
            std::span<T> c) const {
    const Zone* zones[2] = {&zone1, &zone2};
    for (int k = 0; k < 2; ++k) {
      const T dx = x[0] - zones[k]->x, dy = x[1] - zones[k]->y;
      c[k] = zones[k]->radius * zones[k]->radius - dx * dx - dy * dy;
    }
  }
};

}  // namespace

// Not printed; 40 and 60 nodes agree to 1.5e-4.
fieldguide::MeshStart hcv_no_fly_collocation_start() {
  return {1, 40};
}

fieldguide::FieldRecipe hcv_no_fly_field() {
  fieldguide::FieldRecipe r;
  // [A] The extremal count is not printed; p = 1386 = 21 × 66 fits the
  // seed's usual 21 extremals with 64 LG nodes plus both end points.
  r.extremals = 21;
  r.sites_per_extremal = 66;
  r.method = fieldguide::ExtremalMethod::Collocation;
  // Extremals 20 % past each side of the box: with the box itself 7 % of
  // random starts near its edges missed (worst |Ψ| 1.5); Table 5.7's first
  // start lies 16' east of the box [A].
  r.margin = 0.2;
  return r;
}

fieldguide::LawRecipe hcv_no_fly_law() {
  // Table 5.8.
  fieldguide::LawRecipe r;
  r.inputs = {"x", "y", "v", "psi"};
  r.responses = {"w", "t_go"};
  r.correlation = fieldguide::Correlation::Gaussian;
  r.regression = 0;
  r.published_theta = {0.0569, 0.0502, 0.0025, 0.0025};
  // The seed flies this law from undisturbed starts only; a 3 % jump of
  // longitude (2.4°) mid-flight is not among its tests.
  r.validation_jump = 0.0;
  return r;
}

fieldguide::Problem make_hcv_no_fly() {
  return fieldguide::Problem{HcvNoFly{}};
}

std::vector<fieldguide::PublishedFigure> hcv_no_fly_figures() {
  return {{"J_nominal", 7.6314, "§5.4"},
          {"p", 1386, "Table 5.8"},
          {"M_kB", 22.19, "Table 5.8"},
          {"t_pred_ms", 2.912, "Table 5.8"}};
}

std::vector<fieldguide::PublishedFlight> hcv_no_fly_flights() {
  // Table 5.7: longitude (deg, min W), latitude (deg, min N), v, heading (deg).
  auto start = [](const char* label, double xd, double xm, double yd, double ym, double v,
                  double psi_deg, std::vector<double> psi, double gap) {
    // Degrees as x * pi / 180, in that order: a start one ulp away flies a
    // measurably different flight through this law (|Psi| of 3.9e-5 moves
    // by 4e-7), and the printed start is the one the report was measured from.
    auto rad = [](double deg) { return deg * std::numbers::pi / 180.0; };
    return fieldguide::published_flight("Table 5.7", label,
                                        {-rad(xd + xm / 60), rad(yd + ym / 60), v, rad(psi_deg)},
                                        std::move(psi), gap);
  };
  return {start("{76 22' W, 27 43' N, 0.2866, 0.2464 deg}", 76, 22, 27, 43, 0.2866, 0.2464,
                {4.98e-5, 9.60e-6}, 1.0e-4),
          start("{81 5' W, 27 33' N, 0.2996, 1.7361 deg}", 81, 5, 27, 33, 0.2996, 1.7361,
                {1.50e-4, 3.15e-5}, 7.0e-4),
          start("{78 15' W, 28 55' N, 0.2968, -1.6845 deg}", 78, 15, 28, 55, 0.2968, -1.6845,
                {1.57e-4, 2.86e-5}, 2.20e-3),
          start("{83 58' W, 28 40' N, 0.2912, 0.8938 deg}", 83, 58, 28, 40, 0.2912, 0.8938,
                {1.68e-5, 3.29e-6}, 2.0e-3)};
}

}  // namespace fieldguide::seed
