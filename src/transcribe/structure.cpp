#include "fieldguide/transcribe/structure.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace fieldguide {

int spline_degree_from_gene(double m) {
  if (m < -1.0) return 1;
  if (m < 0.0) return 2;
  return 3;
}
int burn_count_from_gene(double nb) {
  return nb < 0.0 ? 2 : 3;
}
int bang_start_from_gene(double s) {
  return s < 0.0 ? -1 : 1;
}
int switch_count_from_gene(double ns) {
  if (ns < 0.0) return 1;
  if (ns < 1.0) return 2;
  return 3;
}

std::string degree_name(int p) {
  switch (p) {
    case 1: return "linear";
    case 2: return "quadratic";
    case 3: return "cubic";
    default: return "degree " + std::to_string(p);
  }
}

BSplineBasis spline_basis_for(const ShootingParameterization& shooting, int degree) {
  auto it = shooting.knots.find(degree);
  if (it != shooting.knots.end()) {
    BSplineBasis b(degree, it->second);
    if (b.size() == shooting.coefficients_per_control) return b;
  }
  return BSplineBasis::clamped_uniform(degree, shooting.coefficients_per_control);
}

namespace {

void expect_length(const Problem& problem, const std::vector<double>& d, std::size_t n,
                   const std::string& layout) {
  if (d.size() != n)
    throw Error("decision for '" + problem.id() + "' has " + std::to_string(d.size()) +
                    " values, expected " + std::to_string(n),
                "layout: " + layout);
}

// Start and end of every phase from the time genes (time_gene_count).
std::vector<double> phase_starts(const Problem& problem, const std::vector<double>& ends) {
  std::vector<double> starts{problem.info().initial_time};
  starts.insert(starts.end(), ends.begin(), ends.end() - 1);
  return starts;
}

OpenLoopProgram decode_bspline(const Problem& problem, const ShootingParameterization& s,
                               const std::vector<double>& d) {
  const int nu = problem.sizes().controls, P = s.coefficients_per_control;
  const int K = static_cast<int>(problem.info().phases.size());
  const bool genes = s.fixed_degree == 0;
  const int coefficients = K * nu * P, nt = time_gene_count(problem);
  expect_length(problem, d, coefficients + (genes ? nu : 0) + nt,
                "[P coefficients per control, per phase | one degree gene per control | "
                "time genes]");
  const std::vector<double> ends =
      phase_ends_from_genes(problem, std::span<const double>(d).last(nt));
  const std::vector<double> starts = phase_starts(problem, ends);
  auto bases = std::make_shared<std::vector<BSplineBasis>>();
  std::string structure;
  for (int k = 0; k < nu; ++k) {
    const int p = genes ? spline_degree_from_gene(d[coefficients + k]) : s.fixed_degree;
    bases->push_back(spline_basis_for(s, p));
    if (k) structure += ", ";
    structure += problem.info().control_names[k] + " " + degree_name(p) + " spline";
  }
  auto coeffs = std::make_shared<std::vector<double>>(d.begin(), d.begin() + coefficients);
  OpenLoopProgram prog;
  prog.phase_end = ends;
  prog.structure = structure;
  prog.chosen.kind = ControlKind::BSpline;
  for (const auto& b : *bases) prog.chosen.degrees.push_back(b.degree());
  // Each phase has its own coefficients, on the phase's normalized time.
  prog.law = [bases, coeffs, nu, P, starts, ends](int phase, double t, std::span<const double>,
                                                  std::span<double> u) {
    const double a = starts[phase], b = ends[phase];
    const double sn = b > a ? (t - a) / (b - a) : 0.0;
    const std::span<const double> c(*coeffs);
    for (int k = 0; k < nu; ++k)
      u[k] = (*bases)[k].evaluate<double>(c.subspan((phase * nu + k) * P, P), sn);
  };
  return prog;
}

OpenLoopProgram decode_burn_coast(const Problem& problem, const ShootingParameterization& s,
                                  const std::vector<double>& d) {
  // [α: P per burn × 3 | n_b, m_1..m_3 | t1, t2, t3, t4, t_f]. With 2 burns
  // the middle burn (and its coast) has zero length and burns 1 and 3 are
  // flown: burn [0, t1], coast [t1, t4], burn [t4, t_f].
  const int P = s.coefficients_per_control;
  constexpr int kBurns = 3;
  expect_length(problem, d, kBurns * P + 1 + kBurns + 5,
                "[P coefficients × 3 burns | n_b, m_1, m_2, m_3 | t1, t2, t3, t4, t_f]");
  const int nburns = burn_count_from_gene(d[kBurns * P]);
  const double* t = d.data() + kBurns * P + 1 + kBurns;
  std::vector<double> ends = {t[0], t[1], t[2], t[3], t[4]};
  if (nburns == 2) ends = {t[0], t[3], t[3], t[3], t[4]};
  // Switching times are not ordered by the swarm; sort them (algorithms.md §2.4).
  std::sort(ends.begin(), ends.end() - 1);
  ends[4] = std::max(ends[4], ends[3]);
  auto bases = std::make_shared<std::vector<BSplineBasis>>();
  std::string structure = std::to_string(nburns) + " burns;";
  std::vector<int> flown_degrees;
  int shown = 0;
  for (int b = 0; b < kBurns; ++b) {
    const int p = spline_degree_from_gene(d[kBurns * P + 1 + b]);
    bases->push_back(spline_basis_for(s, p));
    if (nburns == 2 && b == 1) continue;
    flown_degrees.push_back(p);
    ++shown;
    structure += shown > 1 ? ", burn " : " burn ";
    structure += std::to_string(shown) + " " + degree_name(p);
  }
  auto coeffs = std::make_shared<std::vector<double>>(d.begin(), d.begin() + kBurns * P);
  const double t0 = problem.info().initial_time;
  OpenLoopProgram prog;
  prog.phase_end = ends;
  prog.structure = structure;
  prog.chosen.kind = ControlKind::BurnCoast;
  prog.chosen.burns = nburns;
  prog.chosen.degrees = flown_degrees;
  prog.law = [bases, coeffs, ends, P, t0](int phase, double tt, std::span<const double>,
                                          std::span<double> u) {
    if (phase % 2 == 1) {
      u[0] = 0.0;  // coasting: the thrust angle has no effect
      return;
    }
    const int burn = phase / 2;
    const double a = phase == 0 ? t0 : ends[phase - 1], b = ends[phase];
    const double sn = b > a ? (tt - a) / (b - a) : 0.0;
    u[0] =
        (*bases)[burn].evaluate<double>(std::span<const double>(*coeffs).subspan(burn * P, P), sn);
  };
  return prog;
}

OpenLoopProgram decode_bang_bang(const Problem& problem, const ShootingParameterization& s,
                                 const std::vector<double>& d) {
  // [| s_val, n_s per control | max_switches times per control, t_f].
  const int nu = problem.sizes().controls, ns = s.max_switches;
  const int nt = time_gene_count(problem);
  expect_length(problem, d, 2 * nu + nu * ns + nt,
                "[s_val, n_s per control | switching times per control | time genes]");
  const std::vector<double> ends =
      phase_ends_from_genes(problem, std::span<const double>(d).last(nt));
  struct Law {
    int start;
    std::vector<double> switches;
  };
  auto laws = std::make_shared<std::vector<Law>>();
  std::string structure;
  for (int k = 0; k < nu; ++k) {
    Law law{bang_start_from_gene(d[2 * k]), {}};
    const int count = std::min(ns, switch_count_from_gene(d[2 * k + 1]));
    law.switches.assign(d.begin() + 2 * nu + k * ns, d.begin() + 2 * nu + k * ns + count);
    std::sort(law.switches.begin(), law.switches.end());
    if (k) structure += "; ";
    structure += problem.info().control_names[k] + " starts " + (law.start > 0 ? "+1" : "-1") +
                 ", " + std::to_string(count) + " switch" + (count == 1 ? "" : "es");
    laws->push_back(std::move(law));
  }
  std::vector<std::vector<Interval>> bounds;
  for (const PhaseInfo& ph : problem.info().phases) bounds.push_back(ph.control_bounds);
  OpenLoopProgram prog;
  prog.phase_end = ends;
  prog.structure = structure;
  prog.chosen.kind = ControlKind::BangBang;
  for (const Law& law : *laws) {
    prog.chosen.start_levels.push_back(law.start);
    prog.chosen.switch_times.push_back(law.switches);
  }
  // The switching times run over the whole horizon; each phase flies its own bounds.
  prog.law = [laws, bounds](int phase, double t, std::span<const double>, std::span<double> u) {
    for (std::size_t k = 0; k < laws->size(); ++k) {
      const Law& law = (*laws)[k];
      int level = law.start;
      for (double ts : law.switches)
        if (t >= ts) level = -level;
      // Finite bounds on every bang-bang control are checked when the Problem is built.
      const Interval& b = bounds[phase][k];
      u[k] = level > 0 ? b.upper : b.lower;
    }
  };
  return prog;
}

}  // namespace

int time_gene_count(const Problem& problem) {
  const std::vector<PhaseInfo>& phases = problem.info().phases;
  if (phases.size() == 1) return phases[0].duration.is_fixed() ? 0 : 1;
  return static_cast<int>(std::count_if(
      phases.begin(), phases.end(), [](const PhaseInfo& ph) { return !ph.duration.is_fixed(); }));
}

std::vector<double> phase_ends_from_genes(const Problem& problem, std::span<const double> genes) {
  const ProblemInfo& info = problem.info();
  if (static_cast<int>(genes.size()) != time_gene_count(problem))
    throw Error("problem '" + problem.id() + "': " + std::to_string(genes.size()) +
                " time genes, expected " + std::to_string(time_gene_count(problem)));
  // One phase: the gene is its final time (the seed's layout).
  if (info.phases.size() == 1)
    return {genes.empty() ? info.initial_time + info.phases[0].duration.lower : genes[0]};
  std::vector<double> ends;
  double t = info.initial_time;
  std::size_t g = 0;
  for (const PhaseInfo& ph : info.phases) {
    t += ph.duration.is_fixed() ? ph.duration.lower : std::max(0.0, genes[g++]);
    ends.push_back(t);
  }
  return ends;
}

OpenLoopProgram decode_decision(const Problem& problem, const ShootingParameterization& shooting,
                                const std::vector<double>& decision) {
  // The static parameters close every layout; the structure decodes the rest.
  const int np = problem.sizes().parameters;
  if (static_cast<int>(decision.size()) < np)
    throw Error("decision for '" + problem.id() + "' has " + std::to_string(decision.size()) +
                " values, fewer than its " + std::to_string(np) + " parameters");
  const std::vector<double> head(decision.begin(), decision.end() - np);
  OpenLoopProgram prog;
  switch (shooting.control) {
    case ControlKind::BSpline: prog = decode_bspline(problem, shooting, head); break;
    case ControlKind::BurnCoast: prog = decode_burn_coast(problem, shooting, head); break;
    case ControlKind::BangBang: prog = decode_bang_bang(problem, shooting, head); break;
    case ControlKind::None:
      throw Error("problem '" + problem.id() + "' has no control parameterization to decode",
                  "give the shooting a parameterization (ShootingOptions::parameterization)");
  }
  prog.parameters.assign(decision.end() - np, decision.end());
  return prog;
}

}  // namespace fieldguide
