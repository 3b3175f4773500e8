#!/usr/bin/env bash
# The Debug stage: the module, its tests and the Python package built with
# CMAKE_BUILD_TYPE=Debug (no optimisation, assertions on) in build-debug/, and
# the whole suite run there as run-tests.sh runs it. A Release build inlines
# what a Debug build calls, so code that works only when inlined fails here
# first: a path compiled for AVX2 that passes four-double vectors to a
# lambda compiled without AVX2 works only when inlined, and crashes in Debug
# (docs/robustness.md, "Debug builds").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh # the packages (and the Release build the other stages use)
log="${TMPDIR:-/tmp}/planetshading-debug-configure.log"
cmake -S . -B build-debug -DCMAKE_BUILD_TYPE=Debug ${PLANETSHADING_CMAKE_ARGS:-} > "$log" ||
  { cat "$log"; exit 1; }
cmake --build build-debug -j "${PLANETSHADING_JOBS:-2}"
env -u DISPLAY ctest --test-dir build-debug --output-on-failure -j 2 "$@"
