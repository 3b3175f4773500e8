#!/usr/bin/env bash
# Makes Testing/Data/Textures/earth_water.png, the Earth's land/water mask for
# the ocean glint (white = water, black = land), from the GSHHG shorelines:
# GMT's grdlandmask rasterises them (oceans, lakes and ponds wet; land and
# islands in lakes dry) at 4x the size, and the mask is the 4x4 average, so
# coasts carry their coverage. Equirectangular, 180 W at the left edge, north
# up, the size of the bundled day map. Needs Debian's gmt and gmt-gshhg-low
# (installed with apt when missing) and python3-vtk9.
# Usage: scripts/make-water-mask.sh [OUTPUT.png] [WIDTH]   (defaults: the bundled file, 1024)
set -euo pipefail
out=$(realpath -m "${1:-$(dirname "$0")/../Testing/Data/Textures/earth_water.png}")
cd "$(dirname "$0")/.."
width=${2:-1024}
scripts/install-packages.sh gmt gmt-gshhg-low
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fine=$((4 * width))
# GMT writes a gmt.history into the folder it runs in whatever its history
# switch says: it runs in the temporary folder.
(
  cd "$work"
  gmt grdlandmask -R-180/180/-90/90 -I${fine}+n/$((fine / 2))+n -r -Dl -N1/0/1/0/1 -G"$work/water.nc"
  # One value per line, top row first.
  gmt grd2xyz "$work/water.nc" -ZTLa >"$work/water.txt"
)
/usr/bin/python3 - "$work/water.txt" "$fine" "$out" <<'PY'
import sys
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkImagingCore import vtkImageShrink3D
from vtkmodules.vtkIOImage import vtkPNGWriter

path, fine, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = fine // 2
with open(path) as f:
    values = [float(line) for line in f]
if len(values) != fine * rows:
    sys.exit("make-water-mask: %d values, expected %d" % (len(values), fine * rows))
pixels = vtkUnsignedCharArray()
pixels.SetNumberOfValues(fine * rows)
for j in range(rows):  # VTK's rows run from the bottom (south) up
    top = rows - 1 - j
    for i in range(fine):
        pixels.SetValue(j * fine + i, 255 if values[top * fine + i] > 0.5 else 0)
image = vtkImageData()
image.SetDimensions(fine, rows, 1)
image.GetPointData().SetScalars(pixels)
shrink = vtkImageShrink3D()  # 4x4 average: coasts get their coverage
shrink.SetInputData(image)
shrink.SetShrinkFactors(4, 4, 1)
shrink.AveragingOn()
writer = vtkPNGWriter()
writer.SetInputConnection(shrink.GetOutputPort())
writer.SetFileName(out)
writer.Write()
print("wrote %s (%dx%d)" % (out, fine // 4, rows // 4))
PY
