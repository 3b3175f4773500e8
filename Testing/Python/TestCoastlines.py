"""The coastlines (GMT's GSHHG shorelines through `gmt coast -M`, read by
vtkPlanetShorelineReader) lie on the land/water edge of the bundled water mask
(Testing/Data/Textures/earth_water.png, rasterised from the same low-resolution
shorelines by scripts/make-water-mask.sh): at each vertex's longitude and
latitude the mask's 3x3 texels hold both land and water, or the texel is a
coast's partial coverage, for 97 % of the vertices of the features of 5,000
km2 and more (the rest lie along fjords and peninsulas narrower than the
mask's 0.35-degree texels; a coast moved by two texels, 0.7 degrees, drops
the share to about two thirds).

Usage: TestCoastlines.py TEXTURE_DIR TEMP_DIR   (PYTHONPATH at the planetshading package)
"""
import math
import os
import subprocess
import sys

from planetshading import vtkPlanetShorelineReader
from vtkmodules.vtkIOImage import vtkPNGReader

textures, temp = sys.argv[1:3]
os.makedirs(temp, exist_ok=True)
lines = os.path.join(temp, "coast-l.txt")
with open(lines, "w") as out:  # GMT writes gmt.history where it runs: in temp
    # Coastlines of features of 5,000 km2 and more (at least a few texels):
    # smaller islands and lakes are not the mask's to resolve.
    subprocess.run(["gmt", "coast", "-R-180/180/-90/90", "-Dl", "-A5000", "-W", "-M"], stdout=out, cwd=temp,
                   check=True)
reader = vtkPlanetShorelineReader()
reader.SetFileName(lines)
reader.SetRadius(1.0)
reader.SetLongitudeAtX(0.0)
reader.Update()
coast = reader.GetOutput()
mask_reader = vtkPNGReader()
mask_reader.SetFileName(os.path.join(textures, "earth_water.png"))
mask_reader.Update()
mask = mask_reader.GetOutput()
w, h, _ = mask.GetDimensions()
scalars = mask.GetPointData().GetScalars()
nc = scalars.GetNumberOfComponents()


def texel(i, j):
    i %= w
    j = min(h - 1, max(0, j))
    return scalars.GetComponent(j * w + i, 0)


on_edge = 0
n = coast.GetNumberOfPoints()
for k in range(n):
    x, y, z = coast.GetPoint(k)
    lon = math.degrees(math.atan2(y, x))
    lat = math.degrees(math.asin(max(-1.0, min(1.0, z))))
    i = int((lon + 180.0) / 360.0 * w)
    j = int((lat + 90.0) / 180.0 * h)  # VTK's rows from the south up
    around = [texel(i + a, j + b) for a in (-1, 0, 1) for b in (-1, 0, 1)]
    partial = 10 < texel(i, j) < 245
    on_edge += partial or (min(around) < 128 < max(around))
fraction = on_edge / n if n else 0.0
ok = n > 1000 and fraction >= 0.97
print("%s: %d of %d coastline vertices (%.2f %%) on the water mask's land/water edge, "
      "%d segments" % ("ok" if ok else "FAILED", on_edge, n, 100 * fraction, coast.GetNumberOfLines()))
sys.exit(0 if ok else 1)
