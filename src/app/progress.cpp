#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace fieldguide::app {

ProgressMode progress_mode(const std::ostream& err, bool quiet) {
  if (quiet) return ProgressMode::Quiet;
  if (&err == &std::cerr && ::isatty(STDERR_FILENO)) return ProgressMode::Bar;
  return ProgressMode::Lines;
}

Progress::Progress(std::ostream& err, ProgressMode mode, std::string label, int total)
    : err_(err),
      mode_(mode),
      label_(std::move(label)),
      total_(std::max(1, total)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  // A bar left mid-line would glue the next message to it.
  if (!finished_ && mode_ == ProgressMode::Bar && last_line_step_ >= 0) err_ << "\n";
}

namespace {
std::string format_seconds(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%d min %02d s", int(s) / 60, int(s) % 60);
  else
    std::snprintf(b, sizeof b, "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return b;
}
}  // namespace

void Progress::update(int done, const std::string& detail) {
  if (mode_ == ProgressMode::Quiet || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (mode_ == ProgressMode::Bar) {
    if (since < 0.1 && done < total_ && last_line_step_ >= 0) return;
  } else {
    // Plain lines: each tenth of the work, or every 5 s on slow steps.
    const int every = std::max(1, total_ / 10);
    const bool tenth = done / every != last_line_step_ / every || last_line_step_ < 0;
    if (!tenth && since < 5.0) return;
    if (done == last_line_step_) return;
  }
  last_draw_ = now;
  draw(done, detail, false);
  last_line_step_ = done;
}

void Progress::finish(const std::string& detail) {
  if (mode_ == ProgressMode::Quiet || finished_) return;
  draw(total_, detail, true);
  finished_ = true;
}

void Progress::draw(int done, const std::string& detail, bool last) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta;
  if (last)
    eta = "done in " + format_seconds(elapsed);
  else if (done > 0)
    eta = "ETA " + format_seconds(elapsed * (total_ - done) / done);
  char count[64];
  std::snprintf(count, sizeof count, "%d/%d", done, total_);
  const std::string tail =
      std::string(count) + (detail.empty() ? "" : "  " + detail) + (eta.empty() ? "" : "  " + eta);
  if (mode_ == ProgressMode::Bar) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(std::lround(kWidth * double(done) / total_));
    err_ << "\r\x1b[K  " << label_ << " [" << std::string(std::clamp(filled, 0, kWidth), '#')
         << std::string(kWidth - std::clamp(filled, 0, kWidth), '.') << "] " << tail;
    if (last) err_ << "\n";
    err_.flush();
  } else {
    err_ << "  " << label_ << " " << tail << "\n";
  }
}

void ProgressSlot::update(int done, int total, const std::string& detail) {
  if (!bar_ || done < last_) bar_ = std::make_unique<Progress>(err_, mode_, label_, total);
  last_ = done;
  if (done >= total)
    close(detail);
  else
    bar_->update(done, detail);
}

void ProgressSlot::close(const std::string& detail) {
  if (bar_) bar_->finish(detail);
  bar_.reset();
  last_ = 0;
}

}  // namespace fieldguide::app
