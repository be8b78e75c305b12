#pragma once
// Runs the lc3sim executable in a shell and captures its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace lc3sim::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `lc3sim ARGUMENTS` in `working_dir` (default: the test's own).
inline CommandResult RunLc3sim(const std::string& arguments, const std::string& working_dir = "") {
  const std::string command = (working_dir.empty() ? "" : "cd '" + working_dir + "' && ") +
                              std::string(LC3SIM_EXECUTABLE) + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t got;
  while ((got = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), got);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace lc3sim::test
