#!/usr/bin/env bash
# The test command of the README (and of CI): installs missing packages, checks the
# formatting and the length of functions, builds, runs
# every unit test, the Python module's tests and its example (test/python,
# examples/python), installs the build into a temporary prefix and builds and runs the
# examples against it (scripts/install_test.sh), builds the CLI without figures
# (scripts/figures_off_test.sh), runs the shipped scenario batch and checks its metrics against the
# committed baseline (exit 3 on a regression), interrupts small batches with SIGINT,
# SIGTERM and SIGKILL and re-runs them (scripts/interrupt_test.sh), runs it again in shards through GNU parallel
# and a one-node Slurm job array and checks the merged shards equal it
# (scripts/scaleout_test.sh), generates the report (lc3sim report) and checks its claims
# against the same baseline, then runs the loaders', controllers' and simulation's tests
# again under AddressSanitizer + UndefinedBehaviorSanitizer. Tests that need ../shared
# skip with a message where it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase says when it starts, so a slow one shows in the CI log.
phase() { echo "== $* (at ${SECONDS} s)"; }
./scripts/setup.sh
# Code conventions (docs/architecture.md): clang-format, and no function over 80 lines.
./scripts/check_format.sh
/usr/bin/python3 scripts/long_functions.py src
phase "build"
./scripts/build.sh
phase "unit tests"
ctest --test-dir build --output-on-failure -j "$(nproc)"

# README "lc3sim from Python": the module's tests and the example, with the Debian Python.
phase "Python module (pytest)"
# no __pycache__ in the source tree (root's environment here sets PYTHONDONTWRITEBYTECODE; a
# user's does not)
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH="$PWD/build/python" /usr/bin/python3 -m pytest -q -p no:cacheprovider test/python
phase "examples/python/compare_controllers.py"
PYTHONPATH="$PWD/build/python" /usr/bin/python3 examples/python/compare_controllers.py -o build/ci-python

# README "Using lc3sim as a library" and "Building without figures".
phase "installed package and examples"
./scripts/install_test.sh
phase "without figures (-DLC3SIM_WITH_FIGURES=OFF)"
./scripts/figures_off_test.sh

phase "shipped batch against results/baseline.json"
rm -rf build/ci-run
./build/lc3sim run scenarios -o build/ci-run -j "$(nproc)" > build/ci-run.log
grep -E '^[0-9]+ runs' build/ci-run.log
./build/lc3sim check build/ci-run --baseline results/baseline.json

# README "What lc3sim guarantees": batches killed at any point and re-run end consistent.
phase "interrupted batches"
./scripts/interrupt_test.sh

# README "Running sweeps on a cluster": the same batch sharded, merged, compared with build/ci-run.
phase "scale-out"
./scripts/scaleout_test.sh build/ci-run

phase "lc3sim report: its claims against results/baseline.json"
rm -rf build/ci-report
./build/lc3sim report -o build/ci-report -j "$(nproc)" > build/ci-report.log
cat build/ci-report.log
./build/lc3sim check build/ci-report --baseline results/baseline.json
# a report run's figure from another folder: the run finds its scenario by the path it
# records from its folder (which had been that of the staging folder, one level deeper)
(cd build && ./lc3sim plot ci-report/runs/ur10_point-dls -o ci-report-plot.png > /dev/null)

# The sanitizer subset: everything but the figure and CLI tests, whose OpenGL and font
# libraries would double the build time (they ran above; see README "Sanitizers").
phase "sanitizers (ASan + UBSan)"
sanitized=(kinematics/kinematics_test urdf/urdf_test control/control_test control/lp_test control/lp_backend_test
           sim/sim_test fuzz/fuzz_corpus_test)
targets=()
for test in "${sanitized[@]}"; do targets+=(--target "$(basename "$test")"); done
BUILD_TYPE=Sanitize ./scripts/build.sh "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for test in "${sanitized[@]}"; do
  ./build-sanitize/test/$test --gtest_brief=1
done
echo "sanitizers: ${#sanitized[@]} test programs clean"
echo "test command: passed in ${SECONDS} s"
