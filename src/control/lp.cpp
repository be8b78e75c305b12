#include "lc3sim/control/lp.h"

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lp_internal.h"

namespace lc3sim::control {
namespace {

constexpr int kBackendCount = 2;

// Factories indexed by LpBackend; the simplex is built in. Constant-initialised, so a
// registration from another static initialiser cannot run before it.
std::atomic<LpSolverFactory> factories[kBackendCount] = {nullptr, &internal::MakeSimplexBackend};

int BackendIndex(LpBackend backend) {
  const int index = static_cast<int>(backend);
  if (index < 0 || index >= kBackendCount) {
    throw std::invalid_argument("lp_backend: unknown backend " + std::to_string(index));
  }
  return index;
}

}  // namespace

std::string_view ToString(LpStatus status) {
  switch (status) {
    case LpStatus::kOptimal:
      return "optimal";
    case LpStatus::kInfeasible:
      return "infeasible";
    case LpStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

std::string_view ToString(LpBackend backend) {
  switch (backend) {
    case LpBackend::kLpSolve:
      return "lp_solve";
    case LpBackend::kSimplex:
      return "simplex";
  }
  return "unknown";
}

std::unique_ptr<LpSolver> MakeLpSolver(LpBackend backend, int rows, int cols) {
  if (rows <= 0 || cols <= 0) {
    throw std::invalid_argument("MakeLpSolver: rows and cols must be positive, got rows " +
                                std::to_string(rows) + ", cols " + std::to_string(cols));
  }
  const LpSolverFactory factory = factories[BackendIndex(backend)].load();
  if (factory == nullptr) {
    // Only kLpSolve can be missing: its library registers it explicitly.
    throw std::invalid_argument(
        "lp_backend lpsolve: this build has no lp_solve backend (link lc3sim::lpsolve and call "
        "lc3sim::lpsolve::RegisterLpSolveBackend())");
  }
  return factory(rows, cols);
}

void RegisterLpBackend(LpBackend backend, LpSolverFactory factory) {
  if (backend == LpBackend::kSimplex) {
    throw std::invalid_argument("RegisterLpBackend: the simplex backend is built in");
  }
  if (factory == nullptr) throw std::invalid_argument("RegisterLpBackend: factory is null");
  factories[BackendIndex(backend)].store(factory);
}

bool HasLpBackend(LpBackend backend) {
  const int index = static_cast<int>(backend);
  return index >= 0 && index < kBackendCount && factories[index].load() != nullptr;
}

namespace internal {

LpInputCheck CheckLpInput(int rows, int cols, const Eigen::Ref<const Eigen::MatrixXd>& A,
                          const Eigen::Ref<const Eigen::VectorXd>& c,
                          const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                          const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (A.rows() != rows || A.cols() != cols || c.size() != cols || row_lower.size() != rows ||
      row_upper.size() != rows || x_upper.size() != cols || x.size() != cols) {
    return LpInputCheck::kInvalid;
  }
  for (int j = 0; j < cols; ++j) {
    if (!std::isfinite(c(j)) || std::isnan(x_upper(j))) return LpInputCheck::kInvalid;
    for (int i = 0; i < rows; ++i) {
      if (!std::isfinite(A(i, j))) return LpInputCheck::kInvalid;
    }
  }
  for (int i = 0; i < rows; ++i) {
    if (std::isnan(row_lower(i)) || std::isnan(row_upper(i))) return LpInputCheck::kInvalid;
  }
  // Contradictions are only checked once every number is known to be usable, so a NaN
  // anywhere is always reported as invalid input rather than as infeasibility.
  for (int j = 0; j < cols; ++j) {
    if (x_upper(j) < 0.0) return LpInputCheck::kInfeasibleBounds;
  }
  for (int i = 0; i < rows; ++i) {
    if (row_lower(i) > row_upper(i) || row_lower(i) == HUGE_VAL || row_upper(i) == -HUGE_VAL) {
      return LpInputCheck::kInfeasibleBounds;
    }
  }
  return LpInputCheck::kValid;
}

}  // namespace internal
}  // namespace lc3sim::control
