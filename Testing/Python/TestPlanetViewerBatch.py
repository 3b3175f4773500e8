"""PlanetViewer's batch mode: each planet writes a PNG of the asked size whose
lit disc is centred where the camera looks, with the radius the camera
distance and view angle give; bad arguments and bad textures exit non-zero
with a message that names the problem, and write no image.

Usage: TestPlanetViewerBatch.py PLANETVIEWER TEXTURE_DIR TEMP_DIR
"""
import math
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

viewer, textures, temp = sys.argv[1:4]
os.makedirs(temp, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run([viewer, *args], capture_output=True, text=True, timeout=300)


def disc(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    nc = scalars.GetNumberOfComponents()
    data = bytes(memoryview(scalars))
    xs, ys = [], []
    for i in range(w * h):
        if max(data[nc * i:nc * i + 3]) > 12:
            xs.append(i % w)
            ys.append(i // w)
    if not xs:
        return w, h, None, None, 0.0
    return w, h, sum(xs) / len(xs), sum(ys) / len(ys), math.sqrt(len(xs) / math.pi)


for body, distance in (("0", 4.4), ("1", 6.0), ("2", 4.4)):
    out = os.path.join(temp, "viewer-%s.png" % body)
    if os.path.exists(out):
        os.remove(out)
    # Sun behind the camera: the whole disc is lit.
    r = run(body, "--offscreen", "--output", out, "--size", "320x240",
            "--camera", "10,0,%g" % distance, "--sun", "10,0", "--resolution", "64")
    check(r.returncode == 0 and os.path.getsize(out) > 1000, "planet %s: image written" % body)
    w, h, cx, cy, radius = disc(out)
    expected = (h / 2) * math.tan(math.asin(1 / distance)) / math.tan(math.radians(15))
    print("  %dx%d, disc centre (%s, %s), radius %.1f px, expected %.1f" % (w, h, cx, cy, radius, expected))
    check((w, h) == (320, 240), "planet %s: size 320x240" % body)
    check(cx is not None and abs(cx - (w - 1) / 2) < 2 and abs(cy - (h - 1) / 2) < 2,
          "planet %s: disc centred where the camera looks" % body)
    check(abs(radius - expected) < 0.03 * expected,
          "planet %s: disc radius matches the camera distance" % body)

# --utc: the sun of an instant. At 2026-12-14 12:00 UTC the subsolar point is
# near (lon -1.3, lat -23.2): seen from (0, -23) the disc is fully lit, seen
# from the opposite side it is dark but for the night lights.
utc_checks = 0
for camera, lit in (("0,-23", True), ("180,23", False)):
    out = os.path.join(temp, "viewer-utc-%s.png" % lit)
    r = run("0", "--offscreen", "--output", out, "--size", "320x240", "--camera", camera,
            "--utc", "2026-12-14T12:00:00Z", "--resolution", "64", "--night-gain", "0")
    w, h, cx, cy, radius = disc(out) if r.returncode == 0 else (0, 0, None, None, 0.0)
    print("  --utc, camera %s: lit disc radius %.1f px" % (camera, radius))
    check(r.returncode == 0 and (radius > 70 if lit else radius < 5),
          "--utc 2026-12-14T12:00:00Z from %s: %s" % (camera, "the lit hemisphere" if lit else "night"))
    utc_checks += 1

# --atmosphere: on by default for the Earth, whose lit disc then grows by the
# glow around its limb; off draws the bare planet.
radii = {}
for air in ("on", "off"):
    out = os.path.join(temp, "viewer-air-%s.png" % air)
    r = run("0", "--offscreen", "--output", out, "--size", "320x240", "--camera", "10,0,4.4",
            "--sun", "10,0", "--resolution", "64", "--atmosphere", air, "--night-gain", "0")
    radii[air] = disc(out)[4] if r.returncode == 0 else 0.0
print("  --atmosphere: lit radius on %.2f px, off %.2f px" % (radii["on"], radii["off"]))
check(radii["off"] > 0 and radii["on"] > radii["off"], "--atmosphere on adds the glow around the limb")
utc_checks += 1

# --mesh: vtkSphereSource and vtkIcosphereSource without texture coordinates
# draw the same disc as the uv sphere (spherical coordinates per fragment).
for mesh in ("sphere", "ico"):
    out = os.path.join(temp, "viewer-mesh-%s.png" % mesh)
    r = run("1", "--offscreen", "--output", out, "--size", "320x240", "--camera", "180,0,6",
            "--sun", "180,0", "--resolution", "64", "--mesh", mesh)
    w, h, cx, cy, radius = disc(out) if r.returncode == 0 else (0, 0, None, None, 0.0)
    expected = (240 / 2) * math.tan(math.asin(1 / 6.0)) / math.tan(math.radians(15))
    print("  --mesh %s: disc radius %.1f px, expected %.1f; %s" % (mesh, radius, expected, r.stderr.strip()[:80]))
    check(r.returncode == 0 and abs(radius - expected) < 0.03 * expected and "WARN" not in r.stderr,
          "--mesh %s: the Moon drawn on a mesh without texture coordinates" % mesh)
    utc_checks += 1

# Bad arguments: non-zero exit, a message, no image.
bad_out = os.path.join(temp, "viewer-bad.png")
cases = [
    (["--bogus"], "unknown argument '--bogus'"),
    (["--size", "12x9000", "--offscreen", "--output", bad_out], "--size"),
    (["--camera", "1,2,0.5", "--offscreen", "--output", bad_out], "--camera"),
    (["--offscreen"], "--offscreen needs --output"),
    (["3"], "unknown argument '3'"),
    (["--utc", "2026-13-14T12:00:00Z", "--offscreen", "--output", bad_out], "no such date"),
    (["--utc", "2026-12-14T12:00:00+01:00", "--offscreen", "--output", bad_out], "must be UTC"),
    (["--photometry", "hapke", "--offscreen", "--output", bad_out], "--photometry expects"),
    (["--mesh", "cube", "--offscreen", "--output", bad_out], "--mesh expects uv, sphere or ico"),
    (["--atmosphere", "maybe", "--offscreen", "--output", bad_out], "--atmosphere expects on or off"),
    (["--exposure", "0", "--offscreen", "--output", bad_out], "--exposure expects"),
    (["--textures", os.path.join(temp, "nowhere"), "--offscreen", "--output", bad_out], "is not a folder"),
]
# A texture folder with a truncated JPEG and one with a file missing.
broken = os.path.join(temp, "broken-textures")
shutil.rmtree(broken, ignore_errors=True)
shutil.copytree(textures, broken)
with open(os.path.join(textures, "earth_day.jpg"), "rb") as f:
    data = f.read()
with open(os.path.join(broken, "earth_day.jpg"), "wb") as f:
    f.write(data[: len(data) // 3])
os.remove(os.path.join(broken, "moon_normal.png"))
with open(os.path.join(broken, "mars_color.jpg"), "wb") as f:
    f.write(b"this is not an image")
cases.append((["0", "--textures", broken, "--offscreen", "--output", bad_out], "earth_day.jpg"))
cases.append((["1", "--textures", broken, "--offscreen", "--output", bad_out], "missing texture"))
cases.append((["2", "--textures", broken, "--offscreen", "--output", bad_out], "not a PNG or JPEG image"))
# The data layer's options: a file that is not there, an array without a
# file, a file that is not NetCDF, an array the file does not have.
not_netcdf = os.path.join(temp, "not-netcdf.nc")
with open(not_netcdf, "w") as f:
    f.write("this is not a NetCDF file\n")
cases.append((["--data", os.path.join(temp, "none.nc"), "--array", "sst", "--offscreen", "--output", bad_out],
              "--data: no file"))
cases.append((["--array", "sst", "--offscreen", "--output", bad_out], "--array needs --data"))
cases.append((["--data", not_netcdf, "--array", "sst", "--offscreen", "--output", bad_out],
              "cannot read the NetCDF file " + not_netcdf))
cases.append((["--opacity", "2", "--offscreen", "--output", bad_out], "--opacity expects"))
cases.append((["--coastlines", "x", "--offscreen", "--output", bad_out], "--coastlines expects a GSHHG resolution"))
cases.append((["--graticule", "0", "--offscreen", "--output", bad_out], "--graticule expects"))
cases.append((["--labels", "--offscreen", "--output", bad_out], "--labels needs --graticule"))
cases.append((["--lit-lines", "--offscreen", "--output", bad_out], "--lit-lines needs --graticule"))
cases.append((["--scattering", "double", "--offscreen", "--output", bad_out], "--scattering expects"))
cases.append((["--data-layer", "sideways", "--offscreen", "--output", bad_out], "--data-layer expects"))
cdl = os.path.join(temp, "tiny.cdl")
with open(cdl, "w") as f:
    f.write("netcdf tiny {\ndimensions: lat = 2 ; lon = 4 ;\nvariables:\n"
            "  double lat(lat) ; lat:units = \"degrees_north\" ;\n"
            "  double lon(lon) ; lon:units = \"degrees_east\" ;\n"
            "  float t(lat, lon) ;\ndata:\n  lat = -45, 45 ;\n  lon = 45, 135, 225, 315 ;\n"
            "  t = 1, 2, 3, 4, 5, 6, 7, 8 ;\n}\n")
tiny = os.path.join(temp, "tiny.nc")
subprocess.run(["ncgen", "-o", tiny, cdl], check=True)
cases.append((["--data", tiny, "--array", "sst", "--offscreen", "--output", bad_out],
              "no array 'sst' in " + tiny + " (it has: t)"))
# Tiled layers: a file GDAL cannot open, a map that is not global, a cache too small.
cases.append((["--day", os.path.join(temp, "none.tif"), "--offscreen", "--output", bad_out],
              "--day: " + os.path.join(temp, "none.tif") + ": GDAL cannot open it"))
part = os.path.join(temp, "part.tif")
subprocess.run(["gdal_translate", "-q", "-a_srs", "EPSG:4326", "-a_ullr", "0", "40", "20", "30",
                os.path.join(textures, "moon_color.jpg"), part], check=True)
cases.append((["1", "--normal", part, "--offscreen", "--output", bad_out],
              "--normal: " + part + ": it covers longitudes 0 to 20 and latitudes 30 to 40"))
cases.append((["--tile-cache", "2", "--offscreen", "--output", bad_out], "--tile-cache expects"))
for args, message in cases:
    if os.path.exists(bad_out):
        os.remove(bad_out)
    r = run(*args)
    said = r.stderr.strip().splitlines()[0] if r.stderr.strip() else "(nothing)"
    check(r.returncode != 0 and message in r.stderr and not os.path.exists(bad_out),
          "%s -> exit %d, says: %s" % (" ".join(args), r.returncode, said))

print("%d passed, %d failed" % (3 * 4 + utc_checks + len(cases) - len(failures), len(failures)))
sys.exit(1 if failures else 0)
