// Progress of long work for people watching a terminal or a log: a bar redrawn in place on a
// terminal, throttled plain lines when the output goes to a file or a pipe.
#pragma once

#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>
#include <string_view>

namespace motid {

struct ProgressOptions {
  /// Put before every line, e.g. "motid excite".
  std::string prefix;
  /// Draw one bar redrawn in place ('\r') instead of plain lines: for a terminal.
  bool terminal = false;
  /// Least time between two plain lines [s]. At most 2 s, so that work over 2 s shows a line at
  /// least every 2 s as long as it reports its steps more often than that.
  double line_interval = 1.0;
  /// Least time between two redraws of the bar [s].
  double bar_interval = 0.1;
  /// Width of the bar in characters, >= 5.
  int bar_width = 30;
  /// Seconds on a monotonic clock; empty: std::chrono::steady_clock. Tests inject their own.
  std::function<double()> clock;

  /// False, with the reason in `why` (if not null), for intervals that are negative, not finite or
  /// (line_interval) over 2 s, or a bar narrower than 5.
  bool IsValid(std::string* why) const;
};

/// ProgressOptions for standard error: `terminal` is isatty(stderr).
ProgressOptions StderrProgressOptions(std::string prefix);

/// Throttled progress output. Thread-safe: the steps of work running on several threads may be
/// reported at once. Not copyable.
class ProgressReporter {
 public:
  /// @param out  where to write (not owned, outlives the reporter), e.g. &std::cerr.
  /// @throws motid::Error for invalid options.
  ProgressReporter(std::ostream* out, ProgressOptions options);
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;
  /// Ends a bar still on screen with a newline.
  ~ProgressReporter();

  /// `done` of `total` steps of `unit` ("frames", "iterations") are done, with an optional
  /// `detail` ("cost 0.01234"). total <= 0: the total is not known. Shown when the interval since
  /// the last output (or since the start) has passed, and always when done >= total > 0.
  void Update(long done, long total, std::string_view unit, std::string_view detail = {});

  /// A line always shown, on its own line (a bar on screen is cleared first and redrawn with the
  /// next update).
  void Message(std::string_view text);

  /// Ends a bar on screen with a newline; the next update starts a new one.
  void Finish();

  /// Plain lines and messages written so far; bar redraws count once per bar.
  int lines_written() const;

 private:
  double Now() const;
  void ClearBarLocked();
  std::string Text(long done, long total, std::string_view unit, std::string_view detail) const;

  std::ostream* out_;
  ProgressOptions options_;
  mutable std::mutex mutex_;
  double last_output_ = 0.0;
  bool bar_on_screen_ = false;
  std::size_t bar_length_ = 0;
  int lines_written_ = 0;
};

}  // namespace motid
