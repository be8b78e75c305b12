#pragma once
// CSV text helpers for tests that compare or edit trace.csv files as text.
#include <sstream>
#include <string>
#include <vector>

namespace lc3sim::test {

// `csv` without the columns whose header name holds `part` (every row, by header position).
inline std::string WithoutColumns(const std::string& csv, const std::string& part) {
  std::stringstream lines(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(lines, line)) {
    std::stringstream cells(line);
    std::string cell, kept;
    for (size_t i = 0; std::getline(cells, cell, ','); ++i) {
      if (keep.size() <= i) keep.push_back(cell.find(part) == std::string::npos);
      if (keep[i]) kept += (kept.empty() ? "" : ",") + cell;
    }
    out += kept + "\n";
  }
  return out;
}

}  // namespace lc3sim::test
