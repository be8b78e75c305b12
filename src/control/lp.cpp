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

}  // namespace lc3sim::control
