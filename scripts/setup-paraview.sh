#!/usr/bin/env bash
# Installs Debian bookworm's ParaView 5.11 runtime next to VTK 9.1 and builds
# the PlanetShading plugin in ./build-paraview (as root or with sudo).
#
# python3-paraview conflicts with python3-vtk9 (which libvtk9-dev needs), and
# paraview-dev's CMake config imports files only python3-paraview ships. So:
# the runtime libraries come from `paraview` installed without its
# recommendations, and the three packages are also unpacked (dpkg -x) into a
# private folder, build-paraview/dist, whose CMake config, pvbatch, pvserver
# and pvpython find their own Python modules. Nothing installed is removed:
# if apt would remove any package, this script says which and stops.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build-paraview
dist="$out/dist"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

scripts/setup.sh >/dev/null   # the module's own build and packages first

runtime=(paraview paraview-dev mpi-default-bin)
need=()
for p in "${runtime[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  $sudo apt-get update >/dev/null
  removals=$(DEBIAN_FRONTEND=noninteractive $sudo apt-get -s install --no-install-recommends "${need[@]}" \
    | sed -n 's/^Remv \([^ ]*\).*/\1/p')
  if [ -n "$removals" ]; then
    echo "setup-paraview: refusing: installing ${need[*]} would remove: $removals" >&2
    exit 1
  fi
  echo "Installing: ${need[*]}"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${need[@]}" >/dev/null
fi

version=$(dpkg-query -W -f='${Version}' paraview)
stamp="$dist/.version"
if [ "$(cat "$stamp" 2>/dev/null)" != "$version" ]; then
  rm -rf "$dist" && mkdir -p "$dist/debs"
  (cd "$dist/debs" && apt-get download "paraview=$version" "paraview-dev=$version" "python3-paraview=$version")
  for deb in "$dist"/debs/*.deb; do dpkg -x "$deb" "$dist"; done
  rm -rf "$dist/debs"
  echo "$version" > "$stamp"
fi

cmake -S ParaView -B "$out/plugin" -DCMAKE_BUILD_TYPE=Release \
  -DParaView_DIR="$PWD/$dist/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11" ${PLANETSHADING_PV_CMAKE_ARGS:-}
cmake --build "$out/plugin" -j "${PLANETSHADING_JOBS:-2}"
