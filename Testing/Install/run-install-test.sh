#!/usr/bin/env bash
# Installs the build tree into a fresh prefix, builds Testing/Install against it
# with find_package(PlanetShading), runs it, and imports the installed Python
# package (PYTHONPATH at the prefix) to run the filter.
# Usage: run-install-test.sh BUILD_DIR WORK_DIR PYTHON
set -euo pipefail
build=$1 work=$2 python=$3
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
cmake -S "$here" -B "$work/downstream" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/downstream" -j 2
"$work/downstream/downstream"
# The Filters component alone.
cmake -S "$here/filters-only" -B "$work/filters-only" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/filters-only" -j 2
"$work/filters-only/filters_only"
# A component that does not exist is refused by name.
mkdir -p "$work/nope"
printf 'cmake_minimum_required(VERSION 3.12)\nproject(Nope C CXX)\nfind_package(PlanetShading REQUIRED COMPONENTS Nope)\n' > "$work/nope/CMakeLists.txt"
if cmake -S "$work/nope" -B "$work/nope/build" -DCMAKE_PREFIX_PATH="$prefix" > "$work/nope.log" 2>&1; then
  echo "FAILED: find_package(PlanetShading COMPONENTS Nope) succeeded"; exit 1
fi
grep -q "has no component 'Nope'" "$work/nope.log" || { cat "$work/nope.log"; echo "FAILED: no message naming the component"; exit 1; }
pydir=$(find "$prefix" -type d -name planetshading -path "*dist-packages*" | head -n 1)
[ -n "$pydir" ] || { echo "FAILED: no installed Python package planetshading"; exit 1; }
PYTHONPATH="$(dirname "$pydir")" "$python" - <<'PY'
import sys
from planetshading import vtkTangentSpaceFilter
import planetshading
# The filters alone load no rendering module.
loaded = [m for m in sys.modules if "Rendering" in m]
assert "planetshading.PlanetShadingRendering" not in sys.modules, loaded
assert "vtkmodules.vtkRenderingOpenGL2" not in sys.modules, loaded
from planetshading import vtkPlanetMapper, vtkSunEphemeris
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
s = vtkTexturedSphereSource()
f = vtkTangentSpaceFilter()
f.GlobalWarningDisplayOff()
f.SetInputConnection(s.GetOutputPort())
f.Update()
n = f.GetOutput().GetPointData().GetTangents().GetNumberOfTuples()
print("installed python package:", planetshading.__file__, "tangents:", n)
assert n == f.GetOutput().GetNumberOfPoints() and "prefix" in planetshading.__file__
PY
echo "install test: ok"
