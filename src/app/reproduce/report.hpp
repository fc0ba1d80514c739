// Internal: the reproduction report's model (tables of seed value | ours |
// relative difference, figures, notes) and its JSON and HTML forms.
#pragma once

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot.hpp"

namespace fieldguide::app {

/// A row's comparison with the seed: NotCompared when the seed prints no
/// value (or the row sets no tolerance), else whether ours is within it.
enum class RowVerdict { NotCompared, Reproduced, Differs };
/// "not compared", "reproduced", "differs".
const char* to_string(RowVerdict verdict);

/// The relative tolerance a row with a seed value is held to unless it says
/// otherwise: the seed prints 4 to 6 significant digits.
inline constexpr double kRowTolerance = 1e-3;

/// One compared quantity. Numbers when both sides are numbers (the relative
/// difference is then |ours − seed| / |seed|); text otherwise (structures).
struct ReportRow {
  std::string quantity;
  double seed = NAN, ours = NAN;
  std::string seed_text, ours_text;  ///< used when the value is not a number
  std::string note;
  /// The command that gives `ours`, when it is not the table's; empty when
  /// the table's does.
  std::string command;
  /// No command gives `ours`: a library call made only here (the note names it).
  bool library_only = false;
  /// Relative difference allowed (absolute where the seed's value is 0);
  /// NaN: shown, not judged (e.g. a bound rather than a value).
  double tolerance = kRowTolerance;
  /// When finite, the row is a miss or a gap rather than a value: reproduced
  /// when ours ≤ at_most (the seed's figure or the target, whichever is
  /// larger), whatever the relative difference.
  double at_most = NAN;
  /// Relative difference, NaN when it does not apply.
  double relative_difference() const;
  /// What `tolerance` is held against: the relative difference, or |ours|
  /// where the seed's value is 0.
  double judged_difference() const;
  /// Text rows must match exactly; number rows within `tolerance`.
  RowVerdict verdict() const;
};

struct ReportTable {
  std::string caption;  ///< e.g. "Table 3.2 — maximum-energy transfer"
  std::vector<ReportRow> rows;
  /// The command (or `&&`-chain) whose output the rows are, where a row
  /// gives none of its own. Empty, with no row command: the row comes from
  /// a library call no command makes, and the row's note says which.
  std::string command;
  /// The row's command, else the table's; empty for a library-only row.
  std::string command_of(const ReportRow& row) const {
    if (row.library_only) return {};
    return row.command.empty() ? command : row.command;
  }
};

struct ReportFigure {
  std::string caption;
  RenderedFigure file;
};

/// An experiment's outcome: every compared row within its tolerance, some
/// row outside it (the reason names them and by how much), or no result.
enum class ExperimentStatus { Reproduced, Differs, Failed };
/// "reproduced", "differs", "failed".
const char* to_string(ExperimentStatus status);

/// One experiment of the seed (a section of the dissertation).
struct Experiment {
  std::string id;       ///< e.g. "3.2"
  std::string title;    ///< e.g. "Maximum-energy orbit transfer"
  std::string command;  ///< the fieldguide command that reproduces the headline numbers
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;
  ExperimentStatus status = ExperimentStatus::Reproduced;
  std::string reason;  ///< why it differs or failed (empty when reproduced)
  double seconds = 0.0;
  /// "reproduced", "differs: REASON" or "failed: REASON".
  std::string status_text() const;
};

/// Sets status and reason from the rows' verdicts (a Failed experiment stays failed).
void judge(Experiment& e);

struct Report {
  std::string generated;  ///< UTC time stamp
  std::string mode;       ///< "quick" or "full"
  std::string machine;    ///< cores, compiler
  std::vector<Experiment> experiments;
};

nlohmann::json report_json(const Report& r);
/// A self-contained page (images referenced relative to the page).
std::string report_html(const Report& r);

}  // namespace fieldguide::app
