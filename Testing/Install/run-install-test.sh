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
pydir=$(find "$prefix" -type d -name planetshading -path "*dist-packages*" | head -n 1)
[ -n "$pydir" ] || { echo "FAILED: no installed Python package planetshading"; exit 1; }
PYTHONPATH="$(dirname "$pydir")" "$python" - <<'PY'
from planetshading import vtkTangentSpaceFilter, vtkPlanetMapper
import planetshading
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
