// Per run outputs: trace.csv and metrics.json.
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

#include "lc3sim/batch/output_folder.h"
#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/decimal.h"
#include "lc3sim/common/safe_name.h"
#include "lc3sim/metrics/metrics_json.h"

namespace lc3sim::batch {
namespace {

// A chain's per-joint columns (trace.csv `<field>.<joint>`) and the record values of each:
// the measured state and the command; the simulated state only where it differs from the
// measured one; the motors' effort where an engine was stepped (not in a replay).
std::vector<std::pair<const char*, const std::vector<double>*>> JointFields(
    const runner::RunRecord& record, const runner::ChainRecord& c) {
  std::vector<std::pair<const char*, const std::vector<double>*>> fields = {
      {"q", &c.q}, {"dq", &c.dq}, {"dq_cmd", &c.dq_cmd}};
  if (!record.measurement_is_exact) {
    fields.emplace_back("q_true", &c.true_q);
    fields.emplace_back("dq_true", &c.true_dq);
  }
  if (!c.effort.empty()) fields.emplace_back("effort", &c.effort);
  return fields;
}

}  // namespace

std::string TraceCsv(const runner::RunRecord& record) {
  const Eigen::Vector3d kNoPosition = Eigen::Vector3d::Constant(std::nan(""));
  const Eigen::Vector4d kNoQuaternion = Eigen::Vector4d::Constant(std::nan(""));
  std::string out = "t";
  std::vector<std::vector<std::pair<const char*, const std::vector<double>*>>> fields;
  for (const auto& c : record.chains) {
    fields.push_back(JointFields(record, c));
    for (const auto& [field, values] : fields.back()) {
      for (const auto& joint : c.joint_names) out += "," + c.name + "." + field + "." + joint;
    }
    for (const char* field : {"pos_err", "ori_err", "ee_x", "ee_y", "ee_z", "ref_x", "ref_y",
                              "ref_z", "ref_qw", "ref_qx", "ref_qy", "ref_qz", "target", "status"})
      out += "," + c.name + "." + field;
  }
  out += "\n";
  const size_t steps = record.t.size();
  out.reserve(out.size() + steps * 16 * (1 + record.chains.size() * 30));
  for (size_t k = 0; k < steps; ++k) {
    AppendShortestDecimal(out, record.t[k]);
    for (size_t chain = 0; chain < record.chains.size(); ++chain) {
      const runner::ChainRecord& c = record.chains[chain];
      if (k >= c.position_error.size()) break;  // a failed run's last partial step
      const size_t n = static_cast<size_t>(c.dof);
      for (const auto& [field, values] : fields[chain]) {
        for (size_t i = 0; i < n; ++i) {
          out += ',';
          // NaN where a failed run stopped before the step's effort was read
          AppendShortestDecimal(out,
                                k * n + i < values->size() ? (*values)[k * n + i] : std::nan(""));
        }
      }
      // a record built without the reference (not by runner::ExecuteRun) writes NaN
      const bool has_reference = k < c.reference_position.size();
      const Eigen::Vector3d p_R = has_reference ? c.reference_position[k] : kNoPosition;
      const Eigen::Vector4d q_R = has_reference ? c.reference_quaternion[k] : kNoQuaternion;
      for (double value :
           {c.position_error[k], c.orientation_error[k], c.ee_position[k].x(), c.ee_position[k].y(),
            c.ee_position[k].z(), p_R.x(), p_R.y(), p_R.z(), q_R[0], q_R[1], q_R[2], q_R[3]}) {
        out += ',';
        AppendShortestDecimal(out, value);
      }
      out += ',';
      out += std::to_string(c.segment[k]);
      out += ',';
      out += control::ToString(c.status[k]);
    }
    out += '\n';
  }
  return out;
}

std::filesystem::path RunFolder(const std::string& out_dir, const std::string& id) {
  namespace fs = std::filesystem;
  if (!IsSafeName(id, kMaxRunIdLength) || IsReservedOutputName(id)) {
    throw std::runtime_error("run id '" + id + "' cannot name a folder inside " + out_dir);
  }
  const fs::path folder = fs::path(out_dir) / id;
  std::error_code error;
  const fs::file_status status = fs::symlink_status(folder, error);
  if (fs::is_symlink(status)) {
    throw std::runtime_error(folder.string() +
                             " is a symbolic link; lc3sim writes only into folders of its own");
  }
  if (fs::exists(status) && !fs::is_directory(status))
    throw std::runtime_error(folder.string() + " exists and is not a folder");
  return folder;
}

namespace {

// A run folder holds that run's outputs only: a trace.csv of an earlier run of the same id
// (a re-run with --no-trace, or one whose trace could not be written) would be drawn by
// `plot` and `render` as this run's. Where it cannot be removed, the run is failed saying so.
// Only a file (or a symbolic link, not what it points to) is removed: anything else there
// is not a trace `plot` could read.
void RemoveEarlierTrace(const std::filesystem::path& trace, metrics::RunMetrics& run) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::symlink_status(trace, error);
  if (!fs::is_regular_file(status) && !fs::is_symlink(status)) return;
  fs::remove(trace, error);
  if (!error) return;
  run.failed = true;
  const std::string problem =
      "an earlier run's trace.csv could not be removed (" + error.message() + ")";
  run.failure = run.failure.empty() ? problem : run.failure + "; " + problem;
}

}  // namespace

// Lexical, so a run folder reached through a link may give a path that does not lead back:
// `plot` and `render` check the file they find against the trace.
std::string PathFromFolder(const std::filesystem::path& folder, const std::string& file) {
  std::error_code from_error, to_error;
  const std::filesystem::path from = std::filesystem::absolute(folder, from_error);
  const std::filesystem::path to = std::filesystem::absolute(file, to_error);
  if (from_error || to_error) return "";
  return to.lexically_normal().lexically_relative(from.lexically_normal()).generic_string();
}

void WriteRunOutputs(const std::string& out_dir, metrics::RunMetrics& run,
                     const runner::RunRecord& record, bool write_trace,
                     const std::string& final_out_dir) {
  const std::filesystem::path folder = RunFolder(out_dir, run.run);
  // an earlier run's metrics.json goes first: killed between the two files, the folder
  // holds a trace without metrics (which plot and check refuse), never the new trace
  // under the old metrics
  std::error_code ignored;
  std::filesystem::remove(folder / "metrics.json", ignored);
  bool trace_written = false;
  if (write_trace) {
    try {
      WriteFileAtomically((folder / "trace.csv").string(), TraceCsv(record));
      trace_written = true;
    } catch (const std::exception& error) {
      // the metrics are still worth keeping: the run is failed with the reason
      run.failed = true;
      run.failure = std::string("trace.csv not written: ") + error.what();
    }
  }
  if (!trace_written) RemoveEarlierTrace(folder / "trace.csv", run);
  // from where the folder will be read: a report moves its staging folder into place
  run.scenario_file_from_run = PathFromFolder(
      final_out_dir.empty() ? folder : std::filesystem::path(final_out_dir) / run.run,
      run.scenario_file);
  metrics::WriteMetricsJson((folder / "metrics.json").string(), run);
}

}  // namespace lc3sim::batch
