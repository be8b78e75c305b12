// Linked into every test executable: the process's temporary files go into a folder of its
// own (TMPDIR, which std::filesystem::temp_directory_path() and the lc3sim commands the
// tests start both follow), removed when the process exits, so that no test leaves
// anything in /tmp.
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace {

struct TemporaryRoot {
  std::string path;
  TemporaryRoot() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern =
        std::string(base != nullptr && *base ? base : "/tmp") + "/lc3sim-test-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) return;  // keep the system's temporary folder
    path = pattern;
    ::setenv("TMPDIR", path.c_str(), 1);
  }
  ~TemporaryRoot() {
    if (path.empty()) return;
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

const TemporaryRoot kTemporaryRoot;

}  // namespace
