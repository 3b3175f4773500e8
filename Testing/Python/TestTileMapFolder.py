"""vtkPlanetTileSource on a TMS folder as `gdal2tiles.py --profile=geodetic`
writes it: the folder reads as the map it was cut from (its tiles' texels
equal the source's within the PNG tiles' rounding); a Mercator tile map and a
folder without tilemapresource.xml are refused with a message naming them.

Usage: TestTileMapFolder.py TEXTURE_DIR TEMP_DIR   (PYTHONPATH at the package)
"""
import os
import shutil
import subprocess
import sys

from planetshading import vtkPlanetTileSource
from vtkmodules.vtkCommonCore import reference

textures, temp = sys.argv[1:3]
os.makedirs(temp, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


source = os.path.join(temp, "day-2048.tif")
subprocess.run(["gdal_translate", "-q", "-outsize", "2048", "1024", "-r", "bilinear", "-a_srs", "EPSG:4326",
                "-a_ullr", "-180", "90", "180", "-90", os.path.join(textures, "earth_day.jpg"), source],
               check=True)
folder = os.path.join(temp, "tms")
mercator = os.path.join(temp, "tms-mercator")
for out, profile in ((folder, ["--profile=geodetic", "--tmscompatible", "-z", "0-2"]),
                     (mercator, ["--profile=mercator", "-z", "0-1"])):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run(["gdal2tiles.py", "-q", "-w", "none"] + profile + [source, out], check=True)


def opened(path):
    tiles = vtkPlanetTileSource()
    tiles.SetFileName(path)
    tiles.GlobalWarningDisplayOff()
    return tiles, tiles.Initialize()


tms, ok = opened(folder)
check(ok and tms.GetWidth() == 2048 and tms.GetHeight() == 1024 and tms.GetDriverName() == "WMS",
      "the TMS folder opens as a %dx%d map through GDAL's %s driver %s"
      % (tms.GetWidth(), tms.GetHeight(), tms.GetDriverName(), tms.GetInitializeError()))
plain, _ = opened(source)
worst, total, count = 0, 0, 0
for x, y in ((0, 0), (3, 2), (7, 3), (5, 1)):
    a, b = bytearray(tms.GetTileBytes()), bytearray(plain.GetTileBytes())
    error = reference("")
    read = tms.ReadTile(0, x, y, a, error) and plain.ReadTile(0, x, y, b, error)
    check(read, "tile (%d, %d) reads from both %s" % (x, y, error))
    for i in range(0, len(a), 4):
        for c in range(3):
            d = abs(a[i + c] - b[i + c])
            worst, total, count = max(worst, d), total + d, count + 1
check(worst <= 2, "the folder's texels are the source's: at most %d levels apart (mean %.3f)"
      % (worst, total / max(count, 1)))
_, ok = opened(mercator)
refused, _ = opened(mercator)
check(not ok and "profile mercator" in refused.GetInitializeError() and mercator in refused.GetInitializeError(),
      "a Mercator tile map is refused: " + refused.GetInitializeError())
empty = os.path.join(temp, "empty-folder")
os.makedirs(empty, exist_ok=True)
refused, ok = opened(empty)
check(not ok and "tilemapresource.xml" in refused.GetInitializeError(),
      "a folder that is no tile map is refused: " + refused.GetInitializeError())
print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
