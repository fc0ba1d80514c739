// A field of extremals as text (the field command prints it): how many were
// solved and how, the spread of their answers, and each failure's reason.
#include <algorithm>
#include <sstream>

#include "fieldguide/guidance/extremal_field.hpp"

namespace fieldguide {

namespace {

// At most this many failures are listed one per line; the rest are counted.
constexpr int kFailuresListed = 5;

// The method in words (to_string gives the command line's name).
const char* method_words(ExtremalMethod m) {
  switch (m) {
    case ExtremalMethod::Collocation: return "Gauss collocation";
    case ExtremalMethod::Indirect: return "indirect shooting";
  }
  return "?";
}

void spread_lines(const ExtremalField& f, std::ostringstream& o) {
  double tf_lo = kInf, tf_hi = -kInf, j_lo = kInf, j_hi = -kInf;
  for (const Extremal& e : f.extremals) {
    if (!e.ok()) continue;
    tf_lo = std::min(tf_lo, e.final_time);
    tf_hi = std::max(tf_hi, e.final_time);
    j_lo = std::min(j_lo, e.objective);
    j_hi = std::max(j_hi, e.objective);
  }
  if (tf_lo > tf_hi) return;  // nothing solved
  o.precision(6);
  o << "  final time  " << tf_lo << " to " << tf_hi << "\n"
    << "  objective   " << j_lo << " to " << j_hi << " (minimized J)\n";
}

}  // namespace

std::string brief_report(const ExtremalField& f) {
  const int n = static_cast<int>(f.extremals.size()), failed = f.failed();
  std::ostringstream o;
  o << "Field of extremals: " << n - failed << " of " << n << " solved by "
    << method_words(f.method) << ", " << failed << " failed";
  if (f.resumed > 0) o << " (" << f.resumed << " read back from the file)";
  o << "\n";
  spread_lines(f, o);
  int listed = 0;
  for (const Extremal& e : f.extremals) {
    if (e.ok()) continue;
    if (listed++ == kFailuresListed) break;
    o << "  failed      #" << e.index << " " << to_string(e.status) << ": " << e.detail << " (from "
      << e.start << ")\n";
  }
  if (failed > kFailuresListed) o << "  ...         and " << failed - kFailuresListed << " more\n";
  if (failed > 0)
    o << "warning: " << failed << " extremal(s) failed: a law is fitted on the solved ones only, "
      << "so their part of the box has fewer sites\n";
  return o.str();
}

}  // namespace fieldguide
