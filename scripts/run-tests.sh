#!/usr/bin/env bash
# Builds (see setup.sh) and runs the whole test suite under a virtual X
# server: VTK 9.1 on Debian renders only through X (no EGL/OSMesa).
# -noreset: by default Xvfb resets whenever its last client leaves, and a test
# that closes one window and opens the next can then fail to connect ("bad X
# server connection"), as seen once in CI.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --test-dir build --output-on-failure -j 2 "$@"
