// The journal of a Monte Carlo evaluation (LawEvaluationOptions::journal):
// a header line that fingerprints the evaluation, then one line per finished
// trial, appended and flushed as each finishes, so that a killed run resumes
// with the trials it had. Internal to the library.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fieldguide/guidance/law_evaluation.hpp"

namespace fieldguide::detail {

class TrialJournal {
 public:
  /// path empty: no journal (every call does nothing). `fingerprint` names
  /// the evaluation's inputs; `trials` is how many it has.
  TrialJournal(std::string path, std::string problem, std::string fingerprint, int trials);

  /// The trials an earlier run of the same evaluation recorded, by index
  /// (nullopt where none), after rewriting the file without a torn last
  /// line; a new or empty file gets its header. Throws Error, naming the
  /// file and line, for a journal of another evaluation or a damaged line.
  std::vector<std::optional<LawTrial>> resume() const;
  /// Records trial `index` (without its trajectories' samples).
  void append(int index, const LawTrial& trial) const;

 private:
  std::string header() const;
  void check_header(const std::string& line) const;

  std::string path_, problem_, fingerprint_;
  int trials_ = 0;
};

}  // namespace fieldguide::detail
