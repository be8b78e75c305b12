// Per run outputs: trace.csv and metrics.json.
#include <array>
#include <charconv>
#include <filesystem>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/metrics/metrics_json.h"

namespace lc3sim::batch {
namespace {

void Append(std::string& out, double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 10);
  out.append(buffer, result.ptr);
}

}  // namespace

std::string TraceCsv(const runner::RunRecord& record) {
  std::string out = "t";
  // the simulated state only when it differs from the measured one
  const std::vector<const char*> fields =
      record.measurement_is_exact
          ? std::vector<const char*>{"q", "dq", "dq_cmd"}
          : std::vector<const char*>{"q", "dq", "dq_cmd", "q_true", "dq_true"};
  for (const auto& c : record.chains) {
    for (const char* field : fields) {
      for (const auto& joint : c.joint_names) out += "," + c.name + "." + field + "." + joint;
    }
    for (const char* field : {"pos_err", "ori_err", "ee_x", "ee_y", "ee_z", "status"})
      out += "," + c.name + "." + field;
  }
  out += "\n";
  const size_t steps = record.t.size();
  out.reserve(out.size() + steps * 16 * (1 + record.chains.size() * 30));
  for (size_t k = 0; k < steps; ++k) {
    Append(out, record.t[k]);
    for (const auto& c : record.chains) {
      if (k >= c.position_error.size()) break;  // a failed run's last partial step
      const int n = c.dof;
      const std::array<const std::vector<double>*, 5> values{&c.q, &c.dq, &c.dq_cmd, &c.true_q,
                                                             &c.true_dq};
      for (size_t f = 0; f < fields.size(); ++f) {
        const std::vector<double>* field = values[f];
        for (int i = 0; i < n; ++i) {
          out += ',';
          Append(out, (*field)[k * n + i]);
        }
      }
      for (double value : {c.position_error[k], c.orientation_error[k], c.ee_position[k].x(),
                           c.ee_position[k].y(), c.ee_position[k].z()}) {
        out += ',';
        Append(out, value);
      }
      out += ',';
      out += control::ToString(c.status[k]);
    }
    out += '\n';
  }
  return out;
}

void WriteRunOutputs(const std::string& out_dir, const metrics::RunMetrics& run,
                     const runner::RunRecord& record, bool write_trace) {
  const std::filesystem::path folder = std::filesystem::path(out_dir) / run.run;
  if (write_trace) WriteFileAtomically((folder / "trace.csv").string(), TraceCsv(record));
  metrics::WriteMetricsJson((folder / "metrics.json").string(), run);
}

}  // namespace lc3sim::batch
