#!/usr/bin/env bash
# Configures and builds lc3sim into build/ (Release). Safe to run again: it only rebuilds
# what changed. BUILD_TYPE=Sanitize gives an ASan+UBSan build in build-sanitize/.
# Extra arguments go to `cmake --build` (e.g. --target control_test).
set -euo pipefail
cd "$(dirname "$0")/.."
build_type=${BUILD_TYPE:-Release}
build_dir=${BUILD_DIR:-build}
[ "$build_type" = Sanitize ] && build_dir=${BUILD_DIR:-build-sanitize}
jobs=${JOBS:-$(nproc)}
source scripts/ccache.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" "${ccache_flags[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs" "$@"
