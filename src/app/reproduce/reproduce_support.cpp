#include "reproduce_support.hpp"

#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::app {

double seed_value(const Problem& problem, const std::string& key) {
  const auto f = seed::published_figure(problem.id(), key);
  return f ? f->value : NAN;
}

std::string seed_source(const Problem& problem, const std::string& key) {
  const auto f = seed::published_figure(problem.id(), key);
  return f ? f->where : std::string();
}

ReportRow number_row(std::string quantity, double seed, double ours, std::string note) {
  ReportRow r;
  r.quantity = std::move(quantity);
  r.seed = seed;
  r.ours = ours;
  r.note = std::move(note);
  return r;
}

ReportRow with_tolerance(ReportRow row, double tolerance) {
  row.tolerance = tolerance;
  return row;
}

ReportRow no_worse_than(ReportRow row, double floor) {
  row.at_most = std::isfinite(row.seed) ? std::max(row.seed, floor) : floor;
  return row;
}

ReportRow text_row(std::string quantity, std::string seed, std::string ours, std::string note) {
  ReportRow r;
  r.quantity = std::move(quantity);
  r.seed_text = seed.empty() ? "—" : std::move(seed);
  r.ours_text = ours.empty() ? "—" : std::move(ours);
  r.note = std::move(note);
  return r;
}

std::vector<double> column(const Trajectory& t, const std::string& name) {
  std::vector<double> v(t.size());
  if (name == "t") return t.times();
  const auto& sn = t.state_names();
  const auto& cn = t.control_names();
  if (auto it = std::find(sn.begin(), sn.end(), name); it != sn.end()) {
    const auto k = it - sn.begin();
    for (std::size_t i = 0; i < t.size(); ++i) v[i] = t.state(i)[k];
    return v;
  }
  if (auto it = std::find(cn.begin(), cn.end(), name); it != cn.end()) {
    const auto k = it - cn.begin();
    for (std::size_t i = 0; i < t.size(); ++i) v[i] = t.control(i)[k];
    return v;
  }
  throw Error("the trajectory has no column '" + name + "'");
}

Series trajectory_series(const Trajectory& t, const std::string& x, const std::string& y,
                         std::string label, std::string style) {
  return {std::move(label), column(t, x), column(t, y), {}, std::move(style)};
}

Series polar_series(const Trajectory& t, const std::string& r, const std::string& theta,
                    std::string label) {
  const auto R = column(t, r), Th = column(t, theta);
  Series s{std::move(label), {}, {}, {}, "lines"};
  for (std::size_t i = 0; i < R.size(); ++i) {
    s.x.push_back(R[i] * std::cos(Th[i]));
    s.y.push_back(R[i] * std::sin(Th[i]));
  }
  return s;
}

void add_figure(Experiment& e, const ReproduceContext& c, Figure f, std::string caption) {
  std::string stem = "fig-" + e.id + "-" + f.name;
  std::replace(stem.begin(), stem.end(), '.', '_');
  f.name = stem;
  e.figures.push_back({std::move(caption), render_figure(f, c.dir)});
}

double max_abs_of(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace fieldguide::app
