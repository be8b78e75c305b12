#pragma once
// The message of the std::invalid_argument `call` throws ("" when it throws none), for
// tests of the library's refusals.
#include <stdexcept>
#include <string>

namespace lc3sim::test {

template <typename Call>
std::string InvalidArgumentMessage(Call call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

}  // namespace lc3sim::test
