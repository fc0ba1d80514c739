// Internal: what the reproduction experiments share: the run context, table
// rows from the seed's reference figures, and figures from trajectories.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "fieldguide/app/problem_registry.hpp"
#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace fieldguide::app {

struct ReproduceContext {
  std::filesystem::path dir;        ///< report folder (figures, fields and laws go in it too)
  const ProblemRegistry& problems;  ///< the commands' problems, which the experiments run on
  bool full = false;                ///< the seed's full settings and statistics
  int threads = 2;                  ///< swarm threads (results do not depend on it)
  std::ostream& err;                ///< progress
  ProgressMode mode;
};

/// One experiment of the report: id as the seed's section, and how to run it.
struct ExperimentEntry {
  std::string id, title;
  std::function<Experiment(const ReproduceContext&)> run;
};

/// Every experiment, in the seed's order (open loop, then guidance).
std::vector<ExperimentEntry> open_loop_experiments();
std::vector<ExperimentEntry> guidance_experiments();

/// The seed's printed value for `key` (seed::published_figure), NaN when absent.
double seed_value(const Problem& problem, const std::string& key);
/// "Table 3.2" etc. for a reference key, empty when absent.
std::string seed_source(const Problem& problem, const std::string& key);

ReportRow number_row(std::string quantity, double seed, double ours, std::string note = {});
/// The row with its own tolerance (NaN: shown, not judged).
ReportRow with_tolerance(ReportRow row, double tolerance);
/// The row judged as a miss or gap: reproduced when ours ≤ max(seed, floor).
ReportRow no_worse_than(ReportRow row, double floor);
/// A swarm's answer against the seed's best: near-optimal, not exact.
inline constexpr double kSwarmRowTolerance = 1e-2;
ReportRow text_row(std::string quantity, std::string seed, std::string ours, std::string note = {});

/// A trajectory column by name: "t", a state or a control name.
std::vector<double> column(const Trajectory& trajectory, const std::string& name);
/// y(name) against x(name) as a series.
Series trajectory_series(const Trajectory& trajectory, const std::string& x, const std::string& y,
                         std::string label, std::string style = "lines");
/// Polar (r, θ) states drawn in the plane: x = r cos θ, y = r sin θ.
Series polar_series(const Trajectory& trajectory, const std::string& r, const std::string& theta,
                    std::string label);

/// Renders the figure into the report folder and appends it to the experiment.
void add_figure(Experiment& experiment, const ReproduceContext& context, Figure figure,
                std::string caption);

/// Max |v_i|.
double max_abs_of(const std::vector<double>& v);

}  // namespace fieldguide::app
