#include "fieldguide/optimize/pso.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

void PsoOptions::validate() const {
  auto bad = [](const std::string& what) { throw Error("PSO options: " + what); };
  if (swarm_size < 2) bad("swarm_size must be at least 2");
  if (iterations < 1) bad("iterations must be at least 1");
  if (inertia == InertiaKind::Linear && !(w_up > w_low)) bad("linear inertia needs w_up > w_low");
  if (!(c1 >= 0) || !(c2 >= 0)) bad("c1 and c2 must be non-negative");
  if (!(velocity_limit > 0) || velocity_limit > 1) bad("velocity_limit must be in (0, 1]");
  if (stall_iterations < 0 || stall_tolerance < 0) bad("stall settings must be non-negative");
  if (threads < 1) bad("threads must be at least 1");
  if (!std::isfinite(failed_cost)) bad("failed_cost must be finite");
}

namespace {

// Evaluates fitness for particles [0, n) on `threads` threads; results land in
// per-particle slots, so the order of evaluation does not matter.
// Non-finite values are left as they are; the caller scores them.
void evaluate_batch(const PsoFitness& f, const std::vector<std::vector<double>>& x, int iteration,
                    int threads, std::vector<double>& out) {
  const int n = static_cast<int>(x.size());
  auto work = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) out[i] = f(x[i], iteration);
  };
  if (threads <= 1) {
    work(0, n);
    return;
  }
  std::vector<std::jthread> pool;
  const int chunk = (n + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const int b = t * chunk, e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back(work, b, e);
  }
}

}  // namespace

PsoSummary minimize_pso(const PsoFitness& fitness, const std::vector<Interval>& bounds,
                        const PsoOptions& opt) {
  opt.validate();
  const int D = static_cast<int>(bounds.size()), N = opt.swarm_size;
  if (D == 0) throw Error("PSO: no decision variables");
  for (int k = 0; k < D; ++k)
    if (!bounds[k].is_bounded() || bounds[k].lower > bounds[k].upper)
      throw Error("PSO: search bound " + std::to_string(k) + " is not a finite interval",
                  "the swarm initializes uniformly inside the box, so every bound must be finite");

  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<std::vector<double>> x(N, std::vector<double>(D)), v = x, pbest;
  for (int i = 0; i < N; ++i)
    for (int k = 0; k < D; ++k) {
      const double w = bounds[k].width();
      x[i][k] = bounds[k].lower + U(rng) * w;  // Eq. (2.7)
      v[i][k] = (2.0 * U(rng) - 1.0) * w;
    }
  std::vector<double> cost(N), pcost(N, kInf);
  pbest = x;
  PsoSummary s;
  int gbest = 0, stall = 0;
  double last_best = kInf;
  s.termination = "iteration limit";

  for (int j = 1; j <= opt.iterations; ++j) {
    auto score = [&](std::vector<double>& c) {
      for (double& ci : c)
        if (!std::isfinite(ci)) {
          ci = opt.failed_cost;
          ++s.failed_evaluations;
        }
    };
    evaluate_batch(fitness, x, j, opt.threads, cost);
    s.evaluations += N;
    score(cost);
    if (opt.reevaluate_bests) {
      std::vector<double> re(N);
      evaluate_batch(fitness, pbest, j, opt.threads, re);
      s.evaluations += N;
      score(re);
      pcost = re;
    }
    for (int i = 0; i < N; ++i) {
      if (cost[i] < pcost[i]) {
        pcost[i] = cost[i];
        pbest[i] = x[i];
      }
    }
    gbest = static_cast<int>(std::min_element(pcost.begin(), pcost.end()) - pcost.begin());
    s.history_best_cost.push_back(pcost[gbest]);
    s.history_best_decision.push_back(pbest[gbest]);
    s.iterations = j;
    if (opt.on_iteration) opt.on_iteration(j, pcost[gbest]);
    if (opt.stall_iterations > 0) {
      stall = std::abs(last_best - pcost[gbest]) <= opt.stall_tolerance ? stall + 1 : 0;
      last_best = pcost[gbest];
      if (stall >= opt.stall_iterations) {
        s.termination = "stalled: best cost within " + std::to_string(opt.stall_tolerance) +
                        " for " + std::to_string(stall) + " iterations";
        break;
      }
    }
    if (j == opt.iterations) break;
    // Velocity and position updates (Eqs. 2.3–2.6) with the seed's clamping.
    const double w_lin = opt.w_up - (opt.w_up - opt.w_low) * j / opt.iterations;
    for (int i = 0; i < N; ++i) {
      const double w = opt.inertia == InertiaKind::Random ? 0.5 * (1.0 + U(rng)) : w_lin;
      double e1 = 0, e2 = 0;
      if (opt.draw == PsoDraw::PerParticle) {
        e1 = U(rng);
        e2 = U(rng);
      }
      for (int k = 0; k < D; ++k) {
        if (opt.draw == PsoDraw::PerComponent) {
          e1 = U(rng);
          e2 = U(rng);
        }
        const double span = opt.velocity_limit * bounds[k].width();
        double vk = w * v[i][k] + opt.c1 * e1 * (pbest[i][k] - x[i][k]) +
                    opt.c2 * e2 * (pbest[gbest][k] - x[i][k]);
        vk = std::clamp(vk, -span, span);
        double xk = x[i][k] + vk;
        if (xk < bounds[k].lower) {
          xk = bounds[k].lower;
          vk = 0.0;
        } else if (xk > bounds[k].upper) {
          xk = bounds[k].upper;
          vk = 0.0;
        }
        x[i][k] = xk;
        v[i][k] = vk;
      }
    }
  }
  s.best_decision = pbest[gbest];
  s.best_cost = pcost[gbest];
  s.personal_best_decisions = std::move(pbest);
  s.personal_best_costs = std::move(pcost);
  return s;
}

}  // namespace fieldguide
