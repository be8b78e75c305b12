#pragma once
/// \file
/// Small dense linear programs of the shape LC³ solves each control step:
///
///     maximise    cᵀ x
///     subject to  row_lower ≤ A x ≤ row_upper      (rows × cols, two-sided rows)
///                 0 ≤ x ≤ x_upper
///
/// Two backends implement it: a dense bounded-variable simplex written for this size (a
/// handful of columns, 2n rows), built into lc3sim::control and the default everywhere,
/// and lp_solve (the paper's solver, the reference of the cross-validation), which lives in
/// the optional library lc3sim::lpsolve and is available once a program has called
/// lpsolve::RegisterLpSolveBackend() (lc3sim/lpsolve/lpsolve.h). A solver is sized once at
/// construction; Solve() only updates coefficients. The simplex
/// warm-starts from its last optimal basis (see Solve()). With two columns (the direction
/// objective's [s; k]) and x = 0 feasible, c ≥ 0, x_upper finite, the simplex backend walks
/// the feasible polygon's edges from x = 0 instead (the simplex method in the plane, about half
/// of the general simplex's cost there; its output depends on the current input only).
/// No public header exposes lp_solve types.
///
/// Bounds: row_lower may be −∞ and row_upper +∞ (one-sided or free rows);
/// row_lower == row_upper is an equality row; x_upper == 0 fixes a variable at 0;
/// x_upper may be +∞ (then the LP can be unbounded, reported as kFailed).
///
/// Tolerances: an LP counts as feasible when its constraints can be met to about 1e-9
/// of each row's magnitude (largest |A_ij| · x_upper_j); the kSimplex optimum is then
/// polished to about 1e-12 and clamped to 0 ≤ x ≤ x_upper. Near-singular rows make the
/// optimum sensitive to violations at that level, which is where the two backends can
/// differ (lp_solve keeps its own tolerances of about 1e-10 after scaling).

#include <Eigen/Core>
#include <memory>
#include <string_view>

namespace lc3sim::control {

/// Outcome of one LP solve.
enum class LpStatus {
  kOptimal,     ///< x holds an optimal vertex.
  kInfeasible,  ///< no x satisfies the constraints; x is set to zero.
  kFailed,      ///< the solver gave up (numerical trouble, iteration limit, unbounded
                ///< objective, NaN or wrongly sized input); x is zero.
};

/// Human-readable name of a status ("optimal", "infeasible", "failed").
std::string_view ToString(LpStatus status);

/// Which implementation solves the LP.
enum class LpBackend {
  kLpSolve,  ///< lp_solve 5.5, problem built once and updated per solve (lc3sim::lpsolve).
  kSimplex,  ///< the project's dense bounded-variable simplex; never allocates in Solve().
             ///< Built in.
};

/// Human-readable name of a backend ("lp_solve", "simplex").
std::string_view ToString(LpBackend backend);

/// A solver for LPs of a fixed size (rows × cols).
/// Not copyable: a solver owns its scratch memory (and, for kLpSolve, an lp_solve model).
class LpSolver {
 public:
  LpSolver() = default;
  LpSolver(const LpSolver&) = delete;
  LpSolver& operator=(const LpSolver&) = delete;
  virtual ~LpSolver() = default;

  /// Solves the LP above. Inputs must have the sizes given at construction:
  /// A (rows × cols), c (cols), row_lower/row_upper (rows), x_upper (cols, ≥ 0).
  /// Writes the optimum to x (cols) and its objective cᵀx to *objective (if non-null;
  /// 0 unless kOptimal). When the optimum is not unique, any optimal vertex is returned.
  ///
  /// Warm start (kSimplex): a solve starts from the basis of the last optimal solve when
  /// that basis is primal feasible for the new LP (consecutive LPs of a control loop
  /// nearly always), otherwise from the slack basis (after a basis that did not fit, the
  /// next 1, 3, 7, … 63 solves start cold without trying). The verdict and the optimal
  /// objective do not depend on the start (up to rounding), but x may: where the
  /// optimum is not unique the optimal vertex reached can differ, and otherwise x can
  /// differ in the last bits. So the output depends on the inputs of every earlier call;
  /// the same sequence of inputs, to a solver made afresh (or Reset()), always gives the
  /// same outputs, bit for bit. kLpSolve starts every solve from the slack basis: its
  /// output depends on the current input, but for the last bits (Reset()).
  /// Never throws; must not allocate on the heap for the kSimplex backend.
  virtual LpStatus Solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::VectorXd>& c,
                         const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                         const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                         const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                         Eigen::Ref<Eigen::VectorXd> x, double* objective) = 0;

  /// Forgets what earlier Solve() calls left behind, so that the solves that follow give,
  /// bit for bit, the outputs of a solver made afresh: kSimplex clears its warm-start
  /// basis and back-off (no allocation); kLpSolve makes its lp_solve model anew (the last
  /// bits of a solve depend on the model's history; allocates, std::runtime_error if
  /// lp_solve cannot). The default does nothing.
  virtual void Reset() {}

  /// Number of rows and columns this solver was built for.
  virtual int rows() const = 0;
  virtual int cols() const = 0;
  /// Which implementation this is.
  virtual LpBackend backend() const = 0;
};

/// Makes a solver of the given backend for LPs with `rows` rows and `cols` columns.
/// Throws std::invalid_argument for non-positive sizes or a backend this program has not
/// registered ("lp_backend lpsolve: this build has no lp_solve backend (…)"),
/// std::runtime_error if lp_solve cannot create its model.
std::unique_ptr<LpSolver> MakeLpSolver(LpBackend backend, int rows, int cols);

/// Makes a solver for LPs of (rows × cols); sizes are positive (MakeLpSolver checks them).
using LpSolverFactory = std::unique_ptr<LpSolver> (*)(int rows, int cols);

/// Makes MakeLpSolver(backend, …) use `factory`. For a backend that lives in its own library
/// and registers itself explicitly (kLpSolve: lpsolve::RegisterLpSolveBackend()), so that a
/// program without it links without it. Registering again replaces; kSimplex is built in
/// and cannot be replaced (std::invalid_argument), nor can a factory be null. Thread-safe.
void RegisterLpBackend(LpBackend backend, LpSolverFactory factory);

/// True when MakeLpSolver() can make `backend` in this program (kSimplex always).
bool HasLpBackend(LpBackend backend);

}  // namespace lc3sim::control
