// xacro expansion (README, "Bring your own robot"): a `.xacro` robot description is run
// through an installed `xacro` (ROS provides it; Debian 12 has no package), whose standard
// output is the URDF. The contract with xacro is its command line, `xacro FILE`: URDF on
// standard output, exit status 0, reasons on standard error.
#include "urdf/xacro.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/input_file.h"

extern char** environ;

namespace lc3sim::urdf::internal {
namespace {

namespace fs = std::filesystem;

// A temporary file that removes itself.
class TemporaryFile {
 public:
  TemporaryFile() {
    const char* dir = std::getenv("TMPDIR");
    path_ =
        (fs::path(dir != nullptr && *dir != '\0' ? dir : "/tmp") / "lc3sim-xacro-XXXXXX").string();
    const int fd = mkstemp(path_.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary file for xacro's output");
    close(fd);
  }
  ~TemporaryFile() { std::remove(path_.c_str()); }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// How long xacro may take: a description expands in a second or two; one blocked (a
// `$(find pkg)` lookup in a broken environment) would hang validate and run for good.
// LC3SIM_XACRO_TIMEOUT_S (whole seconds, 1 to 3600) sets another limit.
constexpr int kDefaultXacroTimeoutS = 60;
constexpr int kTimedOut = -2;

int XacroTimeoutS() {
  const char* text = std::getenv("LC3SIM_XACRO_TIMEOUT_S");
  if (text == nullptr) return kDefaultXacroTimeoutS;
  char* end = nullptr;
  const long seconds = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && seconds >= 1 && seconds <= 3600 ? static_cast<int>(seconds)
                                                                        : kDefaultXacroTimeoutS;
}

// Waits for `pid` up to `timeout_s`, then kills it: its exit status, -1 when it did not
// exit normally, kTimedOut when it was killed for taking too long.
int WaitWithTimeout(pid_t pid, int timeout_s) {
  int status = 0;
  for (int waited_ms = 0;; waited_ms += 10) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (done < 0 && errno != EINTR) return -1;
    if (waited_ms >= timeout_s * 1000) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return kTimedOut;
    }
    usleep(10'000);
  }
}

// Runs `program file` with standard output and error into the two files; the exit status
// (-1 if it could not be started or did not exit normally, kTimedOut).
int RunProgram(const std::string& program, const std::string& file, const std::string& out,
               const std::string& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_TRUNC, 0);
  std::string arg0 = program, arg1 = file;
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  return WaitWithTimeout(pid, XacroTimeoutS());
}

}  // namespace

bool IsXacroPath(const std::string& path) { return fs::path(path).extension() == ".xacro"; }

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path != nullptr ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const fs::path candidate = fs::path(folder) / program;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
  }
  return {};
}

std::string ExpandXacro(const std::string& path) {
  RequireInputFile(path, InputLimits::kUrdfBytes, "xacro");
  const std::string stem = fs::path(path).stem().string();  // robot.urdf.xacro → robot.urdf
  const std::string by_hand =
      "xacro " + path + " > " + stem + (fs::path(stem).extension() == ".urdf" ? "" : ".urdf");
  const std::string xacro = FindOnPath("xacro");
  if (xacro.empty()) {
    throw InputError(path, 0, "model",
                     "a .xacro description needs the xacro program, and none is on PATH (ROS "
                     "provides it; Debian 12 has no package). Expand it once where ROS is "
                     "installed: `" +
                         by_hand + "`, and name the .urdf instead");
  }
  const TemporaryFile out, err;
  const int status = RunProgram(xacro, path, out.path(), err.path());
  if (status != 0) {
    std::string reason = ReadAll(err.path());
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == '\r')) reason.pop_back();
    throw InputError(
        path, 0, "model",
        xacro + " failed (" +
            (status == kTimedOut ? "did not finish within " + std::to_string(XacroTimeoutS()) +
                                       " s (LC3SIM_XACRO_TIMEOUT_S), and was stopped"
             : status < 0 ? std::string("did not run to its end")
                          : "exit status " + std::to_string(status)) +
            ")" + (reason.empty() ? std::string() : ": " + reason));
  }
  return ReadInputFile(out.path(), InputLimits::kUrdfBytes, "URDF from xacro");
}

}  // namespace lc3sim::urdf::internal
