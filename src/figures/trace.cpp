#include "lc3sim/figures/trace.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lc3sim/common/input_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/common/split.h"
#include "lc3sim/metrics/metrics.h"

namespace lc3sim::figures {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The lines of a text, one at a time, without their '\r' (files written on Windows).
struct LineReader {
  const std::string& text;
  size_t position = 0;
  int number = 0;  ///< of the line last read, 1-based

  bool Next(std::string& line) {
    if (position >= text.size()) return false;
    size_t end = text.find('\n', position);
    if (end == std::string::npos) end = text.size();
    line.assign(text, position, end - position);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    position = end + 1;
    ++number;
    return true;
  }
};

// Which columns are the text column `<chain>.status`: a name ending in `.status` whose first
// cell is not a number. The name alone is not enough: a joint named `status` has the numeric
// column `<chain>.q.status`, and a chain's name may hold '.', so the kinds cannot tell them
// apart either. A step status is a word (`ok`, `recovered`, …), never a number.
std::vector<bool> StatusColumns(const std::vector<std::string>& names,
                                const std::vector<std::string>& first_row) {
  std::vector<bool> text(names.size(), false);
  for (size_t c = 0; c < names.size(); ++c) {
    if (!EndsWith(names[c], ".status")) continue;
    const std::string cell = c < first_row.size() ? first_row[c] : "";
    char* end = nullptr;
    std::strtod(cell.c_str(), &end);
    text[c] = !cell.empty() && end != cell.c_str() + cell.size();
  }
  return text;
}

// Why a trace is not there: a run folder with its metrics.json but no trace was made with
// --no-trace; anything else has not been run.
std::string MissingTraceProblem(const std::string& path) {
  const std::filesystem::path metrics = std::filesystem::path(path).parent_path() / "metrics.json";
  if (std::filesystem::exists(metrics)) {
    return "no trace: the run was made with --no-trace; run it again without --no-trace to "
           "draw it";
  }
  return "cannot open the trace (run `lc3sim run` first?)";
}

}  // namespace

Trace Trace::Load(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", MissingTraceProblem(path));
  const std::string text = ReadInputFile(path, InputLimits::kTraceBytes, "trace");

  Trace trace;
  trace.file_ = path;
  LineReader lines{text};
  std::string line;
  if (!lines.Next(line) || line.empty()) throw InputError(path, 1, "", "no header line");
  trace.names_ = SplitAt(line, ',');
  if (trace.names_.front() != "t") {
    throw InputError(path, 1, "t",
                     "the first column must be 't', got '" + trace.names_.front() + "'");
  }
  // numeric columns in file order; text columns map to nullptr, told by the first row of
  // data (read ahead on a copy of the reader)
  std::vector<std::string> first_row;
  for (LineReader ahead = lines; first_row.empty() && ahead.Next(line);) {
    if (!line.empty()) first_row = SplitAt(line, ',');
  }
  const std::vector<bool> text_columns = StatusColumns(trace.names_, first_row);
  std::vector<std::vector<double>*> targets;
  for (size_t c = 0; c < trace.names_.size(); ++c) {
    const std::string& name = trace.names_[c];
    if (text_columns[c]) {
      targets.push_back(nullptr);
      continue;
    }
    if (trace.numbers_.count(name) > 0) throw InputError(path, 1, name, "column appears twice");
    targets.push_back(&trace.numbers_[name]);
  }
  const size_t expected_rows = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  for (std::vector<double>* column : targets) {
    if (column != nullptr) column->reserve(expected_rows);
  }

  while (lines.Next(line)) {
    if (line.empty()) continue;
    size_t start = 0;
    size_t cell = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      const size_t stop = comma == std::string::npos ? line.size() : comma;
      if (cell >= targets.size()) {
        throw InputError(path, lines.number, "",
                         "more than " + std::to_string(targets.size()) + " cells (the header has " +
                             std::to_string(targets.size()) + " columns)");
      }
      if (targets[cell] != nullptr) {
        const std::string value(line, start, stop - start);
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size()) {
          throw InputError(path, lines.number, trace.names_[cell],
                           "expected a number, got '" + value + "'");
        }
        targets[cell]->push_back(number);
      }
      ++cell;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (cell != targets.size()) {
      throw InputError(
          path, lines.number, "",
          "expected " + std::to_string(targets.size()) + " cells, got " + std::to_string(cell));
    }
    ++trace.rows_;
  }
  if (trace.rows_ == 0) throw InputError(path, 2, "", "the trace has no rows");
  return trace;
}

const std::vector<double>& Trace::Column(const std::string& name) const {
  const auto found = numbers_.find(name);
  if (found != numbers_.end()) return found->second;
  // list the columns of the same chain (the part before the first '.'), or all chains
  const std::string chain = name.substr(0, name.find('.'));
  std::string same_chain, chains;
  for (const std::string& column : names_) {
    const std::string prefix = column.substr(0, column.find('.'));
    if (column.find('.') != std::string::npos && prefix == chain) {
      same_chain += (same_chain.empty() ? "" : ", ") + column;
    }
    if (column.find('.') != std::string::npos &&
        chains.find("'" + prefix + "'") == std::string::npos) {
      chains += (chains.empty() ? "'" : ", '") + prefix + "'";
    }
  }
  throw InputError(
      file_, 1, name,
      "no such column in the trace; " +
          (same_chain.empty() ? "its chains are " + (chains.empty() ? std::string("none") : chains)
                              : "chain '" + chain + "' has " + same_chain));
}

double Trace::start_time() const { return times().front(); }
double Trace::end_time() const { return times().back(); }
double Trace::step() const { return rows_ > 1 ? times()[1] - times()[0] : 0.0; }

std::vector<double> Trace::CommandChange(const std::string& chain, const std::string& joint,
                                         double dt) const {
  const std::vector<double>& dq_cmd = Column(chain + ".dq_cmd." + joint);
  const std::string true_dq = chain + ".dq_true." + joint;
  const double start = Column(has_column(true_dq) ? true_dq : chain + ".dq." + joint).front();
  std::vector<double> change(dq_cmd.size());
  for (size_t k = 0; k < dq_cmd.size(); ++k)
    change[k] = (dq_cmd[k] - (k > 0 ? dq_cmd[k - 1] : start)) / dt;
  return change;
}

std::vector<double> Trace::CommandJerk(const std::string& chain, const std::string& joint,
                                       double dt) const {
  const std::vector<double>& dq_cmd = Column(chain + ".dq_cmd." + joint);
  std::vector<double> jerk(dq_cmd.size(), std::nan(""));
  for (size_t k = 2; k < dq_cmd.size(); ++k)
    jerk[k] = metrics::CommandJerk(dq_cmd[k], dq_cmd[k - 1], dq_cmd[k - 2], dt);
  return jerk;
}

std::optional<size_t> Trace::FindRow(double t) const {
  const std::vector<double>& time = times();
  const double tolerance = 1e-9 * std::max(1.0, std::abs(t));
  if (!std::isfinite(t) || t < time.front() - tolerance || t > time.back() + step() + tolerance) {
    return std::nullopt;
  }
  const auto upper = std::lower_bound(time.begin(), time.end(), t);
  if (upper == time.end()) return rows_ - 1;
  if (upper == time.begin()) return 0;
  const auto lower = upper - 1;
  return static_cast<size_t>((t - *lower <= *upper - t ? lower : upper) - time.begin());
}

}  // namespace lc3sim::figures
