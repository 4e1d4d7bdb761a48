// Expectations on motid::Error: a callable throws it with a message holding given fragments.
#pragma once

#include <exception>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "motid/core/error.h"

namespace motid::testing {

/// Success if `f()` throws motid::Error whose message holds every one of `parts`; failure if it
/// returns, throws anything else or the message lacks a part.
template <typename F>
::testing::AssertionResult ThrowsErrorWith(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const std::string& p : parts)
      if (what.find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "message '" << what << "' lacks '" << p << "'";
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-motid exception: " << e.what();
  } catch (...) {
    return ::testing::AssertionFailure() << "threw a non-std exception";
  }
  return ::testing::AssertionFailure() << "no exception";
}

/// Success if `f()` returns or throws motid::Error; failure on any other exception.
template <typename F>
::testing::AssertionResult ReturnsOrThrowsError(F&& f) {
  try {
    f();
  } catch (const Error&) {
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-motid exception: " << e.what();
  } catch (...) {
    return ::testing::AssertionFailure() << "threw a non-std exception";
  }
  return ::testing::AssertionSuccess();
}

/// Expects `f()` to throw motid::Error mentioning `fragment` (ThrowsErrorWith with one part).
inline void ExpectError(const std::function<void()>& f, const std::string& fragment) {
  EXPECT_TRUE(ThrowsErrorWith(f, {fragment}));
}

}  // namespace motid::testing
