#include "scenario/yaml_reader.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "lc3sim/common/decimal.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/common/utf8.h"
#include "lc3sim/common/input_file.h"

namespace lc3sim::scenario {
namespace {

const char* KindName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an undefined value";
  }
}

// yaml-cpp recurses once per nesting level and reports a too deep file only as "bad
// file": scan first. Flow collections ([ {) may nest kMaxFlowDepth deep, block
// collections may indent kMaxIndent columns. Returns the first offending line, or 0.
constexpr int kMaxFlowDepth = 64;
constexpr size_t kMaxIndent = 256;
int TooDeepLine(const std::string& text, std::string& what) {
  int depth = 0, line = 1;
  char quote = 0;
  bool comment = false, line_start = true;
  size_t indent = 0;
  for (char c : text) {
    if (c == '\n') {
      ++line, comment = false, line_start = true, indent = 0;
      if (quote == '\'') quote = 0;  // (a quoted scalar may span lines; good enough here)
      continue;
    }
    if (line_start && (c == ' ' || c == '-')) {
      if (++indent > kMaxIndent) {
        what = "indented more than " + std::to_string(kMaxIndent) + " columns";
        return line;
      }
      continue;
    }
    line_start = false;
    if (comment) continue;
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'')
      quote = c;
    else if (c == '#')
      comment = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth) {
        what = "nested deeper than " + std::to_string(kMaxFlowDepth) + " levels";
        return line;
      }
    } else if (c == ']' || c == '}') {
      depth = depth > 0 ? depth - 1 : 0;
    }
  }
  return 0;
}

// True when `line` has, after a '{' and before any quote or comment, a name followed by
// [digits] (chains[0]): one pass, so that a huge line costs no more than reading it.
bool HasUnquotedFlowPath(const std::string& line) {
  bool in_flow_map = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c == '#' || c == '"' || c == '\'') return false;
    if (c == '{') {
      in_flow_map = true;
    } else if (in_flow_map && c == '[' && i > 0 &&
               (std::isalnum(static_cast<unsigned char>(line[i - 1])) || line[i - 1] == '_')) {
      size_t end = i + 1;
      while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
      if (end > i + 1 && end < line.size() && line[end] == ']') return true;
    }
  }
  return false;
}

// A sweep path such as chains[0].start.dq written unquoted inside a flow map {…}: its
// brackets open a flow sequence there, and yaml-cpp reports only "end of map flow not
// found". Returns the first such line (1-based), or 0.
int UnquotedFlowPathLine(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (HasUnquotedFlowPath(line)) return number;
  }
  return 0;
}

// "?" (plain) and "!" (quoted) are yaml-cpp's marks of a node without a tag.
bool HasTag(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return !tag.empty() && tag != "?" && tag != "!";
}

// A standard tag as written (yaml-cpp expands !!str to tag:yaml.org,2002:str).
std::string ShownTag(const std::string& tag) {
  const std::string standard = "tag:yaml.org,2002:";
  return tag.rfind(standard, 0) == 0 ? "!!" + tag.substr(standard.size()) : tag;
}

bool IsAngleTag(const std::string& tag) { return tag == "!degrees" || tag == "!radians"; }

// A tagged scalar where a string or flag is read: the tag would be dropped.
void RequireNoAngleTag(const YamlReader& reader, const YAML::Node& node, const std::string& field,
                       const char* expected) {
  if (node.IsDefined() && HasTag(node)) {
    reader.Fail(node, field,
                "a " + node.Tag() + " tag is for a number, and this field is " + expected);
  }
}

}  // namespace

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Index(const std::string& path, size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string YamlReader::ReadText() const {
  return ReadInputFile(file_, InputLimits::kScenarioBytes, "YAML");
}

YAML::Node YamlReader::Load() const { return Parse(ReadText()); }

YAML::Node YamlReader::Parse(const std::string& text) const {
  std::string too_deep;
  if (const int line = TooDeepLine(text, too_deep); line > 0)
    throw InputError(file_, line, "", "YAML " + too_deep);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& error) {
    if (const int line = UnquotedFlowPathLine(text); line > 0) {
      throw InputError(file_, line, "",
                       "malformed YAML: " + error.msg +
                           "; a sweep path inside {…} must be quoted, e.g. "
                           "{\"chains[0].start.dq\": [-1, 1]} (its [ ] would open a list)");
    }
    throw InputError(file_, error.mark.is_null() ? 0 : error.mark.line + 1, "",
                     "malformed YAML: " + error.msg);
  }
  // One document per file: what follows a `---` (or a `...`) was dropped unread, even
  // where it did not parse; an empty one there holds nothing to drop.
  for (size_t d = 1; d < documents.size(); ++d) {
    if (documents[d].IsNull()) continue;
    throw InputError(file_, documents[d].Mark().is_null() ? 0 : documents[d].Mark().line + 1, "",
                     "a second YAML document (after ---): lc3sim reads one per file; put each "
                     "scenario in its own file");
  }
  YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  if (!root || root.IsNull()) throw InputError(file_, 0, "", "file is empty");
  std::set<int> checked;
  CheckTree(root, "", checked);
  return root;
}

// What yaml-cpp lets pass in silence, checked in one walk over the tree:
// - a key written twice (a block copied and not deleted): YAML requires a map's keys to be
//   unique, yaml-cpp does not check it, and one of the two would silently win;
// - a tag that nothing reads: UR's joint_limits.yaml (ROS's xacro convention) writes
//   `max_velocity: !degrees 120.0`, and yaml-cpp keeps the tag beside the text "120.0", so
//   degrees would become radians, or `!!str 0.3` a number. Number() reads !degrees and
//   !radians on a scalar; any other tag is refused.
// Each collection is walked once: an alias (*name) is the anchored node itself, found by
// its position in the text, so nested aliases (a "billion laughs" file) cost no more than
// the text they are written in.
void YamlReader::CheckTree(const YAML::Node& node, const std::string& field,
                           std::set<int>& checked) const {
  if (HasTag(node) && !(node.IsScalar() && IsAngleTag(node.Tag()))) {
    Fail(node, field,
         "YAML tag '" + ShownTag(node.Tag()) +
             "' is not read by lc3sim (only !degrees and !radians, on a number); remove it");
  }
  if (!node.IsSequence() && !node.IsMap()) return;
  if (!checked.insert(node.Mark().pos).second) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) CheckTree(node[i], Index(field, i), checked);
    return;
  }
  std::map<std::string, int> first_lines;
  for (const auto& entry : node) {
    const bool named = entry.first.IsScalar();  // a complex key (? [a, b]) is no field name
    const std::string key = named ? entry.first.Scalar() : "?";
    if (named) {
      const auto [first, inserted] = first_lines.emplace(key, Line(entry.first));
      if (!inserted) {
        Fail(entry.first, Join(field, key),
             "duplicate key (also on line " + std::to_string(first->second) +
                 "): write each key once");
      }
    }
    if (HasTag(entry.first)) CheckTree(entry.first, Join(field, key), checked);
    CheckTree(entry.second, Join(field, key), checked);
  }
}

int YamlReader::Line(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

std::string YamlReader::Describe(const YAML::Node& node) {
  // a whole file read as one scalar (a CSV log given as the scenario) was quoted in full
  constexpr size_t kShown = 80;
  if (node.IsDefined() && node.IsScalar() && node.Scalar().size() > kShown) {
    const std::string start = Utf8Prefix(node.Scalar(), kShown);  // no character cut in two
    return "'" + start + "…' (" + std::to_string(node.Scalar().size()) + " characters)";
  }
  if (node.IsDefined() && node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsDefined() && node.IsSequence()) {
    return "a sequence of " + std::to_string(node.size());
  }
  return KindName(node);
}

void YamlReader::Fail(const YAML::Node& node, const std::string& field,
                      const std::string& problem) const {
  throw InputError(file_, Line(node), field, problem);
}

void YamlReader::Fail(int line, const std::string& field, const std::string& problem) const {
  throw InputError(file_, line, field, problem);
}

void YamlReader::RequireMap(const YAML::Node& node, const std::string& field) const {
  if (!node.IsMap()) Fail(node, field, std::string("expected a map, got ") + Describe(node));
}

void YamlReader::RequireSequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) {
    Fail(node, field, std::string("expected a sequence, got ") + Describe(node));
  }
}

void YamlReader::AllowKeys(const YAML::Node& map, const std::string& field,
                           std::initializer_list<const char*> allowed) const {
  AllowKeys(map, field, std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::AllowKeys(const YAML::Node& map, const std::string& field,
                           const std::vector<std::string>& allowed) const {
  RequireMap(map, field);
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (const std::string& name : allowed) known = known || key == name;
    if (!known) {
      std::string list;
      for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
      Fail(entry.first, Join(field, key), "unknown key (allowed: " + list + ")");
    }
  }
}

double YamlReader::Number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsDefined() || !node.IsScalar()) {
    Fail(node, field, "expected a number, got " + Describe(node));
  }
  const std::string& text = node.Scalar();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (!ParseDecimal(text) && std::isfinite(value) && end != text.c_str() && *end == '\0') {
    Fail(node, field, "expected a decimal number, got " + Describe(node));  // e.g. 0x10
  }
  if (text.empty() || end == text.c_str() || *end != '\0') {
    // YAML's own spellings of infinity and NaN are rejected below with a clearer reason.
    if (text == ".nan" || text == ".NaN" || text == ".NAN") {
      Fail(node, field, "expected a finite number, got " + Describe(node));
    }
    if (text == ".inf" || text == "-.inf" || text == "+.inf" || text == ".Inf" || text == "-.Inf") {
      Fail(node, field, "expected a finite number, got " + Describe(node));
    }
    Fail(node, field, "expected a number, got " + Describe(node));
  }
  if (!std::isfinite(value)) {
    Fail(node, field, "expected a finite number, got " + Describe(node));
  }
  // ROS's convention (xacro, UR's joint_limits.yaml): the number times π/180, as
  // Python's math.radians
  if (node.Tag() == "!degrees") return value * (M_PI / 180.0);
  return value;
}

long long YamlReader::Integer(const YAML::Node& node, const std::string& field) const {
  RequireNoAngleTag(*this, node, field, "a count");
  const double value = Number(node, field);
  if (value != std::floor(value) || std::abs(value) > 9.0e15) {
    Fail(node, field, "expected an integer, got " + Describe(node));
  }
  return static_cast<long long>(value);
}

bool YamlReader::Bool(const YAML::Node& node, const std::string& field) const {
  RequireNoAngleTag(*this, node, field, "true or false");
  if (node.IsDefined() && node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  Fail(node, field, "expected true or false, got " + Describe(node));
}

std::string YamlReader::String(const YAML::Node& node, const std::string& field) const {
  RequireNoAngleTag(*this, node, field, "a string");
  if (!node.IsDefined() || !node.IsScalar() || node.Scalar().empty()) {
    Fail(node, field, "expected a non-empty string, got " + Describe(node));
  }
  return node.Scalar();
}

std::vector<double> YamlReader::Numbers(const YAML::Node& node, const std::string& field,
                                        int count) const {
  if (!node.IsSequence()) {
    Fail(node, field,
         (count >= 0 ? "expected " + std::to_string(count) + " numbers"
                     : std::string("expected a sequence of numbers")) +
             ", got " + Describe(node));
  }
  if (count >= 0 && static_cast<int>(node.size()) != count) {
    Fail(node, field,
         "expected " + std::to_string(count) + " numbers, got " + std::to_string(node.size()));
  }
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) values.push_back(Number(node[i], Index(field, i)));
  return values;
}

}  // namespace lc3sim::scenario
