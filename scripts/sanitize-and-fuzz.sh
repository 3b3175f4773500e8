#!/usr/bin/env bash
# The sanitizer and fuzzing stage: builds the module, the C++ tests and the
# libFuzzer target with clang 14, AddressSanitizer and UndefinedBehaviorSanitizer
# for this machine's processor (-march=native) in build-asan/, runs the unit
# tests and rendering tests under Xvfb, then fuzzes vtkTangentSpaceFilter for
# FUZZ_SECONDS (default 60) from the committed corpus, and vtkPlanetTileSource
# as long on files GDAL opens from memory. Installs clang-14 and
# libclang-rt-14-dev with apt when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/install-packages.sh clang-14 libclang-rt-14-dev

# -march=native: this build also checks that the module's results do not
# change where the compiler may fuse multiplies and adds (FMA), which the
# default build for baseline x86-64 never does (Module/Filters/CMakeLists.txt).
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
flags="$flags -march=native"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DPLANETSHADING_WRAP_PYTHON=OFF -DPLANETSHADING_FUZZ=ON > "${TMPDIR:-/tmp}/planetshading-asan-configure.log" ||
  { cat "${TMPDIR:-/tmp}/planetshading-asan-configure.log"; exit 1; }
cmake --build build-asan -j "${PLANETSHADING_JOBS:-2}" --target PlanetShadingFiltersCxxTests PlanetShadingAstronomyCxxTests \
  PlanetShadingIOCxxTests PlanetShadingRenderingCxxTests FuzzTangentSpace FuzzTileSource

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/Testing/Sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Mesa's DRI driver is dlopen()ed and unloaded before LeakSanitizer looks: the
# blocks its static data still points to (2 x 56 bytes per GL context) then show
# up as leaks from "<unknown module>". Keeping the driver loaded makes them
# reachable again, so the report stays clean without suppressing anything.
dri=$(ls /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so 2>/dev/null || true)
LD_PRELOAD="${dri}" xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --test-dir build-asan --output-on-failure -j 2 \
  -R "^PlanetShading::[A-Za-z]+Cxx-"

corpus="build-asan/fuzz-corpus"
mkdir -p "$corpus"
./build-asan/bin/FuzzTangentSpace -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 \
  -print_final_stats=1 "$corpus" Testing/Fuzz/corpus

# The tile source on any bytes GDAL may open. Seeds: small maps in the
# formats it reads, made from a bundled texture with GDAL's tools. GDAL keeps
# some allocations for the process's life (its drivers, caches): leaks are
# not looked for here, the tests' LeakSanitizer run covers the module.
seeds="build-asan/fuzz-tiles-seeds"
tiles_corpus="build-asan/fuzz-tiles-corpus"
mkdir -p "$seeds" "$tiles_corpus"
water=Testing/Data/Textures/earth_water.png
gdal_translate -q -outsize 64 32 -a_srs EPSG:4326 -a_ullr -180 90 180 -90 "$water" "$seeds/map.tif"
gdal_translate -q -outsize 128 64 -of COG -co BLOCKSIZE=64 -a_srs EPSG:4326 -a_ullr -180 90 180 -90 \
  "$water" "$seeds/map-cog.tif"
gdal_translate -q -outsize 64 32 -of PNG "$water" "$seeds/map.png"
gdal_translate -q -outsize 64 32 -of GTiff -co TILED=YES -co BLOCKXSIZE=16 -co BLOCKYSIZE=16 \
  -co COMPRESS=DEFLATE -a_srs EPSG:4326 -a_ullr 0 90 360 -90 "$water" "$seeds/map-east.tif"
rm -f "$seeds"/*.aux.xml
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" ./build-asan/bin/FuzzTileSource \
  -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  "$tiles_corpus" "$seeds"
