// A Monte Carlo trial as one line of text, for trials flown by workers in
// other processes (LawEvaluationOptions::workers): everything evaluate_law
// and its on_trial callback see of a trial, trajectories included, so that a
// trial flown elsewhere is the trial flown here. Doubles survive exactly.
//
// The line is a JSON object of the scalars, then for each trajectory column
// a tab and the column's bytes in base64. A closed-loop flight has thousands
// of samples, and JSON numbers (or one JSON string of them all) cost
// milliseconds to write and read, a few per cent of a flight; raw bytes cost
// a tenth of that. The ranks of one build share the byte order of a double.
// Internal to the library.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "fieldguide/guidance/law_evaluation.hpp"

namespace fieldguide::detail {

/// The trial as one line (no '\n').
std::string law_trial_line(const LawTrial& trial);
/// The trial `law_trial_line` wrote. Throws Error when the line is damaged.
LawTrial law_trial_from_line(std::string_view line);

/// The trial without its trajectories' samples, as a journal keeps it
/// (LawEvaluationOptions::journal), and back: the trial read has
/// `resumed` set and empty trajectories.
nlohmann::json law_trial_record(const LawTrial& trial);
LawTrial law_trial_from_record(const nlohmann::json& record);

}  // namespace fieldguide::detail
