#include "support/progress.h"

#include <unistd.h>

#include <cmath>
#include <iostream>

#include "support/format.h"

namespace solverlab {

bool stderr_is_terminal() { return ::isatty(2) == 1; }

ProgressLine::ProgressLine(std::string label, long total, bool live)
    : label_(std::move(label)), total_(total), live_(live) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::add_total(long n) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ += n;
}

static std::string duration_text(double s) {
  const long whole = std::lround(s);
  if (whole < 60) return std::to_string(whole) + " s";
  return std::to_string(whole / 60) + " min " + std::to_string(whole % 60) + " s";
}

std::string ProgressLine::eta_text(double elapsed, long done, long total) {
  if (done <= 0 || total <= done) return "";
  return "ETA " + duration_text(elapsed / double(done) * double(total - done));
}

std::string ProgressLine::line(const std::string& label, long done, long total, double elapsed,
                               const std::string& now_doing) {
  const long percent = total > 0 ? long(100.0 * double(done) / double(total)) : 0;
  std::string s = label + ": " + std::to_string(done) + "/" + std::to_string(total) + " (" +
                  std::to_string(percent) + "%), " + format_fixed(elapsed, 1) + " s elapsed";
  const std::string eta = eta_text(elapsed, done, total);
  if (!eta.empty()) s += ", " + eta;
  if (!now_doing.empty()) s += ": " + now_doing;
  return s;
}

void ProgressLine::advance(const std::string& now_doing) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (!live_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - drawn_ < std::chrono::milliseconds(100)) return;
  drawn_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::cerr << "\r\033[K" << line(label_, done_, total_, elapsed, now_doing) << std::flush;
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!live_ || done_ == 0) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::cerr << "\r\033[K" << line(label_, done_, total_, elapsed, "done") << "\n" << std::flush;
}

}  // namespace solverlab
