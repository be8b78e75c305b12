#pragma once
// The message of the InputError `f` throws, for tests of error texts.
#include <string>

#include "lc3sim/common/input_error.h"

namespace lc3sim::test {

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no InputError)";
}

}  // namespace lc3sim::test
