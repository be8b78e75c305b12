# Sourced by the build scripts: compile through ccache when it is installed (setup.sh
# installs it), with paths taken relative to the source tree, so that a second build folder
# (build-nofigures/, a fresh clone's second run) reuses the objects of the first. Depend
# mode hashes the compiler's own dependency list instead of running the preprocessor a
# second time, so a cold cache (CI) costs next to nothing (control_test from scratch:
# 121 s plain, 132 s through ccache's preprocessor mode, 106 s in depend mode).
ccache_flags=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true CCACHE_DEPEND=true
  ccache_flags=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
