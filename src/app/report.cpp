#include "report.hpp"

#include <cstdio>
#include <sstream>

namespace fieldguide::app {

double ReportRow::relative_difference() const {
  if (!std::isfinite(seed) || !std::isfinite(ours) || seed == 0.0) return NAN;
  return std::abs(ours - seed) / std::abs(seed);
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
                            {"relative_difference", number_or_null(row.relative_difference())}};
        if (!row.note.empty()) j["note"] = row.note;
        rows.push_back(j);
      }
      tables.push_back({{"caption", t.caption}, {"rows", rows}});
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
                  {"status", e.status},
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
    << ". Each table gives the seed's printed value, ours, and their relative "
       "difference. Figures link to their SVG.</p>\n";
  h << "<h2>Contents</h2>\n<table id=\"summary\">\n<tr><th class=\"q\">section</th>"
       "<th class=\"q\">experiment</th><th>tables</th><th>figures</th><th>seconds</th>"
       "<th class=\"q\">status</th></tr>\n";
  for (const Experiment& e : r.experiments) {
    char s[32];
    std::snprintf(s, sizeof s, "%.1f", e.seconds);
    h << "<tr><td class=\"q\"><a href=\"#x" << escape(e.id) << "\">" << escape(e.id)
      << "</a></td><td class=\"q\">" << escape(e.title) << "</td><td>" << e.tables.size()
      << "</td><td>" << e.figures.size() << "</td><td>" << s << "</td><td class=\"q"
      << (e.status == "ok" ? "" : " failed") << "\">" << escape(e.status) << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const Experiment& e : r.experiments) {
    h << "<section id=\"x" << escape(e.id) << "\">\n<h2>" << escape(e.id) << " " << escape(e.title)
      << "</h2>\n";
    if (!e.command.empty()) h << "<p>Command: <code>" << escape(e.command) << "</code></p>\n";
    if (e.status != "ok") h << "<p class=\"failed\">" << escape(e.status) << "</p>\n";
    for (const ReportTable& t : e.tables) {
      h << "<table class=\"result\">\n<caption>" << escape(t.caption) << "</caption>\n"
        << "<tr><th class=\"q\">quantity</th><th>seed</th><th>ours</th><th>rel. diff.</th>"
           "<th class=\"q\">note</th></tr>\n";
      for (const ReportRow& row : t.rows)
        h << "<tr><td class=\"q\">" << escape(row.quantity) << "</td><td>"
          << cell(row.seed, row.seed_text) << "</td><td>" << cell(row.ours, row.ours_text)
          << "</td><td>" << percent(row.relative_difference()) << "</td><td class=\"n\">"
          << escape(row.note) << "</td></tr>\n";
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
