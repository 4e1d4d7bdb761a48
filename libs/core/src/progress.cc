#include "motid/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "motid/core/error.h"

namespace motid {

bool ProgressOptions::IsValid(std::string* why) const {
  const auto fail = [why](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!std::isfinite(line_interval) || line_interval < 0.0 || line_interval > 2.0)
    return fail("progress line_interval must be in [0, 2] s");
  if (!std::isfinite(bar_interval) || bar_interval < 0.0)
    return fail("progress bar_interval must be finite and >= 0 s");
  if (bar_width < 5) return fail("progress bar_width must be >= 5");
  return true;
}

ProgressOptions StderrProgressOptions(std::string prefix) {
  ProgressOptions options;
  options.prefix = std::move(prefix);
  options.terminal = isatty(STDERR_FILENO) != 0;
  return options;
}

ProgressReporter::ProgressReporter(std::ostream* out, ProgressOptions options)
    : out_(out), options_(std::move(options)) {
  std::string why;
  if (out_ == nullptr) throw Error("ProgressReporter: no output stream");
  if (!options_.IsValid(&why)) throw Error("ProgressReporter: " + why);
  last_output_ = Now();
}

ProgressReporter::~ProgressReporter() { Finish(); }

double ProgressReporter::Now() const {
  if (options_.clock) return options_.clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string ProgressReporter::Text(long done, long total, std::string_view unit,
                                   std::string_view detail) const {
  std::string text = std::to_string(done);
  if (total > 0) text.append("/").append(std::to_string(total));
  if (!unit.empty()) text.append(" ").append(unit);
  if (total > 0) {
    const long percent = std::clamp(100 * done / total, 0L, 100L);
    text.append(" (").append(std::to_string(percent)).append("%)");
  }
  if (!detail.empty()) text.append(", ").append(detail);
  return text;
}

void ProgressReporter::ClearBarLocked() {
  if (!bar_on_screen_) return;
  *out_ << '\r' << std::string(bar_length_, ' ') << '\r';
  bar_on_screen_ = false;
  bar_length_ = 0;
}

void ProgressReporter::Update(long done, long total, std::string_view unit,
                              std::string_view detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = Now();
  const bool complete = total > 0 && done >= total;
  const double interval = options_.terminal ? options_.bar_interval : options_.line_interval;
  if (!complete && now - last_output_ < interval) return;
  last_output_ = now;
  const std::string text = Text(done, total, unit, detail);
  if (!options_.terminal) {
    *out_ << options_.prefix << ": " << text << '\n' << std::flush;
    ++lines_written_;
    return;
  }
  std::string bar = options_.prefix;
  if (total > 0) {
    const int width = options_.bar_width;
    const int filled = static_cast<int>(
        std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0) * width);
    bar.append(" [").append(std::string(filled, '#')).append(std::string(width - filled, '.'));
    bar.append("]");
  }
  bar.append(" ").append(text);
  const std::size_t length = bar.size();
  if (length < bar_length_) bar.append(std::string(bar_length_ - length, ' '));
  if (!bar_on_screen_) ++lines_written_;
  *out_ << '\r' << bar << std::flush;
  bar_on_screen_ = true;
  bar_length_ = length;
}

void ProgressReporter::Message(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearBarLocked();
  *out_ << options_.prefix << ": " << text << '\n' << std::flush;
  ++lines_written_;
  last_output_ = Now();
}

void ProgressReporter::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bar_on_screen_) return;
  *out_ << '\n' << std::flush;
  bar_on_screen_ = false;
  bar_length_ = 0;
}

int ProgressReporter::lines_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lines_written_;
}

}  // namespace motid
