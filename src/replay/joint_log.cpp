#include "lc3sim/replay/joint_log.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include <Eigen/Geometry>

#include "lc3sim/common/decimal.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/common/input_file.h"
#include "lc3sim/common/split.h"

namespace lc3sim::replay {
namespace {

constexpr std::array<const char*, 7> kReferenceFields{"ref_x",  "ref_y",  "ref_z", "ref_qw",
                                                      "ref_qx", "ref_qy", "ref_qz"};

// Where each value a chain needs is in a row; -1 when absent.
struct ChainColumns {
  std::vector<int> q, dq, dq_cmd;
  std::array<int, 7> reference{-1, -1, -1, -1, -1, -1, -1};
};

struct Layout {
  char separator = ',';
  size_t columns = 0;
  int t = -1;
  std::vector<std::string> names;
  std::vector<ChainColumns> chains;
  std::string note;  ///< columns of chains the scenario does not have, or ""
};

// The separator of a log's fields, from its header: a comma, else a tab, else a semicolon
// (spreadsheet exports in locales with a decimal comma).
char SeparatorOf(const std::string& header) {
  for (const char separator : {',', '\t', ';'}) {
    if (header.find(separator) != std::string::npos) return separator;
  }
  return ',';
}

// The fields of one line: split at `separator`, each without the spaces around it and
// without one pair of double quotes around it ("t", as R's write.csv and many loggers
// write names). A quoted field may not hold the separator: no name or number does.
std::vector<std::string> Fields(const std::string& line, char separator) {
  std::vector<std::string> fields = SplitAt(line, separator);
  for (std::string& field : fields) {
    field = TrimSpaces(field);
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
      field = field.substr(1, field.size() - 2);
  }
  return fields;
}

std::string Column(size_t index, const std::string& name) {
  return "column " + std::to_string(index + 1) + " (" + name + ")";
}

// Joint columns of one kind ("q.", "dq.", "dq_cmd."): the chain's joint name or nothing.
bool IsJointColumn(const std::string& name, const std::string& chain, const char* kind,
                   std::string& joint) {
  const std::string prefix = chain + "." + kind;
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  joint = name.substr(prefix.size());
  return true;
}

// Refuses a q, dq or dq_cmd column of a scenario chain whose joint that chain does not
// have. A joint column of another chain (the other arm of a two-arm log replayed on one
// arm's scenario) is no error: its chain's name is returned, for a note; "" otherwise.
std::string OtherChainOf(const std::string& path, int line, size_t index, const std::string& name,
                         const scenario::Scenario& s) {
  for (const scenario::ChainSpec& chain : s.chains) {
    for (const char* kind : {"q.", "dq.", "dq_cmd."}) {
      std::string joint;
      if (!IsJointColumn(name, chain.name, kind, joint)) continue;
      std::string joints;
      for (const auto& j : chain.chain_model->joints()) {
        if (j.name == joint) return "";
        joints += (joints.empty() ? "" : ", ") + j.name;
      }
      throw InputError(
          path, line, Column(index, name),
          "chain '" + chain.name + "' has no joint '" + joint + "' (its joints: " + joints + ")");
    }
  }
  for (const char* kind : {".q.", ".dq.", ".dq_cmd."}) {
    const size_t at = name.find(kind);
    if (at != std::string::npos && at > 0) return name.substr(0, at);
  }
  return "";
}

// "log.csv:1: header: the columns of chain 'left' (21), which the scenario does not have
// (its chains: right), are not replayed": a chain misspelt in the scenario is then also
// named by the error for its own missing columns.
std::string OtherChainsNote(const std::string& path, int line,
                            const std::map<std::string, int>& other_chains,
                            const scenario::Scenario& s) {
  std::string names, chains;
  for (const auto& [chain, columns] : other_chains)
    names += (names.empty() ? "'" : ", '") + chain + "' (" + std::to_string(columns) + ")";
  for (const auto& chain : s.chains) chains += (chains.empty() ? "" : ", ") + chain.name;
  return InputError(path, line, "header",
                    std::string("the columns of chain") + (other_chains.size() == 1 ? " " : "s ") +
                        names + ", which the scenario does not have (its chains: " + chains +
                        "), are not replayed")
      .what();
}

// The column of each name; -1 for the absent ones.
std::vector<int> Lookup(const std::map<std::string, int>& index,
                        const std::vector<std::string>& names) {
  std::vector<int> found;
  for (const std::string& name : names) {
    const auto it = index.find(name);
    found.push_back(it == index.end() ? -1 : it->second);
  }
  return found;
}

// All of `columns` present, or (when `optional`) none; else the first missing one is named.
void RequireAll(const std::string& path, int line, const std::vector<int>& columns,
                const std::vector<std::string>& names, bool optional, const std::string& why) {
  bool any = false;
  for (int column : columns) any = any || column >= 0;
  if (optional && !any) return;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] < 0)
      throw InputError(path, line, "header", "missing column '" + names[i] + "'" + why);
  }
}

std::vector<std::string> Prefixed(const std::string& chain, const char* kind,
                                  const kinematics::ChainModel& model) {
  std::vector<std::string> names;
  for (const auto& joint : model.joints()) names.push_back(chain + "." + kind + joint.name);
  return names;
}

ChainColumns FindChainColumns(const std::string& path, int line,
                              const std::map<std::string, int>& index,
                              const scenario::ChainSpec& chain, bool log_reference) {
  ChainColumns columns;
  const std::vector<std::string> q = Prefixed(chain.name, "q.", *chain.chain_model);
  const std::vector<std::string> dq = Prefixed(chain.name, "dq.", *chain.chain_model);
  const std::vector<std::string> cmd = Prefixed(chain.name, "dq_cmd.", *chain.chain_model);
  columns.q = Lookup(index, q);
  columns.dq = Lookup(index, dq);
  columns.dq_cmd = Lookup(index, cmd);
  RequireAll(path, line, columns.q, q, false, "");
  // a driver that publishes positions only: say how to get the velocities the controllers need
  RequireAll(path, line, columns.dq, dq, false,
             " (the controllers need the measured velocities; a log of positions only can "
             "estimate them by central differences of q, e.g. numpy.gradient(q, t, axis=0))");
  RequireAll(path, line, columns.dq_cmd, cmd, true,
             " (a chain's recorded command needs every joint)");
  if (log_reference) {
    std::vector<std::string> names;
    for (const char* field : kReferenceFields) names.push_back(chain.name + "." + field);
    const std::vector<int> found = Lookup(index, names);
    RequireAll(path, line, found, names, false, " (--reference log)");
    std::copy(found.begin(), found.end(), columns.reference.begin());
  }
  return columns;
}

// The header, on line `line` of the file (after any comment lines).
Layout ReadHeader(const std::string& header, const std::string& path, int line,
                  const scenario::Scenario& s, bool log_reference) {
  Layout layout;
  layout.separator = SeparatorOf(header);
  layout.names = Fields(header, layout.separator);
  layout.columns = layout.names.size();
  std::map<std::string, int> index;
  std::map<std::string, int> other_chains;  // chain → its joint columns
  for (size_t i = 0; i < layout.names.size(); ++i) {
    const std::string& name = layout.names[i];
    if (!index.emplace(name, static_cast<int>(i)).second)
      throw InputError(path, line, Column(i, name), "the column appears twice");
    const std::string other = OtherChainOf(path, line, i, name, s);
    if (!other.empty()) ++other_chains[other];
  }
  if (!other_chains.empty()) layout.note = OtherChainsNote(path, line, other_chains, s);
  const auto t = index.find("t");
  if (t == index.end()) throw InputError(path, line, "header", "missing column 't'");
  layout.t = t->second;
  for (const scenario::ChainSpec& chain : s.chains)
    layout.chains.push_back(FindChainColumns(path, line, index, chain, log_reference));
  // recorded commands for every chain or for none, so that they make one run
  for (size_t c = 1; c < layout.chains.size(); ++c) {
    const bool has = !layout.chains[c].dq_cmd.empty() && layout.chains[c].dq_cmd[0] >= 0;
    const bool first = !layout.chains[0].dq_cmd.empty() && layout.chains[0].dq_cmd[0] >= 0;
    if (has != first) {
      const scenario::ChainSpec& missing = s.chains[has ? 0 : c];
      throw InputError(path, line, "header",
                       "missing column '" +
                           Prefixed(missing.name, "dq_cmd.", *missing.chain_model)[0] +
                           "' (recorded commands are needed for every chain or for none)");
    }
  }
  return layout;
}

}  // namespace

namespace {

// One row's values, checked: finite decimal numbers in the columns a replay reads.
class Row {
 public:
  Row(const std::string& path, int line, const Layout& layout, const std::string& text)
      : path_(path), line_(line), layout_(layout), fields_(Fields(text, layout.separator)) {
    if (fields_.size() != layout.columns) {
      throw InputError(path, line, "row",
                       "expected " + std::to_string(layout.columns) +
                           " fields like the header, got " + std::to_string(fields_.size()));
    }
  }

  double Value(int column) const {
    const std::string& text = fields_[column];
    const std::optional<double> value = ParseDecimal(text);
    if (!value) {
      const bool decimal_comma = text.find(',') != std::string::npos;  // ';' separates
      throw InputError(path_, line_, Column(column, layout_.names[column]),
                       "not a finite number, got '" + text + "'" +
                           (decimal_comma ? " (a decimal comma? write numbers with a point)" : ""));
    }
    return *value;
  }

  void Append(const std::vector<int>& columns, std::vector<double>& out) const {
    for (int column : columns) out.push_back(Value(column));
  }

  // The reference pose of the ref_* columns; the quaternion must be a unit one.
  Eigen::Isometry3d Pose(const std::array<int, 7>& columns) const {
    Eigen::Quaterniond rotation(Value(columns[3]), Value(columns[4]), Value(columns[5]),
                                Value(columns[6]));
    if (std::abs(rotation.norm() - 1.0) > 1e-6) {
      throw InputError(path_, line_, Column(columns[3], layout_.names[columns[3]]),
                       "ref_qw … ref_qz is not a unit quaternion, its norm is " +
                           std::to_string(rotation.norm()));
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotation.normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(Value(columns[0]), Value(columns[1]), Value(columns[2]));
    return X;
  }

 private:
  const std::string& path_;
  int line_;
  const Layout& layout_;
  std::vector<std::string> fields_;
};

// A time in the shortest digits that read back as the same double: two times that differ
// show different digits (six fixed decimals showed 1 µs steps as equal).
std::string Seconds(double t) {
  std::string text;
  AppendShortestDecimal(text, t);
  return text + " s";
}

void ReadRow(const Row& row, int line, const Layout& layout, bool log_reference, JointLog& log) {
  const double t = row.Value(layout.t);
  if (!log.states.t.empty() && !(t > log.states.t.back())) {
    const bool repeated = t == log.states.t.back();
    throw InputError(log.file, line, Column(layout.t, "t"),
                     "time does not increase: " + Seconds(t) + " after " +
                         Seconds(log.states.t.back()) + " on line " +
                         std::to_string(log.line.back()) +
                         (repeated ? " (a clock coarser than the log's rate? every row needs "
                                     "its own time)"
                                   : ""));
  }
  log.states.t.push_back(t);
  log.line.push_back(line);
  for (size_t c = 0; c < layout.chains.size(); ++c) {
    const ChainColumns& columns = layout.chains[c];
    runner::RecordedChain& chain = log.states.chains[c];
    row.Append(columns.q, chain.q);
    row.Append(columns.dq, chain.dq);
    if (log.has_commands()) row.Append(columns.dq_cmd, log.dq_cmd[c]);
    if (log_reference) chain.X_WR.push_back(row.Pose(columns.reference));
  }
}

// A line to skip: a comment (its first character other than a space is '#'), or an empty
// line after the last row (editors and exporters end files with them).
bool SkippedLine(const std::string& content, const std::string& text, size_t next) {
  const size_t first = content.find_first_not_of(" \t");
  if (first != std::string::npos) return content[first] == '#';
  return text.find_first_not_of(" \t\r\n", next) == std::string::npos;
}

// numpy.savetxt(…, header=…) writes the header as a comment, "# t,arm.q.…": lc3sim skips it
// and reads the first row as the header.
bool LooksLikeACommentedHeader(const std::string& line) {
  const size_t hash = line.find('#');
  const size_t t = line.find_first_not_of("# \t", hash);
  return t != std::string::npos && line.compare(t, 2, "t,") == 0 &&
         line.find(".q.") != std::string::npos;
}

// ReadHeader(), with a hint when the line before looked like the header in a comment.
Layout ReadHeaderAfter(const std::string& content, const std::string& path, int line,
                       int commented_header, const scenario::Scenario& scenario,
                       bool log_reference) {
  try {
    return ReadHeader(content, path, line, scenario, log_reference);
  } catch (const InputError& error) {
    if (commented_header == 0) throw;
    throw InputError(error.file(), error.line(), error.field(),
                     error.problem() + " (line " + std::to_string(commented_header) +
                         " looks like the header, written as a comment, as numpy.savetxt "
                         "writes it: remove its '# ')");
  }
}

}  // namespace

JointLog ParseJointLog(const std::string& text, const std::string& path,
                       const scenario::Scenario& scenario, bool log_reference) {
  JointLog log;
  log.file = path;
  // a UTF-8 byte-order mark (spreadsheet exports) is not part of the first column's name
  size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int line = 0;
  int header_line = 0;   // 0 until the header is read
  int last_comment = 0;  // a comment line before it that reads like a header (numpy's)
  // a replay records every row as a run records its steps, within the same limit
  const size_t max_rows = static_cast<size_t>(scenario::MaxRecordedSteps(scenario));
  Layout layout;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string content = text.substr(start, end - start);
    if (!content.empty() && content.back() == '\r') content.pop_back();
    start = end + 1;
    ++line;
    if (SkippedLine(content, text, start)) {
      if (header_line == 0 && last_comment == 0 && LooksLikeACommentedHeader(content))
        last_comment = line;
      continue;
    }
    if (header_line == 0) {
      layout = ReadHeaderAfter(content, path, line, last_comment, scenario, log_reference);
      header_line = line;
      if (!layout.note.empty()) log.notes.push_back(layout.note);
      log.states.chains.resize(layout.chains.size());
      const auto& first = layout.chains.empty() ? ChainColumns{} : layout.chains[0];
      if (!first.dq_cmd.empty() && first.dq_cmd[0] >= 0) log.dq_cmd.resize(layout.chains.size());
      continue;
    }
    if (content.empty()) throw InputError(path, line, "row", "empty line");
    if (log.states.t.size() == max_rows) {
      throw InputError(path, line, "row",
                       "more than " + std::to_string(max_rows) +
                           " rows: a run of this scenario records at most that many steps "
                           "(10⁷, and 5·10⁷ values, 400 MB, over its joints); split the log");
    }
    ReadRow(Row(path, line, layout, content), line, layout, log_reference, log);
  }
  if (header_line == 0)
    throw InputError(path, 1, "header", "no header: the file is empty or holds only comments");
  if (log.states.t.empty())
    throw InputError(path, header_line + 1, "row", "no rows after the header");
  log.t0 = log.states.t.front();
  for (double& t : log.states.t) t -= log.t0;  // exact for a log starting at 0 (a trace)
  return log;
}

JointLog ReadJointLog(const std::string& path, const scenario::Scenario& scenario,
                      bool log_reference) {
  return ParseJointLog(ReadInputFile(path, InputLimits::kTraceBytes, "log"), path, scenario,
                       log_reference);
}

}  // namespace lc3sim::replay
