#!/usr/bin/env bash
# Makes a land/water mask of the Earth far beyond a texture's size, for the
# tiled water layer (PlanetViewer --water FILE): GMT's grdlandmask rasterises
# the full-resolution GSHHG shorelines (oceans, lakes and ponds wet, land and
# islands in lakes dry) at WIDTH x WIDTH/2 (default 43200 x 21600, 30 arc
# seconds), and gdal_translate writes it as a Cloud Optimized GeoTIFF with
# averaged overviews (white = water), 180 W at the west edge. Installs
# Debian's gmt, gmt-gshhg-full and gdal-bin when missing; GMT's rasterising
# takes a few minutes at the default size.
# Usage: scripts/make-big-water-mask.sh [OUTPUT.tif] [WIDTH]
#        (defaults: build/data/earth_water_43200.tif, 43200)
set -euo pipefail
cd "$(dirname "$0")/.."
width=${2:-43200}
out=$(realpath -m "${1:-build/data/earth_water_${width}.tif}")
if [ -s "$out" ]; then
  echo "$out is there"
  exit 0
fi
scripts/install-packages.sh gmt gmt-gshhg-full gdal-bin
mkdir -p "$(dirname "$out")"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# GMT writes a gmt.history into the folder it runs in: the temporary one.
(
  cd "$work"
  gmt grdlandmask -R-180/180/-90/90 -I${width}+n/$((width / 2))+n -r -Df -N1/0/1/0/1 \
    -G"$work/water.nc=nb"
)
# -a_nodata none: GMT marks a nodata value, which would become 0 (land) and leave
# land out of the averaged overviews, drawing the coasts wet at coarse levels.
gdal_translate -q -of COG -ot Byte -scale 0 1 0 255 -a_nodata none -a_srs EPSG:4326 -a_ullr -180 90 180 -90 \
  -co COMPRESS=DEFLATE -co BLOCKSIZE=256 -co OVERVIEW_RESAMPLING=AVERAGE -co NUM_THREADS=2 \
  "$work/water.nc" "$out.partial"
mv "$out.partial" "$out"
echo "wrote $out"
