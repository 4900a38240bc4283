/// @file
/// What a failing CHECK_THAT prints after the value: the matcher's description and validate's
/// text, or "" when the value matches; how these tests look into a failure without failing.
#pragma once

#include <string>

template <class Matcher, class T>
std::string explanation(const Matcher& matcher, const T& value) {
  return matcher.match(value) ? std::string() : matcher.toString();
}
