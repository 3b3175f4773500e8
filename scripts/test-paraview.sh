#!/usr/bin/env bash
# The ParaView plugin's test stage (CI runs it; it also runs on a developer
# machine): builds the plugin next to VTK 9.1 (scripts/setup-paraview.sh),
# then renders the Earth and gathers the tangent frames with pvbatch on 1 rank,
# with `mpiexec -np 2 pvbatch`, with a pvpython client on a 2-rank pvserver
# over localhost, and in ParaView's GUI, and checks them
# (ParaView/Testing/planet_paraview_check.py); the SunEphemeris proxy
# (ParaView/Testing/planet_paraview_sun.py); the normal-mapped Moon rendered on
# a client and on a server, from pvpython and from the GUI (planet_paraview_moon.py,
# planet_paraview_moon_gui.py); a NetCDF field coloured
# with the Planet look on 1 and 2 ranks (planet_paraview_data.py); a day layer
# read as tiles on 1 and 2 ranks (planet_paraview_tiles.py).
# Prints the stage's time. PLANETSHADING_PV_OUT keeps the outputs somewhere.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
scripts/setup-paraview.sh

bin="$PWD/build-paraview/dist/usr/bin"
plugin="$PWD/build-paraview/plugin/lib/paraview-5.11/plugins/PlanetShadingPlugin/PlanetShadingPlugin.so"
out="${PLANETSHADING_PV_OUT:-$PWD/build-paraview/test}"
mkdir -p "$out"
run="$PWD/ParaView/Testing/planet_paraview_run.py"
# mpiexec as root (CI) needs Open MPI's consent.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
xvfb=(xvfb-run -a -s "-screen 0 1024x768x24 -noreset")
withpv="$PWD/scripts/with-pvserver.sh"
# The GUI runs with --dr: without the registry ParaView opens no welcome dialog,
# a modal window that would wait for a click when its timer fires during a
# script (as it can while the GUI connects to a server).
gui=(timeout -k 10 600 "$bin/paraview" --dr)

echo "== pvbatch, 1 rank"
"${xvfb[@]}" "$bin/pvbatch3.11" "$run" --plugin "$plugin" --image "$out/serial.png" --table "$out/serial.txt"
echo "== pvbatch: the SunEphemeris proxy (a UTC instant's sun)"
"${xvfb[@]}" "$bin/pvbatch3.11" "$PWD/ParaView/Testing/planet_paraview_sun.py" --plugin "$plugin" \
  --image-dir "$out"
echo "== mpiexec -np 2 pvbatch"
"${xvfb[@]}" mpiexec -np 2 "$bin/pvbatch3.11" "$run" --plugin "$plugin" \
  --image "$out/mpi2.png" --table "$out/mpi2.txt"
echo "== pvserver on 2 ranks + pvpython client"
port=$((20000 + RANDOM % 20000))
"${xvfb[@]}" "$withpv" "$bin/pvserver" 2 "$port" "$bin/pvpython3.11" "$run" --plugin "$plugin" \
  --server "localhost:$port" --image "$out/client-server.png" --table "$out/client-server.txt"

echo "== the Moon (normal map): pvbatch, then a 3-rank pvserver rendering on the client and on the server"
moon="$PWD/ParaView/Testing/planet_paraview_moon.py"
"${xvfb[@]}" "$bin/pvbatch3.11" "$moon" --plugin "$plugin" --image "$out/moon-batch.png"
for mode in client:20 server:0; do
  port=$((20000 + RANDOM % 20000))
  "${xvfb[@]}" "$withpv" "$bin/pvserver" 3 "$port" "$bin/pvpython3.11" "$moon" --plugin "$plugin" \
    --server "localhost:$port" --threshold "${mode#*:}" --image "$out/moon-${mode%%:*}.png"
done

echo "== a NetCDF field with the Planet look: pvbatch on 1 and 2 ranks"
data="$PWD/ParaView/Testing/planet_paraview_data.py"
"${xvfb[@]}" "$bin/pvbatch3.11" "$data" --plugin "$plugin" --image "$out/data1.png" --work "$out/data"
"${xvfb[@]}" mpiexec -np 2 "$bin/pvbatch3.11" "$data" --plugin "$plugin" --image "$out/data2.png" \
  --work "$out/data"

echo "== a day layer read as tiles (PlanetDayFile, a COG): pvbatch on 1 and 2 ranks, each rank its own tiles"
gdal_translate -q -of COG -outsize 8192 4096 -r bilinear -a_srs EPSG:4326 -a_ullr -180 90 180 -90 \
  -co BLOCKSIZE=256 Testing/Data/Textures/earth_day.jpg "$out/day-8192.tif"
tiles="$PWD/ParaView/Testing/planet_paraview_tiles.py"
rm -f "$out"/tiles1-rank*.txt "$out"/tiles2-rank*.txt
"${xvfb[@]}" "$bin/pvbatch3.11" --symmetric "$tiles" --plugin "$plugin" --map "$out/day-8192.tif" \
  --image "$out/tiles1.png" --counts "$out/tiles1"
"${xvfb[@]}" mpiexec -np 2 "$bin/pvbatch3.11" --symmetric "$tiles" --plugin "$plugin" \
  --map "$out/day-8192.tif" --image "$out/tiles2.png" --counts "$out/tiles2"
/usr/bin/python3 "$tiles" --compare "$out/tiles1.png" "$out/tiles2.png" "$out/tiles1" "$out/tiles2" 2

echo "== Planet Sphere: 1 rank and mpiexec -np 3, the same coordinates and frames"
sphere="$PWD/ParaView/Testing/planet_paraview_sphere.py"
"${xvfb[@]}" "$bin/pvbatch3.11" "$sphere" --plugin "$plugin" --table "$out/sphere1.txt"
"${xvfb[@]}" mpiexec -np 3 "$bin/pvbatch3.11" "$sphere" --plugin "$plugin" --table "$out/sphere3.txt"
/usr/bin/python3 "$sphere" --compare "$out/sphere1.txt" "$out/sphere3.txt" 3

echo "== the Moon in the GUI connected to a 3-rank pvserver, rendering on the client and on the server"
for mode in client:20 server:0; do
  port=$((20000 + RANDOM % 20000))
  rm -f "$out/moon-gui-${mode%%:*}.png"
  PLANETSHADING_PLUGIN="$plugin" PLANETSHADING_IMAGE="$out/moon-gui-${mode%%:*}.png" \
    PLANETSHADING_THRESHOLD="${mode#*:}" PLANETSHADING_TESTING_DIR="$PWD/ParaView/Testing" \
    QT_QPA_PLATFORM=xcb XDG_RUNTIME_DIR="$(mktemp -d)" \
    "${xvfb[@]}" "$withpv" "$bin/pvserver" 3 "$port" "$bin/paraview" --dr \
      --server-url="cs://localhost:$port" --script="$PWD/ParaView/Testing/planet_paraview_moon_gui.py" \
      --exit || true
done

echo "== the GUI (paraview --script)"
rm -f "$out/gui.png"
PLANETSHADING_PLUGIN="$plugin" PLANETSHADING_IMAGE="$out/gui.png" PLANETSHADING_TABLE="$out/gui.txt" \
  PLANETSHADING_TESTING_DIR="$PWD/ParaView/Testing" \
  QT_QPA_PLATFORM=xcb XDG_RUNTIME_DIR="$(mktemp -d)" \
  "${xvfb[@]}" "${gui[@]}" --script="$PWD/ParaView/Testing/planet_paraview_gui.py" --exit

echo "== checks"
/usr/bin/python3 ParaView/Testing/planet_paraview_check.py ParaView/Testing/Baseline/PlanetParaView.png \
  "$out/serial.png" "$out/serial.txt" \
  "mpiexec-2" "$out/mpi2.png" "$out/mpi2.txt" 2 \
  "client-server-2" "$out/client-server.png" "$out/client-server.txt" 2 \
  "gui" "$out/gui.png" "$out/gui.txt" 1 \
  --moon "$out/moon-batch.png" "$out/moon-client.png" "$out/moon-server.png" \
  "$out/moon-gui-client.png" "$out/moon-gui-server.png" \
  --data "$out/data1.png" "$out/data2.png"
echo "ParaView stage: $(( $(date +%s) - start )) s"
