#pragma once
// Seeded random controller states for property tests: ordinary states, near-singular
// configurations, states at and beyond the joint limits, velocities above the limits.
#include <random>
#include <string>
#include <vector>

#include "lc3sim/control/controller.h"
#include "lc3sim/scenario/robot_library.h"

namespace lc3sim::test {

enum class StateKind { kOrdinary, kNearSingular, kAtLimit, kBeyondLimit, kFastVelocity };

struct RandomStateGenerator {
  RandomStateGenerator(const scenario::LoadedChain& chain, std::vector<int> singular_joints,
                       unsigned seed)
      : loaded(chain), singular(std::move(singular_joints)), rng(seed), data(chain.chain) {}

  // Fills `input` (q, q̇, J, X_WE, X_WR) with a state of the given kind.
  void Fill(StateKind kind, control::ControllerInput& input) {
    const auto& L = loaded.limits;
    const int n = loaded.chain.dof();
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> fraction(0.0, 1.0);
    for (int i = 0; i < n; ++i) {
      const double lo = std::max(L.q_min[i], -M_PI), hi = std::min(L.q_max[i], M_PI);
      input.q[i] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
      input.dq[i] = L.dq_max[i] * unit(rng);
    }
    switch (kind) {
      case StateKind::kOrdinary:
        break;
      case StateKind::kNearSingular:
        for (int j : singular) input.q[j] = 1e-4 * unit(rng);
        break;
      case StateKind::kAtLimit:
        for (int i = 0; i < n; ++i) {
          if (fraction(rng) < 0.4) {
            const bool upper = fraction(rng) < 0.5;
            input.q[i] = upper ? L.q_max[i] : L.q_min[i];
            input.dq[i] = (upper ? 1.0 : -1.0) * L.dq_max[i] * fraction(rng);
          }
        }
        break;
      case StateKind::kBeyondLimit:
        for (int i = 0; i < n; ++i) {
          if (fraction(rng) < 0.4) {
            const bool upper = fraction(rng) < 0.5;
            input.q[i] =
                upper ? L.q_max[i] + 0.3 * fraction(rng) : L.q_min[i] - 0.3 * fraction(rng);
            input.dq[i] = (upper ? 1.0 : -1.0) * 2.0 * L.dq_max[i] * fraction(rng);
          }
        }
        break;
      case StateKind::kFastVelocity:
        for (int i = 0; i < n; ++i) input.dq[i] = 3.0 * L.dq_max[i] * unit(rng);
        break;
    }
    // Reference: near (a servo target) or anywhere (a large error).
    Eigen::VectorXd q_reference = input.q;
    const double spread = fraction(rng) < 0.5 ? 0.2 : 2.0;
    for (int i = 0; i < n; ++i) q_reference[i] += spread * unit(rng);
    kinematics::ForwardKinematics(loaded.chain, q_reference, data);
    input.X_BR = data.X_BT;
    kinematics::ForwardKinematics(loaded.chain, input.q, data);
    kinematics::ComputeJacobian(loaded.chain, data);
    input.X_BE = data.X_BT;
    input.J = data.J_BT_B;
  }

  StateKind NextKind() {
    static constexpr StateKind kinds[] = {StateKind::kOrdinary, StateKind::kNearSingular,
                                          StateKind::kAtLimit, StateKind::kBeyondLimit,
                                          StateKind::kFastVelocity};
    return kinds[counter++ % 5];
  }

  const scenario::LoadedChain& loaded;
  std::vector<int> singular;
  std::mt19937_64 rng;
  kinematics::ChainData data;
  int counter = 0;
};

}  // namespace lc3sim::test
