// Internal: progress reporting for long runs (swarm iterations, extremals,
// trials, report experiments).
#pragma once

#include <chrono>
#include <memory>
#include <ostream>
#include <string>

namespace fieldguide::app {

/// How progress is shown: a one-line bar redrawn in place on a terminal,
/// plain lines (about every tenth of the work, or every 5 s) otherwise, or
/// nothing.
enum class ProgressMode { Bar, Lines, Quiet };

/// Bar when `err` is the process's standard error and that is a terminal,
/// Lines otherwise; Quiet when `quiet`.
ProgressMode progress_mode(const std::ostream& err, bool quiet);

/// One task of `total` steps ("swarm", "extremal", ...). `update` is cheap to
/// call every step: it draws at most ten times a second.
class Progress {
 public:
  Progress(std::ostream& err, ProgressMode mode, std::string label, int total);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();

  /// `done` of total steps finished; `detail` is shown after the count
  /// (e.g. "best J -0.0951").
  void update(int done, const std::string& detail = {});
  /// Ends the bar's line (or prints the last plain line) with `detail`.
  void finish(const std::string& detail = {});

 private:
  void draw(int done, const std::string& detail, bool last);

  std::ostream& err_;
  ProgressMode mode_;
  std::string label_;
  int total_;
  int last_line_step_ = -1;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// Progress of tasks run one after another through a callback (a swarm per
/// restart): a new bar starts when the step count goes back.
class ProgressSlot {
 public:
  ProgressSlot(std::ostream& err, ProgressMode mode, std::string label)
      : err_(err), mode_(mode), label_(std::move(label)) {}
  void update(int done, int total, const std::string& detail = {});
  /// Finishes the current bar, if any.
  void close(const std::string& detail = {});

 private:
  std::ostream& err_;
  ProgressMode mode_;
  std::string label_;
  int last_ = 0;
  std::unique_ptr<Progress> bar_;
};

}  // namespace fieldguide::app
