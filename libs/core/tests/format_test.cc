// Numbers read from text and the extensions formats are chosen by.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "motid/core/error.h"
#include "motid/core/file_extension.h"
#include "motid/core/format.h"

namespace motid {
namespace {

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParseNumber, ReadsFiniteDecimalsAndNamesWhatIsWrong) {
  EXPECT_EQ(ParseNumber(" +2.5e-3 ", "--x"), 2.5e-3);
  EXPECT_EQ(ParseNumber("-7", "--x"), -7.0);
  EXPECT_EQ(ParseNumber(FormatShortest(0.1 + 0.2), "--x"), 0.1 + 0.2);  // round trip
  EXPECT_EQ(MessageOf([] { ParseNumber("1.5m", "--x"); }), "--x: '1.5m' is not a number");
  EXPECT_EQ(MessageOf([] { ParseNumber("", "--x"); }), "--x: '' is not a number");
  EXPECT_EQ(MessageOf([] { ParseNumber("1e999", "k"); }),
            "k: '1e999' is out of the range of a double");
  EXPECT_EQ(MessageOf([] { ParseNumber("inf", "k"); }), "k: 'inf' is not a finite number");
}

TEST(ParseNumbers, SplitsAtCommasAndNamesTheItem) {
  EXPECT_EQ(ParseNumbers("0.1, -2 ,3e-2", "--q"), (std::vector<double>{0.1, -2.0, 3e-2}));
  EXPECT_TRUE(ParseNumbers("  ", "--q").empty());
  EXPECT_EQ(MessageOf([] { ParseNumbers("1,,3", "--q"); }), "--q item 2: '' is not a number");
}

TEST(LowerCaseExtension, IgnoresCaseAndKeepsTheDot) {
  EXPECT_EQ(LowerCaseExtension("data/Walk.TRC"), ".trc");
  EXPECT_EQ(LowerCaseExtension("a.b/c.Mot"), ".mot");
  EXPECT_EQ(LowerCaseExtension("folder/noext"), "");
}

}  // namespace
}  // namespace motid
