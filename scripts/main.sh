#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the flagship example and prints its figures.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/install_deps.sh"
"$ROOT/scripts/build.sh" -DPEDI_BUILD_TESTS=OFF -DPEDI_BUILD_BENCHMARKS=OFF -DPEDI_BUILD_EXAMPLES=ON
BUILD="${PEDI_BUILD_DIR:-$ROOT/build}"
mkdir -p "$ROOT/out"
"$BUILD/examples/trb_rollout/trb_rollout" --out "$ROOT/out/trb_rollout"
