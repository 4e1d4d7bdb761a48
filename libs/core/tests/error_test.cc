// The two tiers of motid::Error and the exit codes they map to.
#include "motid/core/error.h"

#include <gtest/gtest.h>

#include <string>

namespace motid {
namespace {

TEST(Error, BadInputIsTheDefaultTierAndMapsToExitTwo) {
  const Error e("config.yaml:3: model: 'octopus' is not one of ...");
  EXPECT_EQ(e.tier(), ErrorTier::kBadInput);
  EXPECT_EQ(ExitCodeOf(e.tier()), 2);
  EXPECT_STREQ(e.what(), "config.yaml:3: model: 'octopus' is not one of ...");
}

TEST(Error, ComputationErrorsAreErrorsOfTheSecondTierAndMapToExitOne) {
  try {
    throw ComputationError("the solver stopped short");
  } catch (const Error& e) {  // caught as an Error, as every API boundary does
    EXPECT_EQ(e.tier(), ErrorTier::kComputationFailed);
    EXPECT_EQ(ExitCodeOf(e.tier()), 1);
    EXPECT_EQ(std::string(e.what()), "the solver stopped short");
  }
  EXPECT_EQ(Error("x", ErrorTier::kComputationFailed).tier(), ErrorTier::kComputationFailed);
}

}  // namespace
}  // namespace motid
