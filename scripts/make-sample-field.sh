#!/usr/bin/env bash
# Makes a sample model field for PlanetViewer's --data: a NetCDF (CF) file of
# a synthetic sea-surface temperature on a 1-degree lat-lon grid (warm at the
# equator, with a wave in longitude), NaN over land and islands as a model's
# fill value, the coasts from the GSHHG shorelines (GMT's grdlandmask). The
# values are made up; the coastlines are real. Needs Debian's gmt and
# gmt-gshhg-low (installed with apt when missing).
# Usage: scripts/make-sample-field.sh OUTPUT.nc
set -euo pipefail
out=$(realpath -m "${1:?usage: make-sample-field.sh OUTPUT.nc}")
cd "$(dirname "$0")/.."
scripts/install-packages.sh gmt gmt-gshhg-low
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# GMT writes a gmt.history into the folder it runs in: the temporary one.
(
  cd "$work"
  # Ocean, lakes and ponds 1; land and islands NaN.
  gmt grdlandmask -R-180/180/-90/90 -I1 -r -Dl -N1/NaN/1/NaN/1 -Gwater.nc
  # 30 cos^2(lat) - 2 + 1.5 sin(3 lon) cos(2 lat), on the water only.
  gmt grdmath water.nc Y COSD 2 POW 30 MUL 2 SUB X 3 MUL SIND Y 2 MUL COSD MUL 1.5 MUL ADD MUL \
    = "field.nc?sst"
  gmt grdedit "field.nc?sst" -D+x"longitude"+y"latitude"+z"sea surface temperature (synthetic, degC)"
)
mkdir -p "$(dirname "$out")"
mv "$work/field.nc" "$out"
echo "wrote $out"
