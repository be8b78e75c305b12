#!/usr/bin/env bash
# Fuzzes the scenario and URDF loaders and the JSON readers of merge and check
# (metrics.json, batch.json, the baseline) with libFuzzer (clang + ASan + UBSan).
#   ./scripts/fuzz.sh [RUNS]        # default 1000000 executions per target
#   FUZZ_MAX_SECONDS=600 ./scripts/fuzz.sh   # also stop each target after this long
#   FUZZ_TARGETS="batchjson baselinejson" ./scripts/fuzz.sh   # only these targets
# Findings land in build-fuzz/findings/<target>/; copy each into test/fuzz/corpus/<target>/
# once fixed, so fuzz_corpus_test keeps it as a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-1000000}
EXTRA_PACKAGES="clang libclang-rt-14-dev" ./scripts/setup.sh
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DLC3SIM_BUILD_FUZZERS=ON \
  -DLC3SIM_WERROR=OFF >/dev/null
flock /tmp/lc3sim-build.lock cmake --build build-fuzz -j "$(nproc)" --target scenario_fuzzer urdf_fuzzer metricsjson_fuzzer batchjson_fuzzer baselinejson_fuzzer
# Two targets at a time, one core each; full logs in build-fuzz/<target>.log.
read -r -a targets <<< "${FUZZ_TARGETS:-scenario urdf metricsjson batchjson baselinejson}"
fuzz_one() {
  local target=$1 work=build-fuzz/corpus/$1 findings=build-fuzz/findings/$1 dict=()
  mkdir -p "$work" "$findings"
  cp -n test/fuzz/corpus/$target/* "$work/" 2>/dev/null || true
  [ -f test/fuzz/$target.dict ] && dict=(-dict=test/fuzz/$target.dict)
  echo "fuzz: $target, $runs executions"
  ASAN_OPTIONS=detect_leaks=1 ./build-fuzz/test/fuzz/${target}_fuzzer "$work" "${dict[@]}" \
    -runs="$runs" -max_total_time="${FUZZ_MAX_SECONDS:-0}" -max_len=4096 -timeout=10 -rss_limit_mb=4096 -artifact_prefix="$findings/" \
    -print_final_stats=1 > build-fuzz/$target.log 2>&1
}
status=0
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  fuzz_one "${targets[i]}" & first=$!
  second=
  if ((i + 1 < ${#targets[@]})); then fuzz_one "${targets[i+1]}" & second=$!; fi
  wait "$first" || status=$?
  if [ -n "$second" ]; then wait "$second" || status=$?; fi
done
for target in "${targets[@]}"; do
  echo "== $target"; grep -E "^stat::|ERROR|SUMMARY|Test unit written" build-fuzz/$target.log || true
done
exit "$status"
