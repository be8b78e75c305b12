#include "lc3sim/kinematics/joint_limits.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace lc3sim::kinematics {

JointLimits LimitsFromChain(const ChainModel& chain) {
  const int n = chain.dof();
  const double inf = std::numeric_limits<double>::infinity();
  JointLimits limits;
  limits.q_min.resize(n);
  limits.q_max.resize(n);
  limits.dq_min.resize(n);
  limits.dq_max.resize(n);
  limits.ddq_min = Eigen::VectorXd::Constant(n, -inf);
  limits.ddq_max = Eigen::VectorXd::Constant(n, inf);
  limits.effort.resize(n);
  limits.jerk_max = Eigen::VectorXd::Constant(n, inf);
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints()[i];
    limits.q_min[i] = joint.lower;
    limits.q_max[i] = joint.upper;
    limits.dq_min[i] = -joint.velocity;
    limits.dq_max[i] = joint.velocity;
    limits.effort[i] = joint.effort;
  }
  return limits;
}

std::string CheckLimits(const JointLimits& limits, const ChainModel& chain) {
  std::vector<std::string> names;
  for (const ChainJoint& joint : chain.joints()) names.push_back(joint.name);
  return CheckLimits(limits, chain.dof(), names);
}

std::string CheckLimits(const JointLimits& limits, int dof,
                        const std::vector<std::string>& joint_names) {
  const int n = dof;
  const Eigen::VectorXd* all[] = {&limits.q_min,  &limits.q_max,   &limits.dq_min,
                                  &limits.dq_max, &limits.ddq_min, &limits.ddq_max};
  for (const Eigen::VectorXd* v : all) {
    if (v->size() != n) {
      return "limits have " + std::to_string(v->size()) + " entries for a chain of " +
             std::to_string(n) + " joints";
    }
  }
  if (limits.jerk_max.size() != 0 && limits.jerk_max.size() != n) {
    return "jerk limits have " + std::to_string(limits.jerk_max.size()) +
           " entries for a chain of " + std::to_string(n) + " joints";
  }
  for (int i = 0; i < n; ++i) {
    std::ostringstream where;
    where << "joint " << i;
    if (i < static_cast<int>(joint_names.size())) where << " (" << joint_names[i] << ")";
    where << ": ";
    auto problem = [&](const char* what, double lo, double hi) {
      std::ostringstream out;
      out.precision(17);
      out << where.str() << what << "_min " << lo << " > " << what << "_max " << hi;
      return out.str();
    };
    const double values[] = {limits.q_min[i],  limits.q_max[i],   limits.dq_min[i],
                             limits.dq_max[i], limits.ddq_min[i], limits.ddq_max[i]};
    for (double value : values) {
      if (std::isnan(value)) return where.str() + "limit is NaN";
    }
    // ±inf is no limit on its own side (continuous joints); on the other side, no position
    // satisfies it (paper LC³ was infeasible on every step, robust LC³ always recovering).
    if (limits.q_min[i] == HUGE_VAL) return where.str() + "q_min is +inf: no position is ≥ it";
    if (limits.q_max[i] == -HUGE_VAL) return where.str() + "q_max is -inf: no position is ≤ it";
    if (limits.q_min[i] > limits.q_max[i]) return problem("q", limits.q_min[i], limits.q_max[i]);
    if (!std::isfinite(limits.dq_min[i]) || !std::isfinite(limits.dq_max[i])) {
      return where.str() + "velocity limit must be finite";
    }
    if (!std::isfinite(limits.ddq_min[i]) || !std::isfinite(limits.ddq_max[i])) {
      return where.str() +
             "acceleration limit must be finite (URDF has none: give ddq_min and "
             "ddq_max, e.g. by a limits file; README, \"Bring your own robot\")";
    }
    if (limits.dq_min[i] > 0.0 || limits.dq_max[i] < 0.0) {
      return where.str() + "velocity limits must satisfy dq_min ≤ 0 ≤ dq_max";
    }
    if (limits.ddq_min[i] >= 0.0 || limits.ddq_max[i] <= 0.0) {
      return where.str() + "acceleration limits must satisfy ddq_min < 0 < ddq_max";
    }
    if (limits.jerk_max.size() != 0 && !(limits.jerk_max[i] > 0.0)) {
      return where.str() + "jerk limit must be > 0 (+inf for none)";
    }
  }
  return {};
}

}  // namespace lc3sim::kinematics
