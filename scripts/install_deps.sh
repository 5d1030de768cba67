#!/usr/bin/env bash
# Installs the Debian 12 packages pedipulation builds against, when they are missing.
# Runs as root (or via sudo when available); does nothing when everything is present.
set -euo pipefail
PKGS=(build-essential clang cmake pkg-config ccache git                # toolchains (clang: CI)
      libeigen3-dev coinor-libipopt-dev liburdfdom-dev libyaml-cpp-dev  # the library
      libtinyxml2-dev                                                   # URDF checks
      libnlopt-cxx-dev                                                  # the planner
      libopenblas0-serial                                               # Ipopt's fast BLAS
      libgtest-dev libgmock-dev libbenchmark-dev                        # tests, benchmarks
      libmujoco-dev                                                     # sim, MuJoCo cross-checks
      liblcm-dev liblcm-bin                                             # LCM transport (lcm-gen)
      libegl-dev libegl-mesa0 libgl1-mesa-dri                           # off-screen rendering
      python3 python3-sympy python3-numpy python3-matplotlib)           # codegen, plots
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "[pedipulation] installing missing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
