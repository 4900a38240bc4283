/// @file
/// Plain GoogleTest without gmock: a check's verdict as an AssertionResult, for
/// EXPECT_TRUE(rotproof::testing::as_assertion(rotproof::testing::check_is_rotation(m))).
#pragma once

#include "rotproof/testing/verdict.hpp"

#include <gtest/gtest.h>

namespace rotproof::testing {

/// Success or failure carrying validate's text, which EXPECT_TRUE prints when it fails.
inline ::testing::AssertionResult as_assertion(const verdict& v) {
  return (v.ok ? ::testing::AssertionSuccess() : ::testing::AssertionFailure()) << v.text;
}

}  // namespace rotproof::testing
