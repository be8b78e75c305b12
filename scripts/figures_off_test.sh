#!/usr/bin/env bash
# README "Building without figures", checked: configures build-nofigures/ with
# -DLC3SIM_WITH_FIGURES=OFF (no OSMesa, cairo, assimp or libpng looked for), builds the
# CLI, and checks that it links none of them, that render, plot and report exit 2 saying
# the build has no figures, and that run and bench work (bench.json without bench.png).
# Where it may (root, mount namespaces), the configure and build run with those libraries'
# headers hidden (empty folders mounted over them), as on a machine without them.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-nofigures}
source scripts/ccache.sh  # the modules it shares with build/ come from the cache
configure_and_build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DLC3SIM_WITH_FIGURES=OFF -DLC3SIM_BUILD_TESTS=OFF "${ccache_flags[@]}" >/dev/null
  cmake --build "$build_dir" -j "${JOBS:-$(nproc)}" --target lc3sim > "$build_dir/build.log" || { tail -50 "$build_dir/build.log"; exit 1; }
}
figure_headers=(/usr/include/GL /usr/include/cairo /usr/include/assimp /usr/include/libpng16)
if [ "$(id -u)" = 0 ] && unshare -m true 2>/dev/null; then
  empty=$(mktemp -d)
  export build_dir empty
  export -f configure_and_build
  export ccache_flags_text="${ccache_flags[*]:-}"
  unshare -m bash -euo pipefail -c '
    for folder in /usr/include/GL /usr/include/cairo /usr/include/assimp /usr/include/libpng16; do
      [ -d "$folder" ] && mount --bind "$empty" "$folder"
    done
    for header in /usr/include/GL/osmesa.h /usr/include/cairo/cairo.h /usr/include/assimp/scene.h /usr/include/png.h; do
      [ ! -e "$header" ] || { echo "figures off: $header still visible" >&2; exit 1; }
    done
    read -r -a ccache_flags <<< "$ccache_flags_text"
    configure_and_build'
  rmdir "$empty"
  echo "figures off: configured and built with the OSMesa, cairo, assimp and libpng headers hidden (${figure_headers[*]})"
else
  configure_and_build
  echo "figures off: configured and built (not root or no mount namespaces here: the figure libraries' headers stayed visible)"
fi
if grep -qiE '^(OSMESA|CAIRO|PNG)_[A-Z_]*:|^assimp_DIR' "$build_dir/CMakeCache.txt"; then
  echo "figures off: the configure looked for a figure library" >&2; exit 1
fi
cli=$build_dir/lc3sim
if ldd "$cli" | grep -iE 'osmesa|cairo|assimp|png'; then
  echo "figures off: $cli links a figure library" >&2; exit 1
fi
"$cli" --help | grep -q 'render .*not in this build' || { echo "figures off: --help does not mark render" >&2; exit 1; }
for command in "render render/fig5.yaml -o x.png" "plot render/fig4.yaml -o x.png" "report -o x"; do
  status=0
  output=$("$cli" $command 2>&1) || status=$?
  if [ "$status" -ne 2 ] || [[ $output != *"this lc3sim was built without figures"* ]]; then
    echo "figures off: lc3sim $command: exit $status: $output" >&2; exit 1
  fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cli" run scenarios/ur10_point.yaml --no-trace -o "$work/run" | grep -E '^[0-9]+ runs'
"$cli" bench --iterations 200 --states 16 -o "$work/bench" | grep -q 'not written: .*bench.png'
[ -s "$work/bench/bench.json" ] && [ ! -e "$work/bench/bench.png" ]
echo "figures off: configure, build, render/plot/report refused (exit 2), run and bench: passed"
