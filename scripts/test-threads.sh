#!/usr/bin/env bash
# The threads stage: the tile reader's and the tiled layers' tests built with
# clang 14 and ThreadSanitizer in build-tsan/ and run under Xvfb
# (TestPlanetTiledMaps, whose threads are the same, writes a 32768-texel map:
# several minutes under ThreadSanitizer, so it runs in the other stages only). The tiled
# layers read tiles on loader threads while the render thread uploads them
# (Module/Rendering/PlanetTileCache.cxx) and GDAL opens one dataset per thread
# (Module/IO/vtkPlanetTileSource.cxx): any data race there fails this stage.
# Installs clang-14 and libclang-rt-14-dev with apt when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/install-packages.sh clang-14 libclang-rt-14-dev
# -march=native as the sanitizer stage: the frame builder's four-lane path needs AVX to compile with clang.
flags="-fsanitize=thread -fno-omit-frame-pointer -g -O1 -march=native"
log="${TMPDIR:-/tmp}/planetshading-tsan-configure.log"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" \
  -DPLANETSHADING_WRAP_PYTHON=OFF > "$log" || { cat "$log"; exit 1; }
cmake --build build-tsan -j "${PLANETSHADING_JOBS:-2}" --target PlanetShadingIOCxxTests \
  PlanetShadingRenderingCxxTests
# Races inside the libraries the module calls (Mesa's, GDAL's own threads)
# are theirs: the suppressions name those libraries only. VTK's SMP tools run
# sequentially here: TBB is not instrumented, so ThreadSanitizer cannot see
# its joins and reports the tangent filter's parallel sums, which TBB orders.
export VTK_SMP_BACKEND_IN_USE=Sequential
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/Testing/Sanitizers/tsan.supp"
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --test-dir build-tsan --output-on-failure -j 1 \
  -R "TestPlanetTileSource|TestPlanetTiledLayer"
