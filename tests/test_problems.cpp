// Every seed problem: dynamics and constraints at hand-computed states, the
// registry, validation, and the seed's printed solutions replayed through
// our dynamics (the spec's [V] checks).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fieldguide/problems/published_replay.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"
#include "simple_problems.hpp"

using namespace fieldguide;
using std::numbers::pi;

namespace {
std::vector<double> rhs(const Problem& p, std::vector<double> x, std::vector<double> u,
                        double t = 0.0, int phase = 0) {
  std::vector<double> dx(p.sizes().states);
  p.dynamics<double>(phase, t, x, u, {}, dx);
  return dx;
}
void expect_vec(const std::vector<double>& got, const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "index " << i;
}
}  // namespace

TEST(SeedProblems, RegistryHasEveryProblemOnce) {
  const std::vector<std::string> ids = {"ackley",
                                        "ackley-constrained",
                                        "max-energy-orbit",
                                        "solar-sail",
                                        "b727-climb",
                                        "multiburn-transfer",
                                        "two-link-arm",
                                        "orbit-insertion",
                                        "orbit-transfer",
                                        "hcv-no-fly",
                                        "ballistic-pursuit",
                                        "ballistic-pursuit-semidirect",
                                        "orbital-pursuit",
                                        "aotv"};
  const auto entries = seed::seed_problems();
  ASSERT_EQ(entries.size(), ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(entries[i].id, ids[i]);
    EXPECT_FALSE(entries[i].title.empty());
  }
  EXPECT_THROW(seed::make_seed_problem("no-such-problem"), Error);
}

// The flights chapters 5 and 6 print, kept beside each problem: each start
// is a full state of its problem, each miss one per terminal constraint,
// each jump one per state; the unit conversions are checked by hand.
TEST(SeedProblems, PublishedFlightsFitTheirProblems) {
  int problems_with_flights = 0;
  for (const seed::Entry& e : seed::seed_problems()) {
    const Problem p = e.make();
    if (e.flights.empty()) continue;
    ++problems_with_flights;
    for (const PublishedFlight& f : e.flights) {
      EXPECT_EQ(f.initial_state.size(), std::size_t(p.sizes().states)) << e.id << " " << f.label;
      EXPECT_EQ(f.terminal_miss.size(), std::size_t(p.sizes().terminal)) << e.id << " " << f.label;
      EXPECT_FALSE(f.where.empty());
      for (const Disturbance& d : f.disturbances) {
        EXPECT_EQ(d.relative.size(), std::size_t(p.sizes().states)) << e.id;
        EXPECT_GT(d.fraction, 0.0);
        EXPECT_LT(d.fraction, 1.0);
      }
    }
  }
  // 5.2, 5.3, 5.4, 5.5, 5.6 and 6c.
  EXPECT_EQ(problems_with_flights, 6);
  // Table 5.7's first start, 76 deg 22' W and 27 deg 43' N, in radians.
  const PublishedFlight hcv = seed::published_flights("hcv-no-fly").front();
  EXPECT_NEAR(hcv.initial_state[0], -1.33284977, 1e-8);
  EXPECT_NEAR(hcv.initial_state[1], 0.48374709, 1e-8);
  // Table 6.6 prints Psi_1 = 34.09 m and a cost gap of 0.130 % of J_nom.
  const PublishedFlight aotv = seed::published_flights("aotv").front();
  EXPECT_NEAR(aotv.terminal_miss[0] * 111.3e3, 34.09, 1e-9);
  EXPECT_NEAR(aotv.cost_gap / 0.9494, 0.130e-2, 1e-12);
  // Table 5.2: one jump of +5 % in position and +10 % in velocity at 0.6 t_f.
  const std::vector<PublishedFlight> insertion = seed::published_flights("orbit-insertion");
  ASSERT_EQ(insertion.size(), 5u);
  ASSERT_EQ(insertion.back().disturbances.size(), 1u);
  EXPECT_EQ(insertion.back().disturbances[0].fraction, 0.6);
  EXPECT_EQ(insertion.back().disturbances[0].relative, (std::vector<double>{0.05, 0.05, 0.1, 0.1}));
}

TEST(SeedProblems, Ackley) {
  const Problem p = seed::make_ackley();
  std::vector<double> r0{0.0, 0.0}, r1{1.0, 0.0};
  EXPECT_NEAR(p.mayer<double>(0, {}, r0), 0.0, 1e-12);
  // D = 2, r = (1, 0): both cosines are 1, so the e terms cancel: 20 (1 − e^{−0.2√0.5}).
  EXPECT_NEAR(p.mayer<double>(0, {}, r1), 20.0 * (1.0 - std::exp(-0.2 * std::sqrt(0.5))), 1e-13);
  const Problem c = seed::make_ackley_constrained();
  std::vector<double> g(1), r{1.97445, 1.97445};
  c.terminal_inequality<double>(0, {}, r, g);
  EXPECT_NEAR(g[0], -1.162, 1e-3);  // problems.md: g1(r*) = −1.162
  EXPECT_NEAR(c.mayer<double>(0, {}, r), 6.55965, 1e-5);
}

TEST(SeedProblems, MaxEnergyOrbit) {
  const Problem p = seed::make_max_energy_orbit();
  // r = 1, v_r = 0, v_t = 1, β = 0: [0, 1, 1 − 1 + 0, 0 + Γ]
  expect_vec(rhs(p, {1, 0, 0, 1}, {0}), {0, 1, 0, 0.01}, 1e-15);
  // β = π/2 at r = 2, v_r = 0.1, v_t = 0.5: v_r' = 0.125 − 0.25 + 0.01, v_t' = −0.025
  expect_vec(rhs(p, {2, 0, 0.1, 0.5}, {pi / 2}), {0.1, 0.25, -0.115, -0.025}, 1e-15);
  std::vector<double> xf{2, 0, 0.1, 0.5};
  EXPECT_NEAR(p.mayer<double>(50, xf, {}), -(0.5 * 0.26 - 0.5), 1e-15);
}

TEST(SeedProblems, SolarSail) {
  const Problem p = seed::make_solar_sail();
  // α = 0: full radial radiation pressure a/r² = 0.13.
  expect_vec(rhs(p, {1, 0, 0.1, 1}, {0}), {0.1, 1, 0.13, -0.1}, 1e-15);
  // α = π/4: cos³ = √2/4, sin cos² = √2/4.
  const double k = 0.13 * std::sqrt(2.0) / 4.0;
  expect_vec(rhs(p, {1, 0, 0, 1}, {pi / 4}), {0, 1, k, k}, 1e-15);
  std::vector<double> psi(2), xf{4, 0, 0.2, 0.5};
  p.terminal<double>(0, xf, {}, psi);
  expect_vec(psi, {0.0, 0.2}, 1e-15);
}

TEST(SeedProblems, B727Climb) {
  const Problem p = seed::make_b727_climb();
  // V = 1, α = σ = 0: T = 0.212872, D = 0.07351, L = 0.1667, ε = 2°.
  const double eps = 2 * pi / 180, T = 0.212872;
  expect_vec(rhs(p, {1, 0, 0, 0, 0, 0}, {0, 0}),
             {T * std::cos(eps) - 0.07351, T * std::sin(eps) + 0.1667 - 1, 0, 0, 1, 0}, 1e-14);
  // Above 12° the two lift laws differ by 21.65 (e − e²) in γ' (V = 1, σ = 0).
  const Problem q = seed::make_b727_climb({seed::LiftLaw::Quadratic});
  const double a = 14 * pi / 180, e = 2 * pi / 180;
  const double dlin = rhs(p, {1, 0, 0, 0, 0, 0}, {a, 0})[1];
  const double dquad = rhs(q, {1, 0, 0, 0, 0, 0}, {a, 0})[1];
  EXPECT_NEAR(dquad - dlin, 21.65 * (e - e * e), 1e-13);
  // Below 12° they agree.
  EXPECT_EQ(rhs(p, {1, 0.1, 0, 0, 0, 0}, {0.1, 0.3}), rhs(q, {1, 0.1, 0, 0, 0, 0}, {0.1, 0.3}));
}

TEST(SeedProblems, MultiburnTransfer) {
  const Problem p = seed::make_multiburn_transfer();
  ASSERT_EQ(p.info().phases.size(), 5u);
  // Burn (phase 0): Γ' = Γ²/c = 0.01/1.5.
  expect_vec(rhs(p, {1, 0, 0, 1, 0.1}, {0}, 0, 0), {0, 1, 0, 0.1, 0.01 / 1.5}, 1e-15);
  // Coast (phase 1): no thrust, Γ constant.
  expect_vec(rhs(p, {1, 0, 0, 1, 0.1}, {0}, 0, 1), {0, 1, 0, 0, 0}, 1e-15);
  std::vector<double> x{1, 0, 0, 1, 0.1}, u{0};
  EXPECT_DOUBLE_EQ(p.lagrange<double>(0, 0.0, x, u, {}), 0.1);
  EXPECT_DOUBLE_EQ(p.lagrange<double>(1, 0.0, x, u, {}), 0.0);
  std::vector<double> psi(3), xf{3, 0, 0.01, 1 / std::sqrt(3.0), 0.2};
  p.terminal<double>(0, xf, {}, psi);
  expect_vec(psi, {0, 0, 0.01}, 1e-15);
}

TEST(SeedProblems, TwoLinkArm) {
  const Problem p = seed::make_two_link_arm();
  // x3 = 0, u = (1, 0): Δ = 31/36, x1' = (4/3)/Δ = 48/31, x2' = −(3/2)/Δ = −54/31.
  expect_vec(rhs(p, {0, 0, 0, 0}, {1, 0}), {48.0 / 31, -54.0 / 31, 0, 0}, 1e-14);
  // x3 = π/2, x1 = 1, u = 0: Δ = 112/36, x2' = −(7/2)/Δ = −1.125.
  expect_vec(rhs(p, {1, 0, pi / 2, 0}, {0, 0}), {0, -1.125, -1, 1}, 1e-14);
  // Luus's χ = 1 form at a generic state: denominators 31/36 + 9/4 sin², coefficients
  // 9/4, 2, 4/3, 3/2, 7/2, 7/3.
  const double x1 = 0.3, x2 = -0.2, x3 = 0.7, u1 = 0.4, u2 = -0.6;
  const double s = std::sin(x3), c = std::cos(x3), d = 31.0 / 36 + 9.0 / 4 * s * s;
  const double f1 =
      (s * (9.0 / 4 * c * x1 * x1 + 2 * x2 * x2) + 4.0 / 3 * (u1 - u2) - 1.5 * u2 * c) / d;
  const double f2 =
      -(s * (7.0 / 2 * x1 * x1 + 9.0 / 4 * c * x2 * x2) + 1.5 * c * (u1 - u2) - 7.0 / 3 * u2) / d;
  expect_vec(rhs(p, {x1, x2, x3, 0}, {u1, u2}), {f1, f2, x2 - x1, x1}, 1e-14);
}

TEST(SeedProblems, OrbitInsertion) {
  const Problem p = seed::make_orbit_insertion();
  expect_vec(rhs(p, {0, 0, 0.5, 0.2}, {0}), {0.5, 0.2, 2, -1}, 1e-15);
  expect_vec(rhs(p, {0, 0, 0.5, 0.2}, {pi / 2}), {0.5, 0.2, 0, 1}, 1e-15);
  std::vector<double> psi(3), xf{0.3, 0.4, 2, 0};
  p.terminal<double>(1, xf, {}, psi);
  expect_vec(psi, {0, 0, 0}, 1e-15);
}

TEST(SeedProblems, OrbitTransferIsTimeVarying) {
  const Problem p = seed::make_orbit_transfer();
  EXPECT_FALSE(p.info().autonomous);
  // t = 2: thrust acceleration 0.1405 / (1 − 0.07487·2).
  expect_vec(rhs(p, {1, 0, 1}, {0}, 2.0), {0, 0, 0.1405 / (1 - 2 * 0.07487)}, 1e-15);
  const std::vector<double> box{1.05};
  expect_vec(p.initial_state_from(box), {1.05, 0, 1 / std::sqrt(1.05)}, 1e-15);
}

TEST(SeedProblems, HcvNoFlyGeography) {
  const Problem p = seed::make_hcv_no_fly();
  // problems.md's radian values of Table 5.6.
  expect_vec(p.info().initial_state, {-1.407317, 0.498582, 0.292, 0}, 1e-6);
  std::vector<double> psi(2), zero{0, 0, 0.2, 0};
  p.terminal<double>(0, zero, {}, psi);
  expect_vec(psi, {-0.516036, -0.589340}, 1e-6);
  std::vector<double> c(2), u{0};
  p.path<double>(0, 0, zero, u, {}, c);
  expect_vec(c,
             {0.01 - 0.700052 * 0.700052 - 0.600044 * 0.600044,
              0.0625 - 0.192859 * 0.192859 - 0.395317 * 0.395317},
             2e-6);
  // v = 0.2, ψ = 0, w = 1: ψ' = tan 20° / 0.2.
  expect_vec(rhs(p, {0, 0, 0.2, 0}, {1}), {0.2, 0, -0.01029, std::tan(pi / 9) / 0.2}, 1e-14);
  std::vector<double> x{0, 0, 0.2, 0}, w{0.5};
  EXPECT_DOUBLE_EQ(p.lagrange<double>(0, 0.0, x, w, {}), 0.8 * 0.25);
}

TEST(SeedProblems, BallisticPursuit) {
  const Problem p = seed::make_ballistic_pursuit();
  EXPECT_TRUE(p.info().is_game());
  // y_P = 1.5: speed √(4 − 3) = 1; y_E = 0: speed 1; w_E = π/2 flies straight up.
  expect_vec(rhs(p, {0, 1.5, 1, 0}, {0, pi / 2}), {1, 0, std::cos(pi / 2), 1}, 1e-15);
  expect_vec(rhs(p, {0, 0, 1, -0.5}, {pi / 2, 0}), {std::cos(pi / 2) * 2, 2, std::sqrt(2.0), 0},
             1e-15);
}

TEST(SeedProblems, OrbitalPursuit) {
  const Problem p = seed::make_orbital_pursuit();
  const auto& x0 = p.info().initial_state;
  expect_vec(x0, {1, 0, 1, 0, 1.08, 0, 1 / std::sqrt(1.08), 20 * pi / 180}, 1e-15);
  // Circular orbits, tangential thrust: only v' = A.
  expect_vec(rhs(p, {1, 0, 1, 0, 1, 0, 1, 0}, {0, 0}), {0, 0, 0.05, 1, 0, 0, 0.0025, 1}, 1e-15);
  const std::vector<double> box{1.01, 0.3};
  const auto xs = p.initial_state_from(box);
  EXPECT_DOUBLE_EQ(xs[0], 1.01);
  EXPECT_DOUBLE_EQ(xs[2], 1 / std::sqrt(1.01));
  EXPECT_DOUBLE_EQ(xs[7], 0.3);
}

TEST(SeedProblems, AotvScaledConstantsAndHeating) {
  const Problem p = seed::make_aotv();
  // problems.md §6's derived constants: R̄ = 57.30818, μ̄ = 58.15677, K = 164.7248,
  // l̄/β = 15.12742.
  const double R = 57.30818, mu = 58.15677, K = 164.7248, hs = 15.12742;
  const double rho = std::exp(-hs), r = R + 1.0;
  const double L = K * rho * 0.2, D = K * rho * (0.032 + 1.4 * 0.04);
  const auto d = rhs(p, {1, 0, 1, 0, 0, 0}, {0.2, 0});
  expect_vec(d, {0, 0, -D, L + 1 / r - mu / (r * r), 0, 1 / r}, 2e-7);
  // Heat rate ≈ 8.9 at entry and ≈ 280 near 59 km at 7.6 km/s (problems.md).
  std::vector<double> c(1), u{0.1, 0};
  p.path<double>(0, 0, p.info().initial_state, u, {}, c);
  EXPECT_NEAR(c[0] + 280, 8.9, 0.1);
  std::vector<double> deep{59.0 / 111.3, 0, 7600 / 7847.312, 0, 0, 0};
  p.path<double>(0, 0, deep, u, {}, c);
  EXPECT_NEAR(c[0] + 280, 280, 5);
  // (6.18)–(6.19): ΔV1 = 38.4256 m/s → v0 = 7843.12 m/s, γ0 = −0.5568°.
  const auto e = seed::aotv_entry_from_deorbit(38.4256);
  EXPECT_NEAR(e.speed, 7843.12, 0.01);
  EXPECT_NEAR(e.gamma * 180 / pi, -0.5568, 1e-4);
  // Increment mode reproduces Table 6.2's entry at the nominal impulse.
  const std::vector<double> nominal{38.4256, 0.0};
  expect_vec(p.initial_state_from(nominal), p.info().initial_state, 1e-12);
  const Problem absolute = seed::make_aotv({true, seed::EntryMode::Absolute});
  EXPECT_NEAR(absolute.initial_state_from(nominal)[3] * 180 / pi, -0.5568, 1e-4);
  EXPECT_EQ(seed::make_aotv({false}).sizes().path, 0);
}

TEST(SeedProblems, AotvExitAndHeatMarginsAreVariantsItRecords) {
  // As stated (Table 6.2): γ(t_f) free, 280 BTU/ft²/s, no variant text.
  const Problem plain = seed::make_aotv();
  EXPECT_EQ(plain.sizes().terminal_inequality, 0);
  EXPECT_TRUE(plain.info().variant.empty());
  EXPECT_FALSE(plain.info().terminal_event.ends_flight);
  const Problem p = seed::make_seed_problem(
      "aotv", seed::parse_variant_list({"exit-gamma-min=0.01", "heat-rate-max=270"}));
  ASSERT_EQ(p.sizes().terminal_inequality, 1);
  EXPECT_TRUE(p.info().terminal_event.ends_flight);  // every extremal climbs through h0
  // g = γ_min − γ(t_f) ≤ 0.
  std::vector<double> xf{1, 0, 0.95, 0.004, 0, 0}, g(1);
  p.terminal_inequality<double>(80.0, xf, {}, g);
  EXPECT_NEAR(g[0], 0.006, 1e-15);
  // The limit moves by 10: the same state heats 10 closer to it.
  std::vector<double> c0(1), c1(1), u{0.1, 0};
  std::vector<double> deep{59.0 / 111.3, 0, 7600 / 7847.312, 0, 0, 0};
  plain.path<double>(0, 0, deep, u, {}, c0);
  p.path<double>(0, 0, deep, u, {}, c1);
  EXPECT_NEAR(c1[0] - c0[0], 10.0, 1e-9);
  // The text field and law files record rebuilds the same problem.
  const std::string v = p.info().variant;
  EXPECT_EQ(v, "heat-rate-max=270,exit-gamma-min=0.01");
  const Problem again = seed::make_seed_problem("aotv", seed::parse_variant_text(v));
  EXPECT_EQ(again.info().variant, v);
  EXPECT_TRUE(seed::parse_variant_text("").empty());
  EXPECT_THROW(seed::parse_variant_text("exit-gamma-min"), Error);
  EXPECT_THROW(seed::make_seed_problem("aotv", {{"exit-gamma-min", "1.2"}}), Error);
  EXPECT_THROW(seed::make_seed_problem("aotv", {{"heat-rate-max", "-5"}}), Error);
}

namespace {
struct Bad {
  static constexpr int kStates = 2;
  static constexpr int kControls = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "bad";
    i.phases = {{"p", {0, 1}, {}, {}}};
    i.initial_state = {1.0};  // two states declared
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, In<T>, In<T>, In<T>, Out<T>) const {}
};
}  // namespace

TEST(ProblemValidation, InconsistentInfoIsRejectedWithTheField) {
  try {
    Problem p{Bad{}};
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("initial_state"), std::string::npos) << e.what();
  }
}

namespace {
// A minimum-time double integrator with a bang-bang thrust; `bounds` is what
// its second phase gives the control.
struct BangBang {
  static constexpr int kStates = 2;
  static constexpr int kControls = 1;
  std::vector<Interval> bounds;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "bang";
    i.control_names = {"thrust"};
    i.phases = {{"accelerate", {0, 5}, {{-1.0, 1.0}}, {}}, {"brake", {0, 5}, bounds, {}}};
    i.initial_state = {1.0, 0.0};
    return i;
  }
  // Its swarm: bang-bang, one switch.
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    o.shooting.parameterization.control = ControlKind::BangBang;
    o.shooting.parameterization.max_switches = 1;
    return o;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
  }
};

// What the bang-bang parameterization's validation says of these bounds ("" when
// it takes them). The problem itself is built whatever they are: the bounds a
// bang-bang control needs are the shooting's requirement, not the problem's.
std::string refusal(std::vector<Interval> bounds) {
  const Problem p{BangBang{std::move(bounds)}};
  try {
    BangBang::swarm().shooting.parameterization.validate(p);
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}
}  // namespace

TEST(ProblemValidation, BangBangControlNeedsFiniteBoundsInEveryPhase) {
  // Missing bounds: the decoder used to fly ±1 whatever the problem's units.
  EXPECT_EQ(refusal({}),
            "problem 'bang': bang-bang control 'thrust' has no bounds in phase 1 'brake'");
  EXPECT_EQ(refusal({{-kInf, 1.0}}),
            "problem 'bang': bang-bang control 'thrust' in phase 1 'brake' has a bound that is "
            "not a finite number [-inf, 1.000000]");
  EXPECT_NE(refusal({{-1.0, kInf}}).find("not a finite number"), std::string::npos);
  EXPECT_EQ(refusal({{-2.0, 2.0}}), "");
  // The same control unbounded is fine when the swarm parameterizes it otherwise.
  struct Smooth : BangBang {
    static SwarmSolveOptions swarm() {
      SwarmSolveOptions o = BangBang::swarm();
      o.shooting.parameterization.control = ControlKind::BSpline;
      return o;
    }
  };
  EXPECT_NO_THROW(Smooth::swarm().shooting.parameterization.validate(Problem{Smooth{}}));
}

TEST(ProblemValidation, GamePlayerRolesAreChecked) {
  // §5.6's game as stated is valid; roles outside {0, 1}, a player without a
  // control, or states assigned to players in a problem that is no game are not.
  struct Roles : fieldguide::testing::DoubleIntegratorMinTime {
    std::vector<int> controls, states;
    ProblemInfo info() const {
      ProblemInfo i = DoubleIntegratorMinTime::info();
      i.control_player = controls;
      i.state_player = states;
      return i;
    }
  };
  auto refused = [](std::vector<int> c, std::vector<int> s) {
    try {
      const Problem p{Roles{{}, std::move(c), std::move(s)}};
      return std::string();
    } catch (const Error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_NE(refused({2}, {}).find("control_player[0] is 2"), std::string::npos);
  EXPECT_NE(refused({0}, {}).find("player 1 owns no control"), std::string::npos);
  EXPECT_NE(refused({}, {0, 1}).find("state_player without control_player"), std::string::npos);
  EXPECT_NO_THROW(seed::make_orbital_pursuit());
}

// ---- the seed's printed optimal solutions through our dynamics ([V] in problems.md)

namespace {
// The printed decision, decoded in the parameterization it was printed in.
SimulationResult replay(const Problem& p, const ShootingDecision& published) {
  const auto prog = decode_decision(p, published.parameterization, published.decision);
  SimulationOptions opt;
  opt.ode.rtol = 1e-11;
  opt.ode.atol = 1e-13;
  opt.record = false;
  return simulate(p, prog.law, prog.phase_end, p.info().initial_state, {}, opt);
}
}  // namespace

TEST(PublishedSolutions, TheSeedsFiguresAreKeptBesideEachProblem) {
  // What the dissertation printed is looked up by id, not read from the
  // problem: the figure, its table, none for a key it did not print, and an
  // unknown id refused with the known ones.
  const auto j = seed::published_figure("max-energy-orbit", "J1_pso");
  ASSERT_TRUE(j.has_value());
  EXPECT_DOUBLE_EQ(j->value, -9.515e-2);  // Table 3.2
  EXPECT_EQ(j->where, "Table 3.2");
  EXPECT_FALSE(seed::published_figure("max-energy-orbit", "no-such-key").has_value());
  EXPECT_TRUE(seed::published_figures("ballistic-pursuit-semidirect").empty());
  EXPECT_EQ(seed::published_figure("orbital-pursuit", "p")->value, 1281);  // Table 5.12: 21 × 61
  for (const seed::Entry& e : seed::seed_problems())
    for (const PublishedFigure& f : e.figures) {
      EXPECT_FALSE(f.where.empty()) << e.id << " " << f.key;
      EXPECT_TRUE(std::isfinite(f.value)) << e.id << " " << f.key;
    }
  EXPECT_THROW(seed::published_figures("no-such-problem"), Error);
}

// The replays `fieldguide replay` prints: each row's "ours" is the quantity of
// its own flight, and the three whose printed data are complete give the
// printed figure to its 5 digits (the arm's and the AOTV's notes say why not).
TEST(PublishedSolutions, ReplaysCompareTheirOwnFlightWithThePrintedFigure) {
  const std::vector<std::string> ids = seed::replayable_problems();
  ASSERT_EQ(ids.size(), 5u);
  for (const std::string& id : ids) {
    const seed::Replay r = seed::replay_published(id);
    ASSERT_TRUE(r.flight.ok()) << id << ": " << r.flight.message;
    EXPECT_EQ(r.published, seed::published_figure(id, r.key)->value) << id;
    EXPECT_NEAR(r.relative_difference, std::abs(r.ours - r.published) / std::abs(r.published),
                1e-15)
        << id;
    EXPECT_EQ(seed::brief_report(r).rfind(id, 0), 0u) << id;
  }
  for (const char* id : {"max-energy-orbit", "solar-sail", "multiburn-transfer"})
    EXPECT_LT(seed::replay_published(id).relative_difference, 5e-6) << id;
  EXPECT_EQ(seed::replay_published("multiburn-transfer").ours,
            seed::replay_published("multiburn-transfer").flight.objective);
  EXPECT_EQ(seed::replay_published("solar-sail").ours,
            seed::replay_published("solar-sail").flight.final_state[0]);
  try {
    seed::replay_published("ackley");
    FAIL() << "ackley has no printed decision";
  } catch (const Error& e) {
    EXPECT_NE(e.hint().find("multiburn-transfer"), std::string::npos) << e.hint();
  }
}

TEST(PublishedSolutions, MaxEnergyOrbitGivesTheSeedsEnergy) {
  const auto r = replay(seed::make_max_energy_orbit(), seed::max_energy_orbit_published());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(-r.objective, -0.095152, 1e-6);  // [V]
  EXPECT_NEAR(-r.objective, -9.515e-2, 5e-6);  // Table 3.2, J¹_PSO
}

TEST(PublishedSolutions, SolarSailGivesTheSeedsRadiusAndResiduals) {
  const auto r = replay(seed::make_solar_sail(), seed::solar_sail_published());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.final_state[0], 1.52673, 5e-6);
  EXPECT_NEAR(r.terminal[0], 5.9e-6, 1e-6);
  EXPECT_NEAR(r.terminal[1], 0.00601, 1e-5);
}

TEST(PublishedSolutions, MultiburnGivesTheSeedsDeltaVWithC15) {
  const Problem p = seed::make_multiburn_transfer();
  const ShootingDecision published = seed::multiburn_transfer_published();
  const auto prog = decode_decision(p, published.parameterization, published.decision);
  EXPECT_EQ(prog.structure, "3 burns; burn 1 linear, burn 2 cubic, burn 3 linear");
  const auto r = replay(p, published);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.objective, 0.39982, 1e-5);
  expect_vec(r.terminal, {-1.8e-4, -1.2e-4, -1.2e-4}, 0.1e-4);
  EXPECT_NEAR(r.final_state[4], 0.1305, 1e-4);
  // With the printed c = 0.15, Γ = Γ0/(1 − Γ0 t/c) diverges after 1.5 TU of burning.
  const auto bad = replay(seed::make_multiburn_transfer({0.15}), published);
  EXPECT_FALSE(bad.ok() && std::abs(bad.objective - 0.3999) < 0.01);
}

TEST(PublishedSolutions, TwoLinkArmSwitchingStructure) {
  const Problem p = seed::make_two_link_arm();
  const ShootingDecision published = seed::two_link_arm_published();
  const auto prog = decode_decision(p, published.parameterization, published.decision);
  EXPECT_EQ(prog.structure, "u1 starts +1, 1 switch; u2 starts +1, 2 switches");
  const auto r = replay(p, published);
  ASSERT_TRUE(r.ok());
  expect_vec(r.terminal, {-0.0042, 0.0008, 0.0014, 0.00004}, 1e-4);
}

TEST(Structure, CategoricalRulesIncludeTheUpperBound) {
  EXPECT_EQ(spline_degree_from_gene(-2.0), 1);
  EXPECT_EQ(spline_degree_from_gene(-1.0), 2);
  EXPECT_EQ(spline_degree_from_gene(-0.2076), 2);
  EXPECT_EQ(spline_degree_from_gene(1.0), 3);
  EXPECT_EQ(burn_count_from_gene(-0.01), 2);
  EXPECT_EQ(burn_count_from_gene(1.0), 3);
  EXPECT_EQ(bang_start_from_gene(-1.0), -1);
  EXPECT_EQ(bang_start_from_gene(0.0), 1);
  EXPECT_EQ(switch_count_from_gene(-0.9684), 1);
  EXPECT_EQ(switch_count_from_gene(0.6152), 2);
  EXPECT_EQ(switch_count_from_gene(2.0), 3);
}

TEST(Structure, TwoBurnDecisionIgnoresTheMiddleBurnGenes) {
  const Problem p = seed::make_multiburn_transfer();
  const ShootingDecision published = seed::multiburn_transfer_published();
  const ShootingParameterization& s = published.parameterization;
  std::vector<double> d = published.decision;
  d[12] = -0.5;  // n_b → 2 burns
  const auto two_burn = decode_decision(p, s, d);
  const auto r1 = simulate(p, two_burn.law, two_burn.phase_end, p.info().initial_state);
  for (int i = 4; i < 8; ++i) d[i] += 0.3;  // middle-burn coefficients
  d[14] = -1.5;                             // middle-burn degree gene
  d[17] += 0.5;                             // t2, t3 are unused with two burns
  d[18] += 0.5;
  const auto prog = decode_decision(p, s, d);
  EXPECT_EQ(prog.structure.substr(0, 7), "2 burns");
  const auto r2 = simulate(p, prog.law, prog.phase_end, p.info().initial_state);
  EXPECT_EQ(r1.objective, r2.objective);
}
