// Internal: shared output helpers for the subcommands.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fieldguide/core/io.hpp"
#include "fieldguide/surrogate/kriging.hpp"
#include "fieldguide/transcribe/saddle_point_check.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide::app {

/// JSON object with the outcome of a simulation (keys documented in docs/cli.md).
nlohmann::json simulation_json(const Problem& problem, const SimulationResult& r);
/// A saddle-point check as `solve`'s game methods write it (docs/cli.md).
nlohmann::json saddle_point_check_json(const SaddlePointCheck& check);
/// Writes pretty JSON atomically.
void write_json(const std::string& path, const nlohmann::json& j);
/// A whole file as text; throws Error naming the path when it cannot be read.
std::string read_text_file(const std::string& path);
/// Mean wall time of one allocation-free model.predict at x over `reps` calls
/// (the seed's t_pred).
double predict_seconds(const KrigingModel& model, std::span<const double> x, int reps = 2000);
/// Max |Ψ_i|.
double max_abs(const std::vector<double>& v);
/// A tolerance as people write it: 1e-3 for 0.001, 2.5e-4 for 0.00025
/// (messages and labels name the target the way the docs do).
std::string exponent_text(double v);

}  // namespace fieldguide::app
