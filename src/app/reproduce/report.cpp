#include "report.hpp"

#include <cstdio>
#include <sstream>

namespace fieldguide::app {

double ReportRow::relative_difference() const {
  if (!std::isfinite(seed) || !std::isfinite(ours) || seed == 0.0) return NAN;
  return std::abs(ours - seed) / std::abs(seed);
}

double ReportRow::judged_difference() const {
  return seed == 0.0 ? std::abs(ours) : relative_difference();
}

const char* to_string(RowVerdict verdict) {
  switch (verdict) {
    case RowVerdict::NotCompared: return "not compared";
    case RowVerdict::Reproduced: return "reproduced";
    case RowVerdict::Differs: return "differs";
  }
  return "unknown";
}

const char* to_string(ExperimentStatus status) {
  switch (status) {
    case ExperimentStatus::Reproduced: return "reproduced";
    case ExperimentStatus::Differs: return "differs";
    case ExperimentStatus::Failed: return "failed";
  }
  return "unknown";
}

RowVerdict ReportRow::verdict() const {
  if (!seed_text.empty() || !ours_text.empty()) {
    if (seed_text.empty() || seed_text == "—" || !std::isfinite(tolerance))
      return RowVerdict::NotCompared;
    return seed_text == ours_text ? RowVerdict::Reproduced : RowVerdict::Differs;
  }
  if (std::isfinite(at_most))
    return std::isfinite(ours) && ours <= at_most ? RowVerdict::Reproduced : RowVerdict::Differs;
  if (!std::isfinite(seed) || !std::isfinite(tolerance)) return RowVerdict::NotCompared;
  if (!std::isfinite(ours)) return RowVerdict::Differs;
  return judged_difference() <= tolerance ? RowVerdict::Reproduced : RowVerdict::Differs;
}

std::string Experiment::status_text() const {
  return std::string(to_string(status)) + (reason.empty() ? "" : ": " + reason);
}

void judge(Experiment& e) {
  if (e.status == ExperimentStatus::Failed) return;
  std::string reason;
  int differing = 0;
  for (const ReportTable& t : e.tables)
    for (const ReportRow& row : t.rows) {
      if (row.verdict() != RowVerdict::Differs) continue;
      if (++differing > 3) continue;  // the first three name it; the count says the rest
      char b[160];
      if (std::isfinite(row.at_most))
        std::snprintf(b, sizeof b, "%.3g, more than %.3g", row.ours, row.at_most);
      else if (row.seed_text.empty() && row.ours_text.empty())
        std::snprintf(b, sizeof b, "%.6g against %.6g (%s %.2g > %.2g)", row.ours, row.seed,
                      row.seed == 0.0 ? "difference" : "relative", row.judged_difference(),
                      row.tolerance);
      else
        std::snprintf(b, sizeof b, "'%s' against '%s'", row.ours_text.c_str(),
                      row.seed_text.c_str());
      reason += (reason.empty() ? "" : "; ") + row.quantity + " " + b;
    }
  if (differing > 3) reason += "; " + std::to_string(differing - 3) + " more rows";
  e.status = differing ? ExperimentStatus::Differs : ExperimentStatus::Reproduced;
  e.reason = reason;
}

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string cell(double v, const std::string& text) {
  if (!text.empty()) return escape(text);
  if (!std::isfinite(v)) return "—";
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string percent(double rel) {
  if (!std::isfinite(rel)) return "—";
  char b[40];
  std::snprintf(b, sizeof b, "%.3g %%", 100.0 * rel);
  return b;
}

}  // namespace

nlohmann::json report_json(const Report& r) {
  nlohmann::json ex = nlohmann::json::array();
  for (const Experiment& e : r.experiments) {
    nlohmann::json tables = nlohmann::json::array(), figures = nlohmann::json::array();
    for (const ReportTable& t : e.tables) {
      nlohmann::json rows = nlohmann::json::array();
      for (const ReportRow& row : t.rows) {
        nlohmann::json j = {{"quantity", row.quantity},
                            {"seed", row.seed_text.empty() ? number_or_null(row.seed)
                                                           : nlohmann::json(row.seed_text)},
                            {"ours", row.ours_text.empty() ? number_or_null(row.ours)
                                                           : nlohmann::json(row.ours_text)},
                            {"relative_difference", number_or_null(row.relative_difference())},
                            {"tolerance", number_or_null(row.tolerance)},
                            {"at_most", number_or_null(row.at_most)},
                            {"verdict", to_string(row.verdict())}};
        if (!row.note.empty()) j["note"] = row.note;
        const std::string command = t.command_of(row);
        // null: no command gives this number (the note says which call does).
        j["command"] = command.empty() ? nlohmann::json(nullptr) : nlohmann::json(command);
        rows.push_back(j);
      }
      tables.push_back({{"caption", t.caption}, {"command", t.command}, {"rows", rows}});
    }
    for (const ReportFigure& f : e.figures)
      figures.push_back({{"caption", f.caption},
                         {"png", f.file.png},
                         {"svg", f.file.svg},
                         {"ok", f.file.ok},
                         {"message", f.file.message}});
    ex.push_back({{"id", e.id},
                  {"title", e.title},
                  {"command", e.command},
                  {"status", to_string(e.status)},
                  {"reason", e.reason},
                  {"seconds", e.seconds},
                  {"tables", tables},
                  {"figures", figures},
                  {"notes", e.notes}});
  }
  return {{"generator", "fieldguide reproduce"},
          {"generated", r.generated},
          {"mode", r.mode},
          {"machine", r.machine},
          {"experiments", ex}};
}

std::string report_html(const Report& r) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>fieldguide reproduction report</title>\n<style>\n"
    << "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;"
       "color:#222}\n"
    << "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
    << "th,td{border:1px solid #bbb;padding:0.25em 0.6em;text-align:right}\n"
    << "th{background:#eee}td.q,th.q,td.n{text-align:left}\n"
    << "figure{display:inline-block;margin:0.5em;width:480px;vertical-align:top}\n"
    << "figure img{width:100%;border:1px solid #ddd}\n"
    << "figcaption{font-size:0.9em}\n.failed{color:#a00}\ncode{background:#f4f4f4}\n"
    << "</style>\n</head>\n<body>\n<h1>fieldguide: reproduction of the seed's results</h1>\n"
    << "<p>Generated " << escape(r.generated) << " (" << escape(r.mode) << " set) on "
    << escape(r.machine)
    << ". Each table gives the seed's printed value, ours, their relative "
       "difference and the verdict against the row's tolerance (relative; absolute where "
       "the seed's value is 0). Figures link to their SVG.</p>\n";
  h << "<h2>Contents</h2>\n<table id=\"summary\">\n<tr><th class=\"q\">section</th>"
       "<th class=\"q\">experiment</th><th>tables</th><th>figures</th><th>seconds</th>"
       "<th class=\"q\">status</th></tr>\n";
  for (const Experiment& e : r.experiments) {
    char s[32];
    std::snprintf(s, sizeof s, "%.1f", e.seconds);
    h << "<tr><td class=\"q\"><a href=\"#x" << escape(e.id) << "\">" << escape(e.id)
      << "</a></td><td class=\"q\">" << escape(e.title) << "</td><td>" << e.tables.size()
      << "</td><td>" << e.figures.size() << "</td><td>" << s << "</td><td class=\"q"
      << (e.status == ExperimentStatus::Reproduced ? "" : " failed") << "\">"
      << escape(e.status_text()) << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const Experiment& e : r.experiments) {
    h << "<section id=\"x" << escape(e.id) << "\">\n<h2>" << escape(e.id) << " " << escape(e.title)
      << "</h2>\n";
    if (!e.command.empty()) h << "<p>Command: <code>" << escape(e.command) << "</code></p>\n";
    if (e.status != ExperimentStatus::Reproduced)
      h << "<p class=\"failed\">" << escape(e.status_text()) << "</p>\n";
    for (const ReportTable& t : e.tables) {
      if (!t.command.empty() && t.command != e.command)
        h << "<p>Command for the table below: <code>" << escape(t.command) << "</code></p>\n";
      h << "<table class=\"result\">\n<caption>" << escape(t.caption) << "</caption>\n"
        << "<tr><th class=\"q\">quantity</th><th>seed</th><th>ours</th><th>rel. diff.</th>"
           "<th>tolerance</th><th class=\"q\">verdict</th><th class=\"q\">note</th></tr>\n";
      for (const ReportRow& row : t.rows)
        h << "<tr><td class=\"q\">" << escape(row.quantity) << "</td><td>"
          << cell(row.seed, row.seed_text) << "</td><td>" << cell(row.ours, row.ours_text)
          << "</td><td>" << percent(row.relative_difference()) << "</td><td>"
          << cell(row.verdict() == RowVerdict::NotCompared ? NAN : row.tolerance, {})
          << "</td><td class=\"q" << (row.verdict() == RowVerdict::Differs ? " failed" : "")
          << "\">" << to_string(row.verdict()) << "</td><td class=\"n\">" << escape(row.note)
          << (row.library_only      ? "<br>(no command gives this row)"
              : row.command.empty() ? ""
                                    : "<br><code>" + escape(row.command) + "</code>")
          << "</td></tr>\n";
      h << "</table>\n";
    }
    for (const ReportFigure& f : e.figures) {
      if (f.file.ok)
        h << "<figure><a href=\"" << escape(f.file.svg) << "\"><img src=\"" << escape(f.file.png)
          << "\" alt=\"" << escape(f.caption) << "\"></a><figcaption>" << escape(f.caption)
          << "</figcaption></figure>\n";
      else
        h << "<p class=\"failed\">figure '" << escape(f.caption)
          << "' missing: " << escape(f.file.message) << "</p>\n";
    }
    if (!e.notes.empty()) {
      h << "<ul class=\"notes\">\n";
      for (const auto& n : e.notes) h << "<li>" << escape(n) << "</li>\n";
      h << "</ul>\n";
    }
    h << "</section>\n";
  }
  // Marks the page once loaded, so a headless browser (tests/render_report.sh)
  // can tell that every image decoded and count the tables.
  h << "<script>\nwindow.addEventListener('load', function () {\n"
       "  var imgs = Array.prototype.slice.call(document.images);\n"
       "  var broken = imgs.filter(function (i) { return !i.complete || i.naturalWidth === 0; "
       "});\n"
       "  document.body.setAttribute('data-images', imgs.length);\n"
       "  document.body.setAttribute('data-broken', broken.length);\n"
       "  document.body.setAttribute('data-tables', document.querySelectorAll('table').length);\n"
       "  document.body.setAttribute('data-loaded', 'yes');\n"
       "});\n</script>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace fieldguide::app
