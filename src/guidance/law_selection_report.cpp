// What select_validated_law chose and why, as text (the fit-law command
// prints it): the model, every candidate's closed-loop score, the verdict.
#include <sstream>

#include "fieldguide/guidance/law_selection.hpp"

namespace fieldguide {

namespace {

// "spline, d = 0" or "... , the published theta".
std::string candidate_name(const LawValidation& v) {
  return std::string(to_string(v.correlation)) + ", d = " + std::to_string(v.regression) +
         (v.published_theta ? ", the published theta" : "");
}

std::string verdict_line(const LawSelection& s) {
  std::ostringstream o;
  o.precision(3);
  o << "Feedback law: ";
  switch (s.status) {
    case LawSelectionStatus::Met:
    case LawSelectionStatus::NotMet:
      o << (s.met() ? "target met" : "TARGET NOT MET") << " (score " << s.best_score << " against "
        << s.target << " over " << s.validation_starts << " validation starts)";
      break;
    case LawSelectionStatus::NotValidated:
      o << "not validated in closed loop: nothing says how well it flies\n"
        << "  why         one candidate, fewer than 5 extremals, or no validation start solved";
      break;
  }
  return o.str() + "\n";
}

}  // namespace

std::string brief_report(const LawSelection& s) {
  const KrigingModel& m = s.law.model();
  std::ostringstream o;
  o << verdict_line(s) << "  model       " << to_string(m.correlation())
    << ", d = " << m.regression() << ", " << m.sites() << " sites";
  if (s.summary.merged_sites > 0) o << " (" << s.summary.merged_sites << " merged)";
  o << ", " << to_string(s.law.form()) << " law\n";
  return o.str();
}

std::string full_report(const LawSelection& s) {
  const KrigingModel& m = s.law.model();
  std::ostringstream o;
  o << brief_report(s);
  o.precision(4);
  o << "  theta      ";
  for (double t : m.theta()) o << " " << t;
  o << "\n  size        k = " << m.trend_terms() << " trend terms, nu = " << m.responses()
    << " responses, M = " << m.prediction_memory_bytes() / 1024.0 << " kB; fit "
    << s.summary.seconds << " s\n";
  if (s.law.form() == LawForm::SwitchTimes)
    o << "  arcs        " << s.law.arcs().size()
      << " (the model predicts t_go, one more per arc the time to its switch)\n";
  o.precision(3);
  for (const LawValidation& v : s.candidates)
    o << "  candidate   " << candidate_name(v) << ": score " << v.score << "\n";
  for (const std::string& w : s.summary.warnings) o << "warning: " << w << "\n";
  return o.str();
}

}  // namespace fieldguide
