// Gauss collocation on the two-link arm (§3.6) at the node counts of the
// PSOPT reference run (PSOPT's Gauss method, exact Hessian, same kind of
// 2-core machine; figures from the project's issue tracker), and the seed's
// other truth solutions. PSOPT is not packaged for Debian, so its figures are
// quoted, not re-measured: the ratio is indicative.
//
// Usage: bench_collocation [--repeat R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "problems/seed_problems.hpp"

int main(int argc, char** argv) {
  int repeat = 3;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::atoi(argv[++i]);
  struct Ref {
    int nodes;
    double tf, seconds;
  };
  const Ref psopt[] = {{20, 2.988802, 0.22},
                       {40, 2.984532, 1.1},
                       {60, 2.983220, 3.5},
                       {80, 2.982612, 8.5},
                       {120, 2.982507, 22.5}};
  const fieldguide::Problem arm = seed::make_two_link_arm();
  std::printf("two-link arm, Gauss collocation, exact Hessian, naive start (best of %d)\n", repeat);
  std::printf(
      "| nodes | t_f (ours) | IPOPT iterations | wall s (ours) | t_f (PSOPT) | wall s (PSOPT) "
      "| speed-up |\n|---|---|---|---|---|---|---|\n");
  for (const Ref& r : psopt) {
    fieldguide::CollocationOptions o;
    o.nodes = {r.nodes};
    double best = 1e300;
    fieldguide::CollocationSolution s;
    for (int k = 0; k < repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      s = fieldguide::solve_gauss_collocation(arm, std::nullopt, o);
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("| %d | %.6f | %d | %.3f | %.6f | %.2f | %.0fx |\n", r.nodes, s.phase_end.back(),
                s.nlp.iterations, best, r.tf, r.seconds, r.seconds / best);
    if (!s.ok()) std::printf("  (NLP: %s)\n", s.nlp.message.c_str());
  }
  // Mesh sequence: each count warm-started from the previous count's solution
  // (how a user refines; a naive start at 120 nodes can land in another local optimum).
  std::printf("\nmesh sequence, each solve warm-started from the previous node count\n");
  std::printf("| nodes | t_f | IPOPT iterations | wall s |\n|---|---|---|---|\n");
  std::optional<fieldguide::Trajectory> guess;
  for (const Ref& r : psopt) {
    fieldguide::CollocationOptions o;
    o.nodes = {r.nodes};
    const auto t0 = std::chrono::steady_clock::now();
    const fieldguide::CollocationSolution s = fieldguide::solve_gauss_collocation(arm, guess, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("| %d | %.6f | %d | %.3f |\n", r.nodes, s.phase_end.back(), s.nlp.iterations, sec);
    guess = s.trajectory;
  }
  // Segmented meshes (hp): the bang-bang switches are resolved by many short
  // low-degree intervals instead of one high-degree polynomial.
  std::printf("\nsegmented meshes (equal segments, naive start)\n");
  std::printf("| nodes x segments | t_f | IPOPT iterations | wall s |\n|---|---|---|---|\n");
  for (auto [n, seg] : {std::pair{10, 12}, {10, 24}, {8, 40}, {10, 60}}) {
    fieldguide::CollocationOptions o;
    o.nodes = {n};
    o.segments = {seg};
    const auto t0 = std::chrono::steady_clock::now();
    const fieldguide::CollocationSolution s =
        fieldguide::solve_gauss_collocation(arm, std::nullopt, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("| %d x %d | %.6f | %d | %.3f |\n", n, seg, s.phase_end.back(), s.nlp.iterations,
                sec);
  }
  return 0;
}
