#pragma once
// Where tests find the source tree and ../shared (vendor models). Tests that need
// ../shared skip with a message when it is absent (a user's machine).
#include <cstdlib>
#include <filesystem>
#include <string>

namespace lc3sim::test {

inline std::string SourceDir() { return LC3SIM_SOURCE_DIR; }

// $LC3SIM_SHARED_DIR, else ../shared beside the source tree; empty when absent.
inline std::string SharedDir() {
  const char* env = std::getenv("LC3SIM_SHARED_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : LC3SIM_SHARED_DIR;
  std::error_code error;
  return std::filesystem::is_directory(dir + "/robots/vendor", error) ? dir : std::string();
}

inline std::string VendorUr10Urdf() {
  return SharedDir() + "/robots/vendor/ur_description/urdf/ur10.urdf";
}
inline std::string VendorBaxterUrdf() {
  return SharedDir() + "/robots/vendor/baxter_description/urdf/baxter.urdf";
}

}  // namespace lc3sim::test

// Skips the current test when ../shared is not there.
#define LC3SIM_REQUIRE_SHARED()                                               \
  do {                                                                        \
    if (::lc3sim::test::SharedDir().empty()) {                                \
      GTEST_SKIP() << "../shared (vendor robot descriptions) not found; set " \
                      "LC3SIM_SHARED_DIR to run this test";                   \
    }                                                                         \
  } while (0)
