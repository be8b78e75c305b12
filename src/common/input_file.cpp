#include "lc3sim/common/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "lc3sim/common/input_error.h"

namespace lc3sim {
namespace {

std::string Megabytes(std::uintmax_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g MB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

void RequireInputFile(const std::string& path, std::uintmax_t max_bytes, const char* what) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) {
    throw InputError(path, 0, "",
                     std::string("cannot open ") + what + " file: " + std::strerror(errno));
  }
  if (!S_ISREG(status.st_mode)) {
    throw InputError(
        path, 0, "",
        std::string("the ") + what + " file must be a regular file, got " + KindOf(status.st_mode));
  }
  if (static_cast<std::uintmax_t>(status.st_size) > max_bytes) {
    throw InputError(path, 0, "",
                     std::string("the ") + what + " file is " +
                         Megabytes(static_cast<std::uintmax_t>(status.st_size)) +
                         ", more than the limit of " + Megabytes(max_bytes));
  }
}

std::string ReadInputFile(const std::string& path, std::uintmax_t max_bytes, const char* what) {
  RequireInputFile(path, max_bytes, what);
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw InputError(path, 0, "",
                     std::string("cannot open ") + what + " file: " + std::strerror(errno));
  }
  std::string text;
  char buffer[1 << 16];
  size_t read = 0;
  // read at most one byte beyond the limit: the file may have grown since stat()
  while ((read = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    text.append(buffer, read);
    if (text.size() > max_bytes) break;
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw InputError(path, 0, "", std::string("cannot read the ") + what + " file");
  if (text.size() > max_bytes) {
    throw InputError(
        path, 0, "",
        std::string("the ") + what + " file is more than the limit of " + Megabytes(max_bytes));
  }
  return text;
}

}  // namespace lc3sim
