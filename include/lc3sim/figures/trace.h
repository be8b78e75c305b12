#pragma once
/// \file
/// A run's trace.csv (README, "Outputs") read back as columns: `t`, then per chain
/// `<chain>.q.<joint>`, `<chain>.dq.<joint>`, `<chain>.dq_cmd.<joint>`, `<chain>.pos_err`,
/// `<chain>.ori_err`, `<chain>.ee_x/ee_y/ee_z` and the text column `<chain>.status`.

#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace lc3sim::figures {

/// The columns of one trace.csv, one entry per control step. Immutable after loading.
class Trace {
 public:
  /// Reads `path`. Throws InputError naming the file (and line) when it is missing, has no
  /// `t` column, a row with the wrong number of cells, or a cell that is not a number
  /// (the step-status columns, a name ending in `.status` and a first cell that is not a
  /// number, hold text and are not kept; a joint named `status` stays a number column).
  static Trace Load(const std::string& path);

  const std::string& file() const { return file_; }
  /// Number of rows (control steps).
  size_t rows() const { return rows_; }
  /// Header names in file order.
  const std::vector<std::string>& column_names() const { return names_; }
  bool has_column(const std::string& name) const { return numbers_.count(name) > 0; }

  /// The numeric column `name` (rows() values). Throws InputError `file:1: name: no such
  /// column …` listing what the trace has for the same chain when it is missing.
  const std::vector<double>& Column(const std::string& name) const;
  /// Time of each row [s].
  const std::vector<double>& times() const { return Column("t"); }
  double start_time() const;  ///< [s]
  double end_time() const;    ///< [s]
  /// Control period: time between the first two rows [s] (0 for a single row).
  double step() const;

  /// The change of `chain`'s command of `joint` per step of `dt`, (q̇_u[k] − q̇_u[k−1]) / dt,
  /// what the actuator sees: the first against the start velocity, as the metrics'
  /// command_change takes it (the simulated state's, `dq_true`, where the measurement was
  /// not exact; else `dq`'s first row). [rad/s²] (rows())
  std::vector<double> CommandChange(const std::string& chain, const std::string& joint,
                                    double dt) const;
  /// The command's jerk, metrics::CommandJerk() (the jerk of jerk_rms): the second
  /// difference of q̇_u over dt², NaN for the first two rows. [rad/s³] (rows())
  std::vector<double> CommandJerk(const std::string& chain, const std::string& joint,
                                  double dt) const;

  /// The row nearest to time `t` [s], or nullopt when t lies before the first row or more
  /// than one step after the last.
  std::optional<size_t> FindRow(double t) const;

 private:
  std::string file_;
  size_t rows_ = 0;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::vector<double>> numbers_;
};

}  // namespace lc3sim::figures
