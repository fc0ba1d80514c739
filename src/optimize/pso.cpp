#include "fieldguide/optimize/pso.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <thread>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

const char* to_string(PsoTopology topology) {
  switch (topology) {
    case PsoTopology::Global: return "global";
    case PsoTopology::Ring: return "ring";
    case PsoTopology::VonNeumann: return "von-neumann";
    case PsoTopology::Niches: return "niches";
  }
  return "global";
}

const char* to_string(PsoUpdate update) {
  return update == PsoUpdate::Constriction ? "constriction" : "inertia";
}

void PsoOptions::validate() const {
  auto bad = [](const std::string& what) { throw Error("PSO options: " + what); };
  if (swarm_size < 2) bad("swarm_size must be at least 2");
  if (iterations < 1) bad("iterations must be at least 1");
  if (inertia == InertiaKind::Linear && !(w_up > w_low)) bad("linear inertia needs w_up > w_low");
  if (!(c1 >= 0) || !(c2 >= 0)) bad("c1 and c2 must be non-negative");
  if (update == PsoUpdate::Constriction && !(c1 + c2 > 4))
    bad("constriction needs c1 + c2 > 4 (Clerc and Kennedy's phi; 2.05 each is usual), not " +
        std::to_string(c1 + c2));
  if (topology == PsoTopology::Ring && (ring_neighbours < 1 || 2 * ring_neighbours >= swarm_size))
    bad("ring_neighbours must be at least 1 and leave the ring smaller than the swarm");
  if (topology == PsoTopology::Niches && !niche)
    bad("the niches topology needs a niche function (PsoOptions::niche)");
  if (!(velocity_limit > 0) || velocity_limit > 1) bad("velocity_limit must be in (0, 1]");
  if (stall_iterations < 0 || stall_tolerance < 0) bad("stall settings must be non-negative");
  if (threads < 1) bad("threads must be at least 1");
  if (!std::isfinite(failed_cost)) bad("failed_cost must be finite");
  if (!(epsilon.final_level >= 0) || !std::isfinite(epsilon.final_level))
    bad("epsilon.final_level must be a non-negative number");
  if (!(epsilon.initial_quantile >= 0 && epsilon.initial_quantile <= 1))
    bad("epsilon.initial_quantile must be in [0, 1]");
  if (!(epsilon.control_fraction > 0 && epsilon.control_fraction <= 1))
    bad("epsilon.control_fraction must be in (0, 1]");
  if (!(epsilon.exponent > 0) || !std::isfinite(epsilon.exponent))
    bad("epsilon.exponent must be positive");
}

double EpsilonLevel::at(int j, int iterations, double initial) const {
  const double T = control_fraction * iterations;
  if (!(j < T)) return final_level;
  return std::max(final_level, initial * std::pow(1.0 - j / T, exponent));
}

double constriction_factor(double c1, double c2) {
  const double phi = c1 + c2;
  return 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
}

std::vector<std::vector<int>> pso_neighbourhoods(int swarm_size, PsoTopology topology,
                                                 int ring_neighbours) {
  const int n = swarm_size;
  std::vector<std::vector<int>> hood(n);
  // Empty: the whole swarm (niches are chosen again every iteration).
  if (topology == PsoTopology::Global || topology == PsoTopology::Niches) return hood;
  // Von Neumann: the swarm on a torus of rows × cols, rows the largest
  // divisor of n not above √n (a prime n is one ring: each row of one).
  int rows = 1;
  for (int r = 1; r * r <= n; ++r)
    if (n % r == 0) rows = r;
  const int cols = n / rows;
  for (int i = 0; i < n; ++i) {
    std::vector<int>& h = hood[i];
    h.push_back(i);
    if (topology == PsoTopology::Ring) {
      for (int k = 1; k <= ring_neighbours; ++k) {
        h.push_back((i + k) % n);
        h.push_back((i - k + n) % n);
      }
    } else {
      const int r = i / cols, c = i % cols;
      for (int other : {((r + 1) % rows) * cols + c, ((r - 1 + rows) % rows) * cols + c,
                        r * cols + (c + 1) % cols, r * cols + (c - 1 + cols) % cols})
        if (std::find(h.begin(), h.end(), other) == h.end()) h.push_back(other);
    }
  }
  return hood;
}

namespace {

// Evaluates fitness for particles [0, n) on `threads` threads; results land in
// per-particle slots, so the order of evaluation does not matter.
// Non-finite values are left as they are; the caller scores them.
void evaluate_batch(const PsoConstrainedFitness& f, const std::vector<std::vector<double>>& x,
                    int iteration, int threads, std::vector<PsoScore>& out) {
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

void check_bounds(const std::vector<Interval>& bounds) {
  if (bounds.empty()) throw Error("PSO: no decision variables");
  for (std::size_t k = 0; k < bounds.size(); ++k)
    if (!bounds[k].is_bounded() || bounds[k].lower > bounds[k].upper)
      throw Error("PSO: search bound " + std::to_string(k) + " is not a finite interval",
                  "the swarm initializes uniformly inside the box, so every bound must be finite");
}

// The swarm's state between iterations.
struct Swarm {
  std::vector<std::vector<double>> x, v, pbest;
  std::vector<PsoScore> cost, pcost;
  double epsilon = 0.0, initial_epsilon = 0.0;  // the ε-level rule's, this iteration and at j = 1
  std::vector<std::vector<int>> hood;           // per particle; empty: the global best
  std::vector<int> guide;                       // per particle: whose personal best it follows
  std::vector<std::string> niche;               // per personal best (the niches topology)
};

Swarm initial_swarm(const std::vector<Interval>& bounds, const PsoOptions& opt,
                    std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int D = static_cast<int>(bounds.size()), N = opt.swarm_size;
  Swarm s;
  s.x.assign(N, std::vector<double>(D));
  s.v = s.x;
  for (int i = 0; i < N; ++i)
    for (int k = 0; k < D; ++k) {
      const double w = bounds[k].width();
      s.x[i][k] = bounds[k].lower + U(rng) * w;  // Eq. (2.7)
      s.v[i][k] = (2.0 * U(rng) - 1.0) * w;
    }
  s.cost.assign(N, PsoScore{});
  // Any evaluated point beats "not yet evaluated" (a scalar swarm's
  // violations are all 0, so there the objective decides alone).
  s.pcost.assign(N, PsoScore{kInf, kInf});
  s.pbest = s.x;
  s.hood = pso_neighbourhoods(N, opt.topology, opt.ring_neighbours);
  s.guide.assign(N, 0);
  return s;
}

// a better than b under the ε-level rule at level eps: both within eps by
// objective, else by violation (equal violations by objective).
bool better(const PsoScore& a, const PsoScore& b, double eps) {
  if (a.violation <= eps && b.violation <= eps) return a.objective < b.objective;
  if (a.violation == b.violation) return a.objective < b.objective;
  return a.violation < b.violation;
}

// The ⌈quantile · N⌉-th smallest violation of the swarm's first evaluation.
double initial_level(const std::vector<PsoScore>& scores, double quantile) {
  std::vector<double> v;
  for (const PsoScore& c : scores) v.push_back(c.violation);
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(quantile * v.size()));
  return v[std::min(v.size() - 1, k > 0 ? k - 1 : 0)];
}

// Each particle follows the best personal best of its niche (ties to the
// lowest index).
void choose_niche_guides(Swarm& s) {
  std::map<std::string, int> leader;
  for (int i = 0; i < static_cast<int>(s.x.size()); ++i) {
    auto [it, fresh] = leader.try_emplace(s.niche[i], i);
    if (!fresh && better(s.pcost[i], s.pcost[it->second], s.epsilon)) it->second = i;
  }
  for (std::size_t i = 0; i < s.x.size(); ++i) s.guide[i] = leader[s.niche[i]];
}

// Each particle follows the best personal best in its neighbourhood (ties
// to the lowest index, so the choice does not depend on the list's order).
void choose_guides(int gbest, Swarm& s) {
  if (!s.niche.empty()) {
    choose_niche_guides(s);
    return;
  }
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.hood[i].empty()) {
      s.guide[i] = gbest;
      continue;
    }
    s.guide[i] = static_cast<int>(i);
    for (int other : s.hood[i]) {
      const PsoScore &o = s.pcost[other], &g = s.pcost[s.guide[i]];
      const bool tie = !better(o, g, s.epsilon) && !better(g, o, s.epsilon);
      if (better(o, g, s.epsilon) || (tie && other < s.guide[i])) s.guide[i] = other;
    }
  }
}

// Evaluates the swarm at iteration j, keeps personal bests, and returns the
// index of the global best.
int evaluate_and_keep_bests(const PsoConstrainedFitness& fitness, int j, const PsoOptions& opt,
                            Swarm& s, PsoSummary& summary) {
  const int N = opt.swarm_size;
  auto score = [&](std::vector<PsoScore>& c) {
    for (PsoScore& ci : c)
      if (!std::isfinite(ci.objective) || !std::isfinite(ci.violation)) {
        ci.objective = opt.failed_cost;
        if (ci.violation != 0.0) ci.violation = opt.failed_cost;
        ++summary.failed_evaluations;
      }
  };
  evaluate_batch(fitness, s.x, j, opt.threads, s.cost);
  summary.evaluations += N;
  score(s.cost);
  if (j == 1) s.initial_epsilon = initial_level(s.cost, opt.epsilon.initial_quantile);
  s.epsilon = opt.epsilon.at(j, opt.iterations, s.initial_epsilon);
  if (opt.reevaluate_bests) {
    std::vector<PsoScore> re(N);
    evaluate_batch(fitness, s.pbest, j, opt.threads, re);
    summary.evaluations += N;
    score(re);
    s.pcost = re;
  }
  const bool niches = opt.topology == PsoTopology::Niches;
  if (niches && s.niche.empty()) s.niche.assign(N, std::string());
  for (int i = 0; i < N; ++i)
    if (better(s.cost[i], s.pcost[i], s.epsilon)) {
      s.pcost[i] = s.cost[i];
      s.pbest[i] = s.x[i];
      if (niches) s.niche[i] = opt.niche(s.pbest[i]);
    }
  int gbest = 0;
  for (int i = 1; i < N; ++i)
    if (better(s.pcost[i], s.pcost[gbest], s.epsilon)) gbest = i;
  choose_guides(gbest, s);
  return gbest;
}

// Velocity and position updates (Eqs. 2.3–2.6, or Clerc–Kennedy's
// constriction) with the seed's clamping.
void move(const std::vector<Interval>& bounds, const PsoOptions& opt, int j, std::mt19937_64& rng,
          Swarm& s) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int D = static_cast<int>(bounds.size());
  const double w_lin = opt.w_up - (opt.w_up - opt.w_low) * j / opt.iterations;
  const bool constricted = opt.update == PsoUpdate::Constriction;
  const double chi = constricted ? constriction_factor(opt.c1, opt.c2) : 1.0;
  for (int i = 0; i < opt.swarm_size; ++i) {
    const double w = constricted                          ? 1.0
                     : opt.inertia == InertiaKind::Random ? 0.5 * (1.0 + U(rng))
                                                          : w_lin;
    const std::vector<double>& g = s.pbest[s.guide[i]];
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
      double vk = chi * (w * s.v[i][k] + opt.c1 * e1 * (s.pbest[i][k] - s.x[i][k]) +
                         opt.c2 * e2 * (g[k] - s.x[i][k]));
      vk = std::clamp(vk, -span, span);
      double xk = s.x[i][k] + vk;
      if (xk < bounds[k].lower || xk > bounds[k].upper) {
        xk = std::clamp(xk, bounds[k].lower, bounds[k].upper);
        vk = 0.0;
      }
      s.x[i][k] = xk;
      s.v[i][k] = vk;
    }
  }
}

}  // namespace

PsoSummary minimize_pso(const PsoFitness& fitness, const std::vector<Interval>& bounds,
                        const PsoOptions& opt) {
  // Every violation 0: the ε-level rule compares objectives alone.
  return minimize_pso(
      [&fitness](std::span<const double> d, int j) {
        return PsoScore{fitness(d, j), 0.0};
      },
      bounds, opt);
}

PsoSummary minimize_pso(const PsoConstrainedFitness& fitness, const std::vector<Interval>& bounds,
                        const PsoOptions& opt) {
  opt.validate();
  check_bounds(bounds);
  std::mt19937_64 rng(opt.seed);
  Swarm swarm = initial_swarm(bounds, opt, rng);
  PsoSummary s;
  int gbest = 0, stall = 0;
  double last_best = kInf;
  s.termination = "iteration limit";
  for (int j = 1; j <= opt.iterations; ++j) {
    gbest = evaluate_and_keep_bests(fitness, j, opt, swarm, s);
    const double best = swarm.pcost[gbest].objective;
    s.history_best_cost.push_back(best);
    s.history_best_decision.push_back(swarm.pbest[gbest]);
    s.iterations = j;
    if (opt.on_iteration) opt.on_iteration(j, best);
    if (opt.stall_iterations > 0) {
      stall = std::abs(last_best - best) <= opt.stall_tolerance ? stall + 1 : 0;
      last_best = best;
      if (stall >= opt.stall_iterations) {
        s.termination = "stalled: best cost within " + std::to_string(opt.stall_tolerance) +
                        " for " + std::to_string(stall) + " iterations";
        break;
      }
    }
    if (j == opt.iterations) break;
    move(bounds, opt, j, rng, swarm);
  }
  s.best_decision = swarm.pbest[gbest];
  s.best_cost = swarm.pcost[gbest].objective;
  s.best_violation = swarm.pcost[gbest].violation;
  s.final_epsilon = swarm.epsilon;
  s.personal_best_decisions = std::move(swarm.pbest);
  for (const PsoScore& c : swarm.pcost) {
    s.personal_best_costs.push_back(c.objective);
    s.personal_best_violations.push_back(c.violation);
  }
  return s;
}

}  // namespace fieldguide
