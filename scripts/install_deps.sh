#!/usr/bin/env bash
# Installs the Debian 12 packages pedipulation builds against, when they are missing.
# Runs as root (or via sudo when available); does nothing when everything is present.
set -euo pipefail
PKGS=(build-essential clang cmake pkg-config ccache git
      libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev liburdfdom-dev libsuitesparse-dev
      libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libmujoco-dev
      libegl-dev libegl-mesa0 libgl1-mesa-dri
      libopenblas0-serial python3 python3-sympy python3-numpy python3-matplotlib)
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
