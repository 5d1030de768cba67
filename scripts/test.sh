#!/usr/bin/env bash
# The test command: installs what is missing, builds everything, runs the whole CTest suite.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/install_deps.sh"
"$ROOT/scripts/build.sh" -DPEDI_BUILD_TESTS=ON -DPEDI_BUILD_BENCHMARKS=ON -DPEDI_BUILD_EXAMPLES=ON "$@"
BUILD="${PEDI_BUILD_DIR:-$ROOT/build}"
cd "$BUILD"
ctest --output-on-failure -j "${PEDI_JOBS:-$(nproc)}" --timeout 1500
