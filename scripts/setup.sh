#!/usr/bin/env bash
# Installs the Debian 12 packages lc3sim needs, only those that are missing.
# Safe to run twice; uses sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libbullet-dev libbullet-extras-dev   # physics: btMultiBody (double precision build)
  libeigen3-dev                        # linear algebra
  liblpsolve55-dev                     # lp_solve, the paper's LP solver (lc3sim::lpsolve)
  liburdfdom-dev liburdfdom-headers-dev  # URDF parsing (lc3sim::urdf)
  libtinyxml-dev                       # URDF line numbers for errors (lc3sim::urdf)
  libyaml-cpp-dev                      # scenario files
  libassimp-dev                        # figures: mesh loading
  libosmesa6-dev                       # figures: offscreen OpenGL
  libcairo2-dev fonts-dejavu-core      # figures: plots with real text
  libpng-dev                           # figures: PNG writing
  libgtest-dev                         # tests
  libcli11-dev nlohmann-json3-dev      # command line and JSON
  python3                              # scripts/long_functions.py (test command)
  python3-dev pybind11-dev python3-pybind11  # the Python module lc3sim (python/)
  python3-numpy python3-pytest         # the Python module's tests (test/python)
  python3-matplotlib                   # examples/python/compare_controllers.py
)

# Extra packages for optional jobs (scripts/fuzz.sh adds clang and its fuzzer runtime,
# scripts/scaleout_test.sh GNU parallel, munge and Slurm).
read -r -a extra <<< "${EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 2; }
  sudo_cmd=(sudo)
fi
# No package may start its service while it is installed (munge and the Slurm daemons
# would, on a machine with an init system; in a container their postinst can hang or
# fail): a policy-rc.d that denies every start, for the install only. A machine that has
# its own keeps it; ours carries a marker, so one left by an interrupted run is ours too.
policy=/usr/sbin/policy-rc.d marker="# lc3sim setup.sh: no service starts during the install"
if [ ! -e "$policy" ] || grep -qxF "$marker" "$policy"; then
  trap '"${sudo_cmd[@]}" rm -f "$policy"' EXIT
  printf '#!/bin/sh\n%s\nexit 101\n' "$marker" | "${sudo_cmd[@]}" tee "$policy" >/dev/null
  "${sudo_cmd[@]}" chmod 755 "$policy"
fi

echo "setup: installing ${missing[*]}"
# env, not export: sudo drops the caller's environment.
apt=("${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get)
"${apt[@]}" update -q
"${apt[@]}" install -y -q --no-install-recommends "${missing[@]}"
