/// @file
/// What EXPECT_THAT prints after "Actual: ..." when a matcher fails: its explanation, validate's
/// text, or "" when the value matches; how these tests look into a failure without failing.
#pragma once

#include <gmock/gmock.h>

#include <string>

template <class Matcher, class T>
std::string explanation(const Matcher& matcher, const T& value) {
  testing::StringMatchResultListener why;
  return testing::ExplainMatchResult(matcher, value, &why) ? std::string() : why.str();
}
