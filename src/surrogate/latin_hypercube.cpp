#include "fieldguide/surrogate/latin_hypercube.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

void LhsOptions::validate() const {
  if (points < 1) throw Error("LHS: points must be at least 1");
  if (dims < 1) throw Error("LHS: dims must be at least 1");
  if (candidates < 1) throw Error("LHS: candidates must be at least 1");
  if (exchange_sweeps < 0) throw Error("LHS: exchange_sweeps must be non-negative");
}

namespace {

Design draw(const LhsOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Design d{o.points, o.dims, std::vector<double>(static_cast<std::size_t>(o.points) * o.dims)};
  std::vector<int> perm(o.points);
  for (int k = 0; k < o.dims; ++k) {
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int i = 0; i < o.points; ++i) {
      const double offset = o.position == StratumPosition::Random ? U(rng) : 0.5;
      d.at(i, k) = (perm[i] + offset) / o.points;  // Eq. (4.50)
    }
  }
  return d;
}

double dist2(const Design& d, int i, int j) {
  double s = 0.0;
  for (int k = 0; k < d.dims; ++k) {
    const double t = d.at(i, k) - d.at(j, k);
    s += t * t;
  }
  return s;
}

// Minimum squared distance and how many pairs attain it (ties broken by count).
std::pair<double, int> criterion(const Design& d) {
  double best = kInf;
  int count = 0;
  for (int i = 0; i < d.points; ++i)
    for (int j = i + 1; j < d.points; ++j) {
      const double s = dist2(d, i, j);
      if (s < best - 1e-15) {
        best = s;
        count = 1;
      } else if (std::abs(s - best) <= 1e-15) {
        ++count;
      }
    }
  return {best, count};
}

bool improves(std::pair<double, int> a, std::pair<double, int> b) {
  return a.first > b.first + 1e-15 || (std::abs(a.first - b.first) <= 1e-15 && a.second < b.second);
}

}  // namespace

Design latin_hypercube(const LhsOptions& options) {
  options.validate();
  std::mt19937_64 rng(options.seed);
  return draw(options, rng);
}

Design maximin_latin_hypercube(const LhsOptions& options) {
  options.validate();
  std::mt19937_64 rng(options.seed);
  Design best = draw(options, rng);
  auto best_c = criterion(best);
  for (int c = 1; c < options.candidates; ++c) {
    Design d = draw(options, rng);
    const auto dc = criterion(d);
    if (improves(dc, best_c)) best = std::move(d), best_c = dc;
  }
  // Exchange search: swap one coordinate between two points (the Latin
  // property survives any such swap); keep a swap when the criterion improves.
  if (best.points > 2)
    for (int sweep = 0; sweep < options.exchange_sweeps; ++sweep) {
      bool changed = false;
      for (int i = 0; i < best.points; ++i)
        for (int j = i + 1; j < best.points; ++j)
          for (int k = 0; k < best.dims; ++k) {
            std::swap(best.at(i, k), best.at(j, k));
            const auto c = criterion(best);
            if (improves(c, best_c)) {
              best_c = c;
              changed = true;
            } else {
              std::swap(best.at(i, k), best.at(j, k));
            }
          }
      if (!changed) break;
    }
  return best;
}

double min_distance(const Design& design) {
  if (design.points < 2) return kInf;
  return std::sqrt(criterion(design).first);
}

std::vector<double> scale_to_box(const Design& design, std::span<const Interval> box) {
  if (static_cast<int>(box.size()) != design.dims)
    throw Error("LHS: the box has " + std::to_string(box.size()) + " intervals, the design " +
                std::to_string(design.dims) + " dimensions");
  std::vector<double> out(design.x.size());
  for (int i = 0; i < design.points; ++i)
    for (int k = 0; k < design.dims; ++k)
      out[i * design.dims + k] = box[k].lower + design.at(i, k) * (box[k].upper - box[k].lower);
  return out;
}

}  // namespace fieldguide
