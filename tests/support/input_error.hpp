// The message of the fsmc::InputError that a piece of code throws, for tests that pin messages:
//   EXPECT_THAT(input_error_of([&] { validate(bad); }), HasSubstr("leg 2"));
// Records a test failure (and returns "") when nothing, or something else, is thrown.
// logic_error_of does the same for the checks of a caller's own mistakes (buffer sizes).
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "fsmc/core/errors.hpp"

namespace fsmc::test {

template <class F>
std::string input_error_of(F&& code) {
  try {
    code();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

//! The message of the std::logic_error (not an InputError: a programmer's mistake, never the
//! user's) that a piece of code throws; a test failure when nothing, or something else, is.
template <class F>
std::string logic_error_of(F&& code) {
  try {
    code();
  } catch (const InputError& e) {
    ADD_FAILURE() << "expected a logic error, got an InputError: " << e.what();
    return {};
  } catch (const std::logic_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a std::logic_error";
  return {};
}

}  // namespace fsmc::test
