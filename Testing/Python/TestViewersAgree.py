"""PlanetViewer (C++) and planet_viewer.py draw the same picture: each body
and a few option sets, through both programs' batch modes, compared value by
value. They are two programs of one pipeline; any drift between them (a
default, a texture's colour space, the sun's distance) shows here.

Usage: TestViewersAgree.py PLANETVIEWER PLANET_VIEWER_PY TEXTURE_DIR TEMP_DIR
    (PYTHONPATH at the planetshading package; an X display)
"""
import os
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

viewer, script, textures, temp = sys.argv[1:5]
os.makedirs(temp, exist_ok=True)
TOLERANCE = 1  # levels: the same GL calls, the same llvmpipe
CASES = [
    ("earth", ["0"]),
    ("moon", ["1"]),
    ("mars", ["2"]),
    ("earth-utc-ico", ["0", "--utc", "2024-06-20T20:51:00Z", "--mesh", "ico"]),
    ("moon-sun-camera", ["1", "--sun", "75,10", "--camera", "10,5,3", "--photometry",
                         "lommel-seeliger"]),
    ("earth-limb-no-air", ["0", "--camera", "0,0,1.1", "--look-at", "10,0", "--atmosphere", "off",
                           "--cloud-shadows", "0", "--night-gain", "1"]),
]


def sample_field():
    """A small CF field (10-degree cells, fill values in a box) made with ncgen."""
    lats = [-85.0 + 10.0 * j for j in range(18)]
    lons = [5.0 + 10.0 * i for i in range(36)]
    values = ["-999" if 10 < la < 50 and 100 < lo < 150 else "%.3f" % (30 - 0.3 * abs(la) + 0.01 * lo)
              for la in lats for lo in lons]
    cdl = os.path.join(temp, "field.cdl")
    nc = os.path.join(temp, "field.nc")
    with open(cdl, "w") as f:
        f.write("netcdf field {\ndimensions: lat = 18 ; lon = 36 ;\nvariables:\n"
                "  double lat(lat) ; lat:units = \"degrees_north\" ;\n"
                "  double lon(lon) ; lon:units = \"degrees_east\" ;\n"
                "  float sst(lat, lon) ; sst:_FillValue = -999.f ;\n"
                "data:\n  lat = %s ;\n  lon = %s ;\n  sst = %s ;\n}\n"
                % (", ".join(map(str, lats)), ", ".join(map(str, lons)), ", ".join(values)))
    subprocess.run(["ncgen", "-o", nc, cdl], check=True)
    return nc


FIELD = sample_field()
CASES += [
    ("earth-lines", ["0", "--graticule", "30", "--coastlines", "c", "--borders", "--camera", "10,30"]),
    ("earth-lit-lines", ["0", "--graticule", "15", "--coastlines", "c", "--lit-lines", "--camera", "300,10",
                         "--sun", "30,5"]),
    ("earth-precomputed", ["0", "--scattering", "precomputed", "--camera", "350,25", "--sun", "80,5"]),
    ("mars-precomputed", ["2", "--scattering", "precomputed", "--sun", "60,10"]),
    ("moon-lit-lines", ["1", "--graticule", "20", "--lit-lines", "--sun", "40,0"]),
    ("earth-labels", ["0", "--graticule", "30", "--labels", "--rotation", "40", "--camera", "25,20"]),
    ("earth-data", ["0", "--data", FIELD, "--array", "sst", "--camera", "120,20"]),
    ("earth-data-above", ["0", "--data", FIELD, "--array", "sst", "--data-layer", "above",
                          "--colormap", "rainbow", "--opacity", "0.7", "--range", "5,30"]),
]


def bundled_as_cog(name):
    """A bundled map as a georeferenced COG with overviews (GDAL's own tools)."""
    cog = os.path.join(temp, name.rsplit(".", 1)[0] + ".cog.tif")
    subprocess.run(["gdal_translate", "-q", "-of", "COG", "-a_srs", "EPSG:4326",
                    "-a_ullr", "-180", "90", "180", "-90", "-co", "BLOCKSIZE=256",
                    os.path.join(textures, name), cog], check=True)
    return cog


CASES += [
    ("moon-tiled", ["1", "--day", bundled_as_cog("moon_color.jpg"), "--camera", "10,5,1.8",
                    "--tile-cache", "64"]),
    ("earth-tiled-water-no-clouds", ["0", "--water", bundled_as_cog("earth_water.png"),
                                     "--hide", "clouds,night", "--camera", "25,37,1.5"]),
    # tiled clouds and density: the cloud shadows read the density from its tiles
    ("earth-tiled-clouds", ["0", "--clouds", bundled_as_cog("earth_clouds.jpg"),
                            "--cloud-mask", bundled_as_cog("earth_clouds.jpg"),
                            "--night", bundled_as_cog("earth_night.jpg")]),
]


def pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    return image.GetDimensions(), bytes(memoryview(image.GetPointData().GetScalars()))


failures = 0
for name, args in CASES:
    common = args + ["--offscreen", "--size", "240x180", "--textures", textures]
    cxx, py = (os.path.join(temp, "%s-%s.png" % (name, who)) for who in ("cxx", "py"))
    for command, out in (([viewer] + common, cxx), ([sys.executable, script] + common, py)):
        done = subprocess.run(command + ["--output", out], capture_output=True, text=True,
                              timeout=300)
        if done.returncode != 0:
            print("FAILED: %s: %s exited %d: %s" % (name, command[0], done.returncode, done.stderr))
            sys.exit(1)
    (dims_c, a), (dims_p, b) = pixels(cxx), pixels(py)
    worst = max((abs(x - y) for x, y in zip(a, b)), default=0) if dims_c == dims_p else 255
    over = sum(abs(x - y) > TOLERANCE for x, y in zip(a, b))
    ok = dims_c == dims_p and worst <= TOLERANCE
    print("%s: %s (max difference %d levels, %d values over %d)"
          % ("ok" if ok else "FAILED", name, worst, over, TOLERANCE))
    failures += not ok
sys.exit(1 if failures else 0)
