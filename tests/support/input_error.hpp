// The message of the fsmc::InputError that a piece of code throws, for tests that pin messages:
//   EXPECT_THAT(input_error_of([&] { validate(bad); }), HasSubstr("leg 2"));
// Records a test failure (and returns "") when nothing, or something else, is thrown.
#pragma once

#include <gtest/gtest.h>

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

}  // namespace fsmc::test
