#!/usr/bin/env bash
# Installs what PlanetShading needs on Debian bookworm (apt, as root or with
# sudo), then configures and builds it in ./build. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake make g++ pkg-config libvtk9-dev python3-vtk9 python3-dev libglm-dev mpi-default-dev netcdf-bin
  libgdal-dev gdal-bin python3-gdal
  gmt gmt-gshhg-low
  xvfb xauth libgl1-mesa-dri)
scripts/install-packages.sh "${packages[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${PLANETSHADING_CMAKE_ARGS:-}
cmake --build build -j "${PLANETSHADING_JOBS:-2}"
