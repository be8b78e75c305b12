#pragma once
/// \file
/// The one error type for bad input (scenario files, URDFs, limits files, command lines).
/// Its message reads `file:line: field.path: problem, got value`; the command
/// line turns it into exit code 2.

#include <stdexcept>
#include <string>

namespace lc3sim {

/// Bad input found while loading, before anything runs.
class InputError : public std::runtime_error {
 public:
  /// `line` is 1-based; 0 when the problem has no line (a missing file).
  /// `field` is the dotted path of the offending field, empty when none applies.
  InputError(std::string file, int line, std::string field, std::string problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string problem_;
};

}  // namespace lc3sim
