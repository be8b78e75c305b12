#pragma once
/// \file
/// The lp_solve 5.5 backend of control::LpSolver, in a library of its own
/// (lc3sim::lpsolve) so that lc3sim::control needs Eigen only. A program that wants
/// `LpBackend::kLpSolve` (scenario key `lp_backend: lpsolve`) links lc3sim::lpsolve and
/// calls RegisterLpSolveBackend() once before it makes a controller; without that,
/// control::MakeLpSolver(LpBackend::kLpSolve, …) throws std::invalid_argument saying so,
/// and control::HasLpBackend(LpBackend::kLpSolve) is false. The registration is an
/// explicit call rather than a static initialiser, which a static library's linker would
/// drop without a word.

namespace lc3sim::lpsolve {

/// Registers lp_solve as control::LpBackend::kLpSolve. Idempotent and thread-safe.
void RegisterLpSolveBackend();

}  // namespace lc3sim::lpsolve
