// Expects a callable to throw motid::Error whose message contains a fragment.
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "motid/core/error.h"

namespace motid::testing {

inline void ExpectError(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "expected motid::Error mentioning '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace motid::testing
