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

/// One compared quantity. Numbers when both sides are numbers (the relative
/// difference is then |ours − seed| / |seed|); text otherwise (structures).
struct ReportRow {
  std::string quantity;
  double seed = NAN, ours = NAN;
  std::string seed_text, ours_text;  ///< used when the value is not a number
  std::string note;
  /// Relative difference, NaN when it does not apply.
  double relative_difference() const;
};

struct ReportTable {
  std::string caption;  ///< e.g. "Table 3.2 — maximum-energy transfer"
  std::vector<ReportRow> rows;
};

struct ReportFigure {
  std::string caption;
  RenderedFigure file;
};

/// One experiment of the seed (a section of the dissertation).
struct Experiment {
  std::string id;       ///< e.g. "3.2"
  std::string title;    ///< e.g. "Maximum-energy orbit transfer"
  std::string command;  ///< the fieldguide command that reproduces the headline numbers
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;
  std::string status = "ok";  ///< "ok", or "failed: why"
  double seconds = 0.0;
};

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
