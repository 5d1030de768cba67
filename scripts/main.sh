#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the flagship example and prints its figures.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/install_deps.sh"
"$ROOT/scripts/build.sh" -DPEDI_BUILD_TESTS=OFF -DPEDI_BUILD_BENCHMARKS=OFF -DPEDI_BUILD_EXAMPLES=ON \
  -DPEDI_BUILD_SIM=ON
BUILD="${PEDI_BUILD_DIR:-$ROOT/build}"
mkdir -p "$ROOT/out"
"$BUILD/examples/scooting/scooting" --out "$ROOT/out/scooting"
