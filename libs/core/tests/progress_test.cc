#include "motid/core/progress.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "motid/core/error.h"

namespace motid {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

ProgressOptions PlainOptions(double* clock) {
  ProgressOptions options;
  options.prefix = "motid test";
  options.terminal = false;
  options.line_interval = 1.0;
  options.clock = [clock] { return *clock; };
  return options;
}

// 10,000 steps of 1 ms each (10 s of work): one line per second, so about 10, never two within
// the interval, and the last step always shown.
TEST(ProgressReporter, PlainLinesAreThrottledToTheInterval) {
  double t = 0.0;
  std::ostringstream out;
  ProgressReporter progress(&out, PlainOptions(&t));
  std::vector<double> shown_at;
  int previous = 0;
  for (long i = 1; i <= 10000; ++i) {
    t = 0.001 * static_cast<double>(i);
    progress.Update(i, 10000, "steps", "cost 1.234");
    if (progress.lines_written() != previous) {
      shown_at.push_back(t);
      previous = progress.lines_written();
    }
  }
  ASSERT_GE(shown_at.size(), 10u);
  ASSERT_LE(shown_at.size(), 11u);
  EXPECT_NEAR(shown_at.front(), 1.0, 1e-9);  // nothing before the first interval
  for (std::size_t k = 1; k < shown_at.size(); ++k) {
    const double gap = shown_at[k] - shown_at[k - 1];
    EXPECT_GE(gap, 1.0 - 1e-9);
    EXPECT_LE(gap, 2.0);  // a line at least every 2 s
  }
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), shown_at.size());
  EXPECT_EQ(lines.front(), "motid test: 1000/10000 steps (10%), cost 1.234");
  EXPECT_EQ(lines.back(), "motid test: 10000/10000 steps (100%), cost 1.234");
  EXPECT_EQ(out.str().find('\r'), std::string::npos);  // no bar when piped
}

TEST(ProgressReporter, ShortWorkPrintsOnlyItsCompletion) {
  double t = 0.0;
  std::ostringstream out;
  ProgressReporter progress(&out, PlainOptions(&t));
  for (long i = 1; i <= 100; ++i) {
    t = 0.005 * static_cast<double>(i);  // 0.5 s in all
    progress.Update(i, 100, "frames");
  }
  EXPECT_EQ(out.str(), "motid test: 100/100 frames (100%)\n");
}

TEST(ProgressReporter, UnknownTotalAndMessages) {
  double t = 0.0;
  std::ostringstream out;
  ProgressReporter progress(&out, PlainOptions(&t));
  progress.Message("model arm");
  t = 0.5;
  progress.Update(3, 0, "iterations");  // within the interval of the message: not shown
  t = 1.5;
  progress.Update(7, 0, "iterations", "cost 0.5");
  EXPECT_EQ(out.str(), "motid test: model arm\nmotid test: 7 iterations, cost 0.5\n");
}

TEST(ProgressReporter, TerminalBarIsRedrawnInPlace) {
  double t = 0.0;
  ProgressOptions options = PlainOptions(&t);
  options.terminal = true;
  options.bar_interval = 0.0999;  // below 0.1 s: steps of 0.01 s are not exact in binary
  options.bar_width = 10;
  std::ostringstream out;
  {
    ProgressReporter progress(&out, options);
    for (long i = 1; i <= 100; ++i) {
      t = 0.01 * static_cast<double>(i);  // 1 s in all: a redraw every 0.1 s
      progress.Update(i, 100, "frames");
    }
    EXPECT_EQ(progress.lines_written(), 1);
    progress.Message("done");
  }
  const std::string text = out.str();
  // 10 redraws (0.1 s .. 1.0 s), each starting with '\r', then the bar is cleared for the message.
  std::size_t redraws = 0;
  for (std::size_t p = text.find("\rmotid test ["); p != std::string::npos;
       p = text.find("\rmotid test [", p + 1))
    ++redraws;
  EXPECT_EQ(redraws, 10u);
  EXPECT_NE(text.find("\rmotid test [#####.....] 50/100 frames (50%)"), std::string::npos);
  EXPECT_NE(text.find("\rmotid test [##########] 100/100 frames (100%)"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 18), "\rmotid test: done\n");
}

TEST(ProgressReporter, InvalidOptionsAreRejected) {
  std::ostringstream out;
  ProgressOptions options;
  options.line_interval = 3.0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("line_interval"), std::string::npos);
  EXPECT_THROW(ProgressReporter(&out, options), Error);
  options.line_interval = 1.0;
  options.bar_width = 2;
  EXPECT_THROW(ProgressReporter(&out, options), Error);
  EXPECT_THROW(ProgressReporter(nullptr, ProgressOptions{}), Error);
}

}  // namespace
}  // namespace motid
