// The only main() of lc3sim.
#include "cli/commands.h"
#if LC3SIM_WITH_LPSOLVE
#include "lc3sim/lpsolve/lpsolve.h"
#endif

int main(int argc, char** argv) {
#if LC3SIM_WITH_LPSOLVE
  // lp_backend: lpsolve in scenarios, and the paper's LC³ rows of `bench` and `report`.
  lc3sim::lpsolve::RegisterLpSolveBackend();
#endif
  return lc3sim::cli::Main(argc, argv);
}
