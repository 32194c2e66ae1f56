#include "support/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "support/format.h"

namespace solverlab {

bool stderr_is_terminal() { return ::isatty(2) == 1; }

static double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ProgressLine::ProgressLine(std::string label, long total, bool live, double delay_seconds, Clock clock)
    : label_(std::move(label)), total_(total), weight_total_(double(total)), live_(live), delay_(delay_seconds),
      clock_(clock ? clock : Clock(steady_seconds)), start_(clock_()) {
  // The ticker draws the line from the first second and keeps it moving between reports.
  if (live_ && !clock) ticker_ = std::thread(&ProgressLine::tick, this);
}

void ProgressLine::tick() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!finished_) {
    stop_.wait_for(lock, std::chrono::milliseconds(100));
    draw();
  }
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::add_total(long n, double weight) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ += n;
  weight_total_ += weight < 0 ? double(n) : weight;
}

void ProgressLine::reserve(double weight) {
  std::lock_guard<std::mutex> lock(mutex_);
  reserved_ += weight;
  weight_total_ += weight;
}

void ProgressLine::stage(const std::string& noun, long n, double weight) {
  std::lock_guard<std::mutex> lock(mutex_);
  noun_ = noun;
  done_ = 0;
  total_ = n;
  if (reserved_ > 0 && weight > 0) {
    scale_ = reserved_ / weight;  // the stage weighs its reserve: the whole stays as it was
    reserved_ = 0;
  } else {
    scale_ = 1;
    weight_total_ += weight;
  }
  draw();
}

static std::string duration_text(double s) {
  const long whole = std::lround(s);
  if (whole < 60) return std::to_string(whole) + " s";
  return std::to_string(whole / 60) + " min " + std::to_string(whole % 60) + " s";
}

std::string ProgressLine::eta_text(double elapsed, double done, double total) {
  if (done <= 0 || total <= done) return "";
  return "ETA " + duration_text(elapsed / done * (total - done));
}

std::string ProgressLine::line(const std::string& label, long done, long total, double elapsed,
                               const std::string& now_doing, double counted_from, double weight_done,
                               double weight_total, const std::string& noun) {
  const bool weighed = weight_done >= 0 && weight_total > 0;
  const double fraction = weighed ? weight_done / weight_total : total > 0 ? double(done) / double(total) : 0;
  const long percent = std::min(100L, long(100.0 * fraction + 1e-9));
  std::string s = label + ": ";
  if (total > 0 || done > 0)
    s += std::to_string(done) + "/" + std::to_string(total) + (noun.empty() ? "" : " " + noun) + " (" +
         std::to_string(percent) + "%), ";
  s += format_fixed(elapsed, 1) + " s elapsed";
  const bool all_done = weighed ? weight_done >= weight_total * (1 - 1e-12) : done >= total;
  const std::string eta = all_done ? "" : eta_text(elapsed - counted_from, weighed ? weight_done : double(done),
                                                        weighed ? weight_total : double(total));
  if (!eta.empty()) s += ", " + eta;
  if (!now_doing.empty()) s += ": " + now_doing;
  return s;
}

// At most ten times a second (and always the last unit), and not before the delay.
void ProgressLine::draw() {
  if (!live_ || finished_) return;
  const double now = clock_();
  if (now - start_ < delay_) return;
  if (drawn_any_ && done_ < total_ && now - drawn_ < 0.1) return;
  drawn_ = now;
  drawn_any_ = true;
  std::cerr << "\r\033[K" << line(label_, done_, total_, now - start_, now_doing_, counted_from_, weight_done_, weight_total_,
                                     noun_)
            << std::flush;
}

void ProgressLine::advance(const std::string& now_doing, double weight) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  weight_done_ += weight * scale_;
  now_doing_ = now_doing;
  draw();
}

void ProgressLine::update(long done, long total, const std::string& now_doing) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  total_ = total;
  weight_done_ = double(done);
  weight_total_ = double(total);
  now_doing_ = now_doing;
  if (total == 0 || uncounted_) counted_from_ = clock_() - start_;  // until the counting starts
  uncounted_ = total == 0;
  draw();
}

ProgressReport ProgressLine::report() {
  if (!live_) return {};
  return [this](long done, long total, const std::string& now_doing) { update(done, total, now_doing); };
}

void ProgressLine::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!drawn_any_ || finished_) return;
  std::cerr << "\r\033[K" << std::flush;
  drawn_ = -INFINITY;  // redrawn at once
}

// The final line only where a line was drawn: a command done before its delay adds nothing.
void ProgressLine::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    finished_ = true;
    if (drawn_any_)
      std::cerr << "\r\033[K" << line(label_, done_, total_, clock_() - start_, "done", counted_from_, -1, -1, noun_) << "\n"
                << std::flush;
  }
  stop_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

}  // namespace solverlab
