#!/usr/bin/env bash
# README "Using lc3sim as a library", checked: installs build/ into a temporary prefix,
# moves the prefix (the package must be relocatable), builds examples/minimal_control
# against it with find_package(lc3sim) and runs both programs, compiles
# examples/pkg_config/dls_step.cpp with `pkg-config --cflags --libs lc3sim` and runs it,
# and runs the installed CLI from another folder on a scenario with `model: ur10` (its
# robots must come from PREFIX/share/lc3sim/robots), and imports the installed Python module
# from another folder. Needs a built build/ (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
build_dir=${BUILD_DIR:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== install: cmake --install $build_dir into a temporary prefix"
cmake --install "$build_dir" --prefix "$work/installed" > "$work/install.log"
mv "$work/installed" "$work/prefix"
prefix=$work/prefix
for file in bin/lc3sim lib/cmake/lc3sim/lc3simConfig.cmake lib/cmake/lc3sim/lc3simConfigVersion.cmake \
            lib/pkgconfig/lc3sim.pc lib/liblc3sim_control.a include/lc3sim/control/lc3.h \
            share/lc3sim/robots/ur10/ur10.urdf; do
  [ -e "$prefix/$file" ] || { echo "install: $file missing" >&2; exit 1; }
done

echo "== examples/minimal_control against the installed package (find_package(lc3sim))"
cmake -S examples/minimal_control -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" > "$work/example.log"
cmake --build "$work/example" -j "${JOBS:-$(nproc)}" > "$work/example-build.log" || { cat "$work/example-build.log"; exit 1; }
"$work/example/minimal_control"
"$work/example/urdf_control" "$prefix/share/lc3sim/robots/ur10/ur10.urdf" base_link tool0 0,-1.57,1.57,-1.57,-1.57,0

# A user's own flags must not change the structs' layout or Eigen's allocator across the
# library's boundary (they crashed, or read the UR10 as 5 joints, before Eigen's alignment
# was pinned for every user).
echo "== the same example built with -march=native and with -fsanitize=address"
for extra in "-march=native" "-fsanitize=address,undefined"; do
  cmake -S examples/minimal_control -B "$work/example-flags" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$extra" \
    -DCMAKE_EXE_LINKER_FLAGS="$extra" > "$work/example-flags.log"
  cmake --build "$work/example-flags" -j "${JOBS:-$(nproc)}" > "$work/example-flags-build.log" \
    || { cat "$work/example-flags-build.log"; exit 1; }
  ASAN_OPTIONS=detect_leaks=0 "$work/example-flags/minimal_control" > "$work/flags.out"
  ASAN_OPTIONS=detect_leaks=0 "$work/example-flags/urdf_control" \
    "$prefix/share/lc3sim/robots/ur10/ur10.urdf" base_link tool0 0,-1.57,1.57,-1.57,-1.57,0 >> "$work/flags.out"
  "$work/example/minimal_control" > "$work/plain.out"
  "$work/example/urdf_control" "$prefix/share/lc3sim/robots/ur10/ur10.urdf" base_link tool0 \
    0,-1.57,1.57,-1.57,-1.57,0 >> "$work/plain.out"
  cmp "$work/plain.out" "$work/flags.out" || { echo "install: $extra changed the example's output" >&2; exit 1; }
  echo "built with $extra: the same output"
  rm -rf "$work/example-flags"
done

echo "== find_package(lc3sim COMPONENTS …) names a component it does not have"
mkdir "$work/bogus"
printf 'cmake_minimum_required(VERSION 3.16)\nproject(bogus CXX)\nfind_package(lc3sim REQUIRED COMPONENTS control bogus)\n' \
  > "$work/bogus/CMakeLists.txt"
if cmake -S "$work/bogus" -B "$work/bogus/build" -DCMAKE_PREFIX_PATH="$prefix" > "$work/bogus.log" 2>&1; then
  echo "install: find_package with an unknown component succeeded" >&2; exit 1
fi
grep -q "unknown component 'bogus'" "$work/bogus.log" || { cat "$work/bogus.log"; exit 1; }
echo "COMPONENTS bogus: refused, naming it"

echo "== examples/pkg_config/dls_step.cpp with pkg-config lc3sim"
flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs lc3sim)
echo "pkg-config --cflags --libs lc3sim: $flags"
g++ -std=c++17 -Wall -Wextra -Werror examples/pkg_config/dls_step.cpp $flags -o "$work/dls_step"
"$work/dls_step"
g++ -std=c++17 -march=native examples/pkg_config/dls_step.cpp $flags -o "$work/dls_step_native"
[ "$("$work/dls_step_native")" = "$("$work/dls_step")" ] || { echo "install: -march=native changed dls_step" >&2; exit 1; }

echo "== the installed Python module, from another folder (PYTHONPATH=PREFIX/lib/python3/dist-packages)"
if [ -d "$build_dir/python/lc3sim" ]; then
  [ -e "$prefix/lib/python3/dist-packages/lc3sim/__init__.py" ] || { echo "install: the Python package is missing" >&2; exit 1; }
  (cd "$work" && env -u LC3SIM_ROBOTS_DIR PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import lc3sim
assert lc3sim.__file__.startswith('$prefix'), lc3sim.__file__
assert lc3sim.robots_directory().startswith('$prefix'), lc3sim.robots_directory()
chain = lc3sim.load_chain('ur10', 'base_link', 'tool0')
print('import lc3sim: ok,', chain.dof, 'joints of ur10 from', lc3sim.robots_directory())")
fi

echo "== the installed CLI, from another folder"
mkdir "$work/elsewhere"
cp scenarios/ur10_point.yaml "$work/elsewhere/"
cd "$work/elsewhere"
unset LC3SIM_ROBOTS_DIR
"$prefix/bin/lc3sim" run ur10_point.yaml --controllers dls --no-trace -o out | grep -E '^[0-9]+ runs'
# The built-in robot's file named in an error must be the installed one.
if output=$("$prefix/bin/lc3sim" fk ur10 --tip no_such_link --q 0,0,0,0,0,0 2>&1); then
  echo "install: fk with an unknown link succeeded" >&2; exit 1
fi
case $output in
  "lc3sim: $prefix/share/lc3sim/robots/ur10/ur10.urdf"*) echo "installed robots: $prefix/share/lc3sim/robots" ;;
  *) echo "install: the CLI did not use the installed robots: $output" >&2; exit 1 ;;
esac
cd "$source_dir"
echo "install test: passed"
