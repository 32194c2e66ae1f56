// Progress of long work on standard error (issue 16, item 6): on a terminal one live line,
// "suite: 120/456 (26%), 12.3 s elapsed, ETA 35 s: energy", redrawn at most ten times a
// second; elsewhere (a pipe, a log file) nothing, so callers print their own one line per
// step. `quiet` silences it. The ETA assumes the remaining units take as long on average as
// the finished ones; work whose size is learnt on the way (the figures, once the tables
// exist) adds to the total as it becomes known.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace solverlab {

class ProgressLine {
 public:
  // live: draw the line (the caller decides: a terminal and not --quiet).
  ProgressLine(std::string label, long total, bool live);
  ~ProgressLine();  // ends the line: finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void add_total(long n);
  void advance(const std::string& now_doing = "");  // one unit done; thread-safe
  void finish();  // once: the final line ("...: done") and a newline, when any was drawn
  bool live() const { return live_; }

  // "ETA 35 s", "ETA 2 min 5 s", or "" before the first unit: elapsed / done per unit left.
  static std::string eta_text(double elapsed_seconds, long done, long total);
  // The line as drawn, without the carriage return.
  static std::string line(const std::string& label, long done, long total, double elapsed_seconds,
                          const std::string& now_doing);

 private:
  std::string label_;
  long total_ = 0, done_ = 0;
  bool live_ = false, finished_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), drawn_{};
};

// Standard error is a terminal (progress lines are drawn there).
bool stderr_is_terminal();

}  // namespace solverlab
