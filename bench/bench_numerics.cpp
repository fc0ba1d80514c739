// Numerics benchmarks, each beside a peer in the same run so the ratio is
// meaningful on a noisy shared machine:
//  * our DOPRI5 vs Boost.odeint's controlled runge_kutta_dopri5 on the same
//    Kepler orbit and tolerances;
//  * problem dynamics in double vs the exact Jacobian by dual numbers;
//  * one direct-shooting fitness evaluation (3.2, published spline).
#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "fieldguide/numerics/derivatives.hpp"
#include "fieldguide/numerics/ode.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace {

void kepler(double, std::span<const double> x, std::span<double> dx) {
  const double r = std::hypot(x[0], x[1]);
  const double r3 = r * r * r;
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = -x[0] / r3;
  dx[3] = -x[1] / r3;
}
constexpr double kEcc = 0.5, kTol = 1e-10, kSpan = 10 * 2 * 3.14159265358979;

void BM_Dopri5_Kepler_fieldguide(benchmark::State& state) {
  const std::vector<double> x0{1 - kEcc, 0, 0, std::sqrt((1 + kEcc) / (1 - kEcc))};
  long evals = 0;
  for (auto _ : state) {
    auto r = fieldguide::integrate_dopri5<double>(kepler, 0.0, kSpan, std::span<const double>(x0),
                                                  {kTol, kTol});
    evals = r.stats.evaluations;
    benchmark::DoNotOptimize(r.x);
  }
  state.counters["rhs_evals"] = static_cast<double>(evals);
}
BENCHMARK(BM_Dopri5_Kepler_fieldguide);

void BM_Dopri5_Kepler_boost_odeint(benchmark::State& state) {
  using State = std::vector<double>;
  namespace odeint = boost::numeric::odeint;
  long evals = 0;
  auto sys = [&evals](const State& s, State& ds, double t) {
    ++evals;
    kepler(t, std::span<const double>(s), std::span<double>(ds));
  };
  long last = 0;
  for (auto _ : state) {
    State x{1 - kEcc, 0, 0, std::sqrt((1 + kEcc) / (1 - kEcc))};
    evals = 0;
    odeint::integrate_adaptive(
        odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(kTol, kTol), sys, x, 0.0, kSpan,
        0.01);
    last = evals;
    benchmark::DoNotOptimize(x);
  }
  state.counters["rhs_evals"] = static_cast<double>(last);
}
BENCHMARK(BM_Dopri5_Kepler_boost_odeint);

void BM_Dynamics_AOTV_double(benchmark::State& state) {
  const fieldguide::Problem p = fieldguide::seed::make_aotv();
  std::vector<double> x = p.info().initial_state, u{0.2, 1.0}, dx(6);
  for (auto _ : state) {
    p.dynamics<double>(0, 0.0, x, u, {}, dx);
    benchmark::DoNotOptimize(dx);
  }
}
BENCHMARK(BM_Dynamics_AOTV_double);

void BM_Dynamics_AOTV_jacobian(benchmark::State& state) {
  const fieldguide::Problem p = fieldguide::seed::make_aotv();
  std::vector<double> z{0.0};
  for (double v : p.info().initial_state) z.push_back(v);
  z.push_back(0.2);
  z.push_back(1.0);
  for (auto _ : state) {
    auto J = fieldguide::node_jacobian(p, fieldguide::NodeFunction::Dynamics, 0, z);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_Dynamics_AOTV_jacobian);

void BM_ShootingFitness_MaxEnergyOrbit(benchmark::State& state) {
  const fieldguide::Problem p = fieldguide::seed::make_max_energy_orbit();
  const fieldguide::ShootingDecision published = fieldguide::seed::max_energy_orbit_published();
  const auto prog = fieldguide::decode_decision(p, published.parameterization, published.decision);
  fieldguide::SimulationOptions opt;
  opt.ode.rtol = 1e-8;
  opt.ode.atol = 1e-10;
  opt.record = false;
  for (auto _ : state) {
    auto r = fieldguide::simulate(p, prog.law, prog.phase_end, p.info().initial_state, {}, opt);
    benchmark::DoNotOptimize(r.objective);
  }
}
BENCHMARK(BM_ShootingFitness_MaxEnergyOrbit);

}  // namespace

BENCHMARK_MAIN();
