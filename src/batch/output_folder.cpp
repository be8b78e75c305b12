#include "lc3sim/batch/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"

namespace lc3sim::batch {
namespace {

namespace fs = std::filesystem;

// `name.lc3sim-tmp.<pid>`: what WriteFileAtomically writes before renaming it (and no
// other program: a user's `log.tmp.17` is theirs).
bool IsTemporaryFile(const std::string& name) {
  const std::string marker_text = kTemporaryMarker;
  const size_t marker = name.rfind(marker_text);
  const size_t digits = marker + marker_text.size();
  if (marker == std::string::npos || digits == name.size()) return false;
  for (size_t i = digits; i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  }
  return true;
}

// lc3sim writes at most this many folders below `-o` (a run's files in `<run>/`, the
// report's in `.staging/runs/<run>/`). A deeper folder is not lc3sim's, and `-o ~` must not
// walk the home folder.
constexpr int kMaxOutputDepth = 3;

// Under the lock no other lc3sim writes here, so every temporary file is stale. Symbolic
// links are not followed.
int RemoveTemporaryFiles(const fs::path& dir) {
  int removed = 0;
  std::error_code error;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, error);
  for (; !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const bool link = it->is_symlink(error);
    if (link || it.depth() >= kMaxOutputDepth) it.disable_recursion_pending();
    if (link) continue;
    if (it->is_regular_file(error) && IsTemporaryFile(it->path().filename().string())) {
      std::error_code ignored;
      removed += fs::remove(it->path(), ignored) ? 1 : 0;
    }
  }
  return removed;
}

// The first `count` bytes of the file at `path` (fewer when it is shorter): what the
// checks that lc3sim replaces only its own earlier outputs read.
std::string FileStart(const fs::path& path, size_t count) {
  std::ifstream in(path, std::ios::binary);
  std::string start(count, '\0');
  in.read(start.data(), static_cast<std::streamsize>(count));
  start.resize(static_cast<size_t>(in.gcount()));
  return start;
}

// How each batch file lc3sim writes into `-o` begins (batch_outputs.cpp, statistics.cpp).
struct BatchFileSignature {
  const char* name;
  const char* start;
};
constexpr BatchFileSignature kBatchFileSignatures[] = {
    {"summary.csv", "run,scenario,variant,"},
    {"summary.md", "# lc3sim batch summary\n"},
    {"statistics.csv", "scenario,variant,controller,"},
    {"statistics.md", "# lc3sim batch statistics\n"},
    {"batch.json", "{\n  \"lc3sim_version\": "},
};

// A batch writes its files over an earlier batch's and nothing else: a user's summary.csv
// (a robot log replayed from there, once) is refused before any work. An empty file holds
// nothing to lose; a folder of that name fails the batch's writing, saying so.
void RequireBatchFilesAreLc3sims(const fs::path& dir) {
  for (const BatchFileSignature& file : kBatchFileSignatures) {
    const fs::path path = dir / file.name;
    std::error_code error;
    if (!fs::is_regular_file(path, error)) continue;
    const std::string signature = file.start;
    const std::string start = FileStart(path, signature.size());
    if (start.empty() || start == signature) continue;
    throw InputError(path.string(), 0, "-o",
                     "exists and is not a batch file of lc3sim: lc3sim replaces only its own "
                     "earlier outputs, never another file; move it, or choose another -o");
  }
}

}  // namespace

void RemoveEarlierBatchFiles(const std::string& dir) {
  for (const BatchFileSignature& file : kBatchFileSignatures) {
    std::error_code error;
    const fs::path path = fs::path(dir) / file.name;
    if (fs::is_regular_file(fs::symlink_status(path, error))) fs::remove(path, error);
  }
}

bool IsReservedOutputName(const std::string& name) {
  return std::any_of(std::begin(kBatchFileSignatures), std::end(kBatchFileSignatures),
                     [&](const BatchFileSignature& file) { return name == file.name; });
}

OutputFolder::OutputFolder(const std::string& dir) {
  if (dir.empty()) throw InputError("command line", 0, "-o", "the output folder is empty");
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    throw InputError(dir, 0, "-o", "the output folder is a file");
  if (fs::is_symlink(fs::symlink_status(dir, error)) && !fs::exists(dir, error)) {
    throw InputError(dir, 0, "-o",
                     "is a symbolic link to " + fs::read_symlink(dir, error).string() +
                         ", which does not exist: create that folder, or choose another -o");
  }
  fs::create_directories(dir, error);
  if (error)
    throw InputError(dir, 0, "-o",
                     "output folder is not writable: cannot create it: " + error.message());
  const std::string lock = (fs::path(dir) / ".lc3sim.lock").string();
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (lock_fd_ < 0 && errno == ELOOP) {
    throw InputError(dir, 0, "-o",
                     "its lock file .lc3sim.lock is a symbolic link, which lc3sim does not follow "
                     "(it would write where the link points); remove the link");
  }
  if (lock_fd_ < 0) {
    throw InputError(dir, 0, "-o",
                     std::string("output folder is not writable: ") + std::strerror(errno));
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError(dir, 0, "-o",
                     "another lc3sim is writing into this folder; wait for it or choose another "
                     "-o");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(dir, 0, "-o",
                     std::string("output folder is not writable: ") + std::strerror(errno));
  }
  RequireBatchFilesAreLc3sims(dir);
  stale_files_removed_ = RemoveTemporaryFiles(dir);
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing releases the flock
}

namespace {

// Whether the file at `path` (which exists) holds `kind`, by its first bytes: an empty file
// holds nothing to lose.
bool HoldsKind(const std::string& path, OutputKind kind) {
  const std::string start = FileStart(path, 64);
  if (start.empty()) return true;
  if (kind == OutputKind::kPng) return start.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
  const size_t first = start.find_first_not_of(" \t\r\n");
  return first == std::string::npos || start[first] == '{';
}

}  // namespace

void RequireWritableFile(const std::string& path, const std::string& option, OutputKind kind) {
  if (path.empty()) throw InputError("command line", 0, option, "the output file is empty");
  std::error_code error;
  if (fs::is_directory(path, error)) throw InputError(path, 0, option, "is a folder, not a file");
  if (IsSpecialFile(path)) {
    throw InputError(path, 0, option,
                     "is a device, a FIFO or a socket, not a file: lc3sim writes an output to a "
                     "temporary and renames it over the path, which would replace it; choose a "
                     "file");
  }
  if (fs::is_regular_file(path, error) && !HoldsKind(path, kind)) {
    const char* what = kind == OutputKind::kPng ? "a PNG" : "a JSON file";
    throw InputError(path, 0, option,
                     std::string("exists and is not ") + what +
                         ": lc3sim replaces only a file of the kind it writes there (a PNG, "
                         "an earlier figure or one of yours, as any figure tool does; a JSON "
                         "file), never a trace, a batch's file or another file; choose another "
                         "path");
  }
  const fs::path parent = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
  if (fs::exists(parent, error) && !fs::is_directory(parent, error))
    throw InputError(path, 0, option, "its folder " + parent.string() + " is a file");
  fs::create_directories(parent, error);
  if (error) throw InputError(path, 0, option, "cannot create its folder: " + error.message());
  // a file made and removed there, as the write will: access(W_OK) said yes to root on
  // /proc and /sys, and on a read-only mount, where the write failed after the rendering
  const std::string probe = TemporaryPath((parent / ".lc3sim-probe").string(), ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw InputError(path, 0, option,
                     "its folder is not writable: " + std::string(std::strerror(errno)));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace lc3sim::batch
