// The integrators on closed-form cases and against Boost.odeint.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <numbers>

#include "fieldguide/numerics/ode.hpp"

using namespace fieldguide;

namespace {
auto oscillator = [](double, std::span<const double> x, std::span<double> dx) {
  dx[0] = x[1];
  dx[1] = -x[0];
};
auto kepler = [](double, std::span<const double> x, std::span<double> dx) {
  const double r = std::hypot(x[0], x[1]);
  const double r3 = r * r * r;
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = -x[0] / r3;
  dx[3] = -x[1] / r3;
};
double energy(std::span<const double> x) {
  return 0.5 * (x[2] * x[2] + x[3] * x[3]) - 1.0 / std::hypot(x[0], x[1]);
}
double angular_momentum(std::span<const double> x) {
  return x[0] * x[3] - x[1] * x[2];
}
}  // namespace

TEST(Dopri5, HarmonicOscillatorMatchesClosedForm) {
  const std::vector<double> x0{1.0, 0.0};
  const double T = 7.3;
  auto r =
      integrate_dopri5<double>(oscillator, 0.0, T, std::span<const double>(x0), {1e-11, 1e-13});
  ASSERT_EQ(r.status, OdeStatus::Success);
  EXPECT_NEAR(r.x[0], std::cos(T), 1e-9);
  EXPECT_NEAR(r.x[1], -std::sin(T), 1e-9);
  // Backwards in time returns to the start.
  auto back =
      integrate_dopri5<double>(oscillator, T, 0.0, std::span<const double>(r.x), {1e-11, 1e-13});
  EXPECT_NEAR(back.x[0], 1.0, 1e-9);
}

TEST(Dopri5, KeplerOrbitTenRevolutionsConservesInvariants) {
  // Eccentric orbit e = 0.5, a = 1: period 2π.
  const double e = 0.5;
  const std::vector<double> x0{1.0 - e, 0.0, 0.0, std::sqrt((1.0 + e) / (1.0 - e))};
  const double T = 10 * 2 * std::numbers::pi;
  auto r = integrate_dopri5<double>(kepler, 0.0, T, std::span<const double>(x0), {1e-13, 1e-15});
  ASSERT_EQ(r.status, OdeStatus::Success);
  EXPECT_NEAR(energy(r.x) / energy(x0), 1.0, 1e-9);
  EXPECT_NEAR(angular_momentum(r.x) / angular_momentum(x0), 1.0, 1e-9);
  // After whole periods the body is back at periapsis.
  EXPECT_NEAR(r.x[0], x0[0], 1e-7);
  EXPECT_NEAR(r.x[1], 0.0, 1e-7);
}

TEST(Dopri5, AgreesWithBoostOdeint) {
  using State = std::vector<double>;
  const double e = 0.3;
  State x{1.0 - e, 0.0, 0.0, std::sqrt((1.0 + e) / (1.0 - e))};
  const State x0 = x;
  namespace odeint = boost::numeric::odeint;
  auto sys = [](const State& s, State& ds, double t) {
    kepler(t, std::span<const double>(s), std::span<double>(ds));
  };
  odeint::integrate_adaptive(
      odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(1e-13, 1e-13), sys, x, 0.0, 17.0,
      0.01);
  auto ours =
      integrate_dopri5<double>(kepler, 0.0, 17.0, std::span<const double>(x0), {1e-13, 1e-13});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(ours.x[i], x[i], 1e-9) << i;
}

TEST(Dopri5, DenseOutputIsAccurateInsideSteps) {
  const std::vector<double> x0{1.0, 0.0};
  double worst = 0;
  std::vector<double> xi(2);
  auto obs = [&](const DenseStep<double>& s) {
    for (double th : {0.25, 0.5, 0.75}) {
      const double t = s.t0 + th * s.h;
      s.evaluate(t, xi);
      worst = std::max(worst, std::abs(xi[0] - std::cos(t)));
    }
  };
  auto r = integrate_dopri5<double>(oscillator, 0.0, 10.0, std::span<const double>(x0),
                                    {1e-10, 1e-12}, obs);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(worst, 1e-8);
}

TEST(Dopri5, EventStopsAtTheCrossing) {
  // Ball dropped from h = 2 with g = 1 lands at t = 2.
  auto fall = [](double, std::span<const double> x, std::span<double> dx) {
    dx[0] = x[1];
    dx[1] = -1.0;
  };
  const std::vector<double> x0{2.0, 0.0};
  auto ground = [](double, std::span<const double> x) { return x[0]; };
  auto r = integrate_dopri5<double>(fall, 0.0, 10.0, std::span<const double>(x0), {}, NoObserver{},
                                    ground);
  ASSERT_EQ(r.status, OdeStatus::Event);
  EXPECT_NEAR(r.t, 2.0, 1e-10);
  EXPECT_NEAR(r.x[1], -2.0, 1e-9);
}

TEST(Dopri5, NonFiniteRightHandSideIsAStatusNotACrash) {
  auto bad = [](double t, std::span<const double>, std::span<double> dx) {
    dx[0] = t > 0.5 ? std::nan("") : 1.0;
  };
  const std::vector<double> x0{0.0};
  auto r = integrate_dopri5<double>(bad, 0.0, 1.0, std::span<const double>(x0));
  EXPECT_EQ(r.status, OdeStatus::NonFinite);
  EXPECT_FALSE(r.message.empty());
  EXPECT_LE(r.t, 0.5 + 1e-9);
}

TEST(Dopri5, StepLimitAndBlowUpAreReported) {
  const std::vector<double> x0{1.0, 0.0};
  OdeOptions opt;
  opt.max_steps = 5;
  auto r = integrate_dopri5<double>(oscillator, 0.0, 100.0, std::span<const double>(x0), opt);
  EXPECT_EQ(r.status, OdeStatus::StepLimit);
  // x' = x², x(0) = 1 blows up at t = 1.
  auto blow = [](double, std::span<const double> x, std::span<double> dx) { dx[0] = x[0] * x[0]; };
  const std::vector<double> one{1.0};
  auto b = integrate_dopri5<double>(blow, 0.0, 2.0, std::span<const double>(one));
  EXPECT_FALSE(b.ok());
  EXPECT_LT(b.t, 1.0 + 1e-6);
}

TEST(Dopri5, DualNumbersFlowThroughForSensitivities) {
  // x(T) = x0 cos T + v0 sin T: ∂x(T)/∂x0 = cos T, ∂x(T)/∂v0 = sin T.
  std::vector<Dual1> x0{Dual1::variable(1.0, 0), Dual1::variable(0.5, 1)};
  auto rhs = [](double, std::span<const Dual1> x, std::span<Dual1> dx) {
    dx[0] = x[1];
    dx[1] = -x[0];
  };
  const double T = 3.0;
  auto r = integrate_dopri5<Dual1>(rhs, 0.0, T, std::span<const Dual1>(x0), {1e-12, 1e-14});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.x[0].d[0], std::cos(T), 1e-9);
  EXPECT_NEAR(r.x[0].d[1], std::sin(T), 1e-9);
}

TEST(Rk4, FourthOrderConvergence) {
  const std::vector<double> x0{1.0, 0.0};
  auto err = [&](int n) {
    auto r = integrate_rk4<double>(oscillator, 0.0, 5.0, std::span<const double>(x0), n);
    return std::abs(r.x[0] - std::cos(5.0));
  };
  const double ratio = err(100) / err(200);
  EXPECT_NEAR(ratio, 16.0, 1.0);  // halving h divides the error by 2⁴
  auto bad = [](double, std::span<const double>, std::span<double> dx) { dx[0] = INFINITY; };
  const std::vector<double> z{0.0};
  EXPECT_EQ(integrate_rk4<double>(bad, 0, 1, std::span<const double>(z), 10).status,
            OdeStatus::NonFinite);
}
