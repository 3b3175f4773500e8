#!/usr/bin/env bash
# The main job: set up and build (scripts/setup.sh), then render the Earth,
# the Moon and Mars with PlanetViewer's batch mode into OUTDIR (default
# build/renders). `scripts/render-planets.sh docs/images` remakes the pictures
# of the README and docs/.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build/renders}"
scripts/setup.sh
mkdir -p "$out"
viewer=build/bin/PlanetViewer
render() {
  local name=$1
  shift
  xvfb-run -a -s "-screen 0 1920x1080x24" "$viewer" "$@" --offscreen --size "${size:-800x600}" \
    --output "$out/$name.png"
}
# Earth: the seed's sun at (15,15,15), longitude 20 E turned towards it.
render earth-day 0 --camera 15,20
render earth-day-no-atmosphere 0 --camera 15,20 --atmosphere off
# The day-side limb from 640 km over the western Pacific, towards the horizon.
render earth-limb 0 --camera 150,15,1.1 --look-at 175,15 --view-angle 25 --sun 170,50
render earth-night 0 --camera 20,35 --sun -145,-10
render earth-terminator 0 --camera -10,25 --sun 80,5
# The precomputed atmosphere (all scattering orders, ozone, the sky's light on
# the ground): the same limb, and the terminator's twilight.
render earth-limb-precomputed 0 --camera 150,15,1.1 --look-at 175,15 --view-angle 25 --sun 170,50 \
  --scattering precomputed
render earth-terminator-precomputed 0 --camera -10,25 --sun 80,5 --scattering precomputed
# Ocean glint off the South Atlantic, stopping at Brazil's coast.
render earth-glint 0 --camera -40,-10 --sun -20,-5
# The sun of an instant: the 2024 June solstice, 2024-06-20 20:51 UTC.
render earth-solstice 0 --camera -60,30 --utc 2024-06-20T20:51:00Z
# A NetCDF field as the data layer over the Pacific: a synthetic sea-surface
# temperature (real GSHHG coasts through GMT), over the clouds.
scripts/make-sample-field.sh build/data/sample-sst.nc
render earth-data 0 --camera -150,15 --sun -120,10 --data build/data/sample-sst.nc --array sst \
  --range -2,30 --data-layer above --opacity 0.9
render earth-data-below 0 --camera -150,15 --sun -120,10 --data build/data/sample-sst.nc --array sst \
  --range -2,30 --data-layer below --opacity 0.7
# Coastlines, national borders (GSHHG through GMT) and a 30-degree graticule with its labels,
# lit by the sun and seen through the air.
render earth-lines 0 --camera -30,20 --graticule 30 --labels --coastlines l --borders --lit-lines
# A map beyond any texture: the Aegean's glint from the 1024 x 512 bundled
# water mask and from a 43200 x 21600 one (GSHHG full, read as tiles).
scripts/make-big-water-mask.sh build/data/earth_water_43200.tif
size=640x400 render earth-glint-bundled-mask 0 --camera 25,37,1.12 --sun 18,30 --hide clouds
size=640x400 render earth-glint-tiled-mask 0 --camera 25,37,1.12 --sun 18,30 --hide clouds \
  --water build/data/earth_water_43200.tif
# The full Moon with Lunar-Lambert photometry (bright to the limb) and with Lambert's.
render moon-full 1 --camera 0,0,6 --sun 0,0
render moon-full-lambert 1 --camera 0,0,6 --sun 0,0 --photometry lambert
render moon-sun-east 1 --camera 0,0 --sun 75,0
render moon-sun-west 1 --camera 0,0 --sun -75,0
render mars-sun-east 2 --camera -60,10 --sun 15,0
render mars-sun-west 2 --camera -60,10 --sun -135,0
echo "Renders are in $out"
