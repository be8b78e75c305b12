#pragma once
// The one YAML loader: reads a file with yaml-cpp and turns every problem into
// an InputError `file:line: field.path: problem, got value`. Private to src/: no public
// header exposes yaml-cpp.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <set>
#include <string>
#include <vector>

namespace lc3sim::scenario {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  // Parses the whole file; InputError for a missing, unreadable, empty or malformed file.
  YAML::Node Load() const;
  // The file's text; InputError when it cannot be read.
  std::string ReadText() const;
  // Parses text as if it came from file().
  YAML::Node Parse(const std::string& text) const;

  // 1-based line of a node (0 when unknown).
  static int Line(const YAML::Node& node);
  // A printable form of a node's value for "got ..." (scalars verbatim, else its kind).
  static std::string Describe(const YAML::Node& node);

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field,
                         const std::string& problem) const;
  [[noreturn]] void Fail(int line, const std::string& field, const std::string& problem) const;

  // Each check fails with the node's line and the field path.
  void RequireMap(const YAML::Node& node, const std::string& field) const;
  void RequireSequence(const YAML::Node& node, const std::string& field) const;
  // Unknown keys are errors; the message lists the allowed ones.
  void AllowKeys(const YAML::Node& map, const std::string& field,
                 std::initializer_list<const char*> allowed) const;
  void AllowKeys(const YAML::Node& map, const std::string& field,
                 const std::vector<std::string>& allowed) const;

  double Number(const YAML::Node& node, const std::string& field) const;  // finite
  long long Integer(const YAML::Node& node, const std::string& field) const;
  bool Bool(const YAML::Node& node, const std::string& field) const;
  std::string String(const YAML::Node& node, const std::string& field) const;
  // A sequence of exactly `count` finite numbers (any length when count < 0).
  std::vector<double> Numbers(const YAML::Node& node, const std::string& field, int count) const;

 private:
  // Fails on a key that a map (at any depth) holds twice, and on a YAML tag other than
  // !degrees or !radians on a scalar; skips the collections at the text positions in
  // `checked` (and adds its).
  void CheckTree(const YAML::Node& node, const std::string& field, std::set<int>& checked) const;

  std::string file_;
};

// "a.b" + "c" → "a.b.c"; "" + "c" → "c".
std::string Join(const std::string& path, const std::string& key);
// "targets" + 2 → "targets[2]".
std::string Index(const std::string& path, size_t index);

}  // namespace lc3sim::scenario
