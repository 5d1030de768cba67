#!/usr/bin/env bash
# Configures and builds pedipulation (Release, ccache) into ${PEDI_BUILD_DIR:-build}.
# Extra arguments go to the CMake configure step.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${PEDI_BUILD_DIR:-$ROOT/build}"
JOBS="${PEDI_JOBS:-$(nproc)}"
WERROR=OFF
if [ "${CI:-}" = "true" ]; then WERROR=ON; fi
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DPEDI_WARNINGS_AS_ERRORS="$WERROR" "$@"
cmake --build "$BUILD" -j "$JOBS"
