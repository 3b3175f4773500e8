"""The plugin's SunEphemeris proxy in pvbatch: the subsolar point of a UTC
instant against the almanac, its direction against the subsolar point, and
the Earth lit from it: seen from the sun's side the disc's centre is day,
from the other side night.

    pvbatch planet_paraview_sun.py --plugin P [--image-dir D]
"""
import argparse
import math
import os
import sys

HERE = os.environ.get("PLANETSHADING_TESTING_DIR") or os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples"))
import paraview_planet as planet  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

failures = []


def expect(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def angle_difference(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def check_almanac():
    # The 1996 Air Almanac: the sun's Greenwich hour angle on 1996-09-18 at
    # 07:20 UT is 291 deg 28.8' (quoted by G. Talge, NavList, 1996-08-28),
    # so the subsolar longitude is 68.52 east (as TestSunEphemeris.cxx).
    ephemeris = planet.sun_ephemeris("1996-09-18T07:20:00Z")
    lat = ephemeris.GetProperty("SubsolarLatitude")[0]
    lon = ephemeris.GetProperty("SubsolarLongitude")[0]
    print("1996-09-18 07:20 UT: subsolar point %.4f N %.4f E" % (lat, lon))
    expect(angle_difference(lon, 360.0 - (291.0 + 28.8 / 60.0)) < 0.05,
           "the subsolar longitude is the Air Almanac's (0.05 deg)")
    d = [ephemeris.GetProperty("SunDirection")[i] for i in range(3)]
    # u = 0 at 180 W lies along +x: longitude L is at the angle L + 180 from +x.
    dir_lat = math.degrees(math.asin(d[2]))
    dir_lon = math.degrees(math.atan2(d[1], d[0])) - 180.0
    expect(abs(math.sqrt(sum(c * c for c in d)) - 1.0) < 1e-9 and abs(dir_lat - lat) < 1e-9 and
           angle_difference(dir_lon, lon) < 1e-9,
           "SunDirection is the unit vector to the subsolar point")


def centre_brightness(path, half=20):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return float(rgb[h // 2 - half:h // 2 + half, w // 2 - half:w // 2 + half].mean())


def check_lighting(plugin, image_dir):
    planet.load_plugin(plugin, remote=False)
    _, frames = planet.build_earth(resolution=64, ghost_cells=False)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = planet.show_planet(frames, view)
    display.CloudShadowStrength = 0.0
    sun = planet.set_sun_and_camera(view, 300, 300)
    utc = "2026-12-14T12:00:00Z"
    planet.set_sun_from_utc(sun, utc)
    d = [p / 20.0 for p in sun.Position]
    brightness = {}
    for side, sign in (("sun side", 1.0), ("night side", -1.0)):
        view.CameraPosition = [4.0 * sign * c for c in d]
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        path = os.path.join(image_dir, "sun-%s.png" % side.split()[0])
        simple.SaveScreenshot(path, view, ImageResolution=[300, 300])
        brightness[side] = centre_brightness(path)
        print("%s: the disc's centre %.1f levels (%s)" % (side, brightness[side], path))
    expect(brightness["sun side"] > 40.0 and brightness["night side"] < 0.25 * brightness["sun side"],
           "lit from the UTC instant's sun: day under it, night opposite")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--image-dir", default=".")
    args = parser.parse_args()
    check_lighting(args.plugin, args.image_dir)
    check_almanac()
    if failures:
        sys.exit("%d check(s) failed" % len(failures))


if __name__ == "__main__":
    main()
