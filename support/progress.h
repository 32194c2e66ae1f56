// Progress of long work on standard error: on a terminal one live line,
// "suite: 120/456 (26%), 12.3 s elapsed, ETA 35 s: energy", redrawn at most ten times a
// second; elsewhere (a pipe, a log file) nothing, so callers print their own one line per
// step. `quiet` silences it. The ETA assumes the remaining units take as long on average as
// the finished ones, by their weights (the suite's cases: their recorded seconds). Work in
// stages ("cases", then "figures") counts each stage on its own ("12/23 figures"), and the
// percentage and ETA are of the whole, by weight: a stage whose size is learnt on the way
// (the figures, once the tables exist) is reserved at the start by its expected weight, so
// the whole is known before the work starts and the percentage never falls.
// The single commands (run, converge, stability, cheapest) draw the line only once their
// work has taken `delay_seconds` (command_progress_delay), so a quick command's terminal
// shows its results and nothing else; a ticker thread keeps it moving through a long
// stretch without reports (the truth's reference run, one long run; the suite's first case,
// which is its longest). Work before the
// counting starts (update with total 0: "the truth") is left out of the ETA.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace solverlab {

// How long a single command works silently before its progress line appears.
inline constexpr double command_progress_delay = 2.0;

// What a long computation reports as it goes (experiments/metrics take one, empty by
// default): units done of the total known so far, and what it is doing now.
using ProgressReport = std::function<void(long done, long total, const std::string& now_doing)>;

class ProgressLine {
 public:
  // Monotonic seconds; injectable so that the delay is tested without sleeping.
  using Clock = std::function<double()>;
  // live: draw the line (the caller decides: a terminal and not --quiet). Nothing is drawn
  // before delay_seconds have passed since construction. With a delay and the real clock
  // the ticker runs.
  ProgressLine(std::string label, long total, bool live, double delay_seconds = 0, Clock clock = {});
  ~ProgressLine();  // ends the line: finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Units may weigh differently (the suite's cases: their recorded seconds), so that the
  // ETA is right when the long ones run first; by default a unit weighs 1.
  void add_total(long n, double weight = -1);  // weight: of all n together (-1: n)
  // A stage to come, of `weight` in all, whose units are not known yet (they come with stage()).
  void reserve(double weight);
  // The next stage: n units called `noun`, of `weight` together; counted from 0 on their own.
  // A reserve made for it is what they weigh, whatever `weight` says (the whole is unchanged).
  void stage(const std::string& noun, long n, double weight);
  void advance(const std::string& now_doing = "", double weight = 1);  // one unit done; thread-safe
  // done of total units, replacing the counts (for work measured in steps or runs);
  // total 0: work not counted yet, shown as elapsed time and now_doing, left out of the ETA.
  void update(long done, long total, const std::string& now_doing = "");
  // update() as a ProgressReport, for the metrics; empty when not live (no cost).
  ProgressReport report();
  // Erases the drawn line, so that the caller's own line (a result on a terminal stdout)
  // starts at the margin; the next update or advance draws it again.
  void clear();
  void finish();  // once: the final line ("...: done") and a newline, when any was drawn
  bool live() const { return live_; }

  // "ETA 35 s", "ETA 2 min 5 s", or "" before the first unit: elapsed / done per unit left
  // (done and total counted in units, or in their weights).
  static std::string eta_text(double elapsed_seconds, double done, double total);
  // The line as drawn, without the carriage return; the ETA from the time since
  // counted_from (the end of the uncounted work), by the weights done and in all (by the
  // counts when they are not given).
  // The percentage is by weight when the weights are given. `noun`: the stage's units.
  static std::string line(const std::string& label, long done, long total, double elapsed_seconds,
                          const std::string& now_doing, double counted_from = 0, double weight_done = -1,
                          double weight_total = -1, const std::string& noun = "");

 private:
  void draw();  // with mutex_ held
  void tick();  // the ticker thread: draw() every 0.1 s until finish()

  std::string label_, now_doing_, noun_;
  long total_ = 0, done_ = 0;
  double weight_total_ = 0, weight_done_ = 0;
  double reserved_ = 0, scale_ = 1;  // a stage's reserve; what one unit of weight of the stage weighs
  bool live_ = false, finished_ = false, drawn_any_ = false, uncounted_ = false;
  double delay_ = 0;
  Clock clock_;
  double start_ = 0, drawn_ = 0, counted_from_ = 0;  // counted_from_: since start_
  std::mutex mutex_;
  std::condition_variable stop_;
  std::thread ticker_;  // last: started once the rest is initialised
};

// Standard error is a terminal (progress lines are drawn there).
bool stderr_is_terminal();

}  // namespace solverlab
