"""The plugin's SunEphemeris proxy in pvbatch: the subsolar point of a UTC
instant against the almanac, its direction against the subsolar point, and
the Earth lit from it: seen from the sun's side the disc's centre is day,
from the other side night. Then the Planet representation's sky shell: the
day limb seen close up glows blue just outside the planet with SkyShell on,
and is black there with it off. A radius-0.5 sphere (ParaView's Sphere's)
with the atmosphere: no warning, and radius 1's image from twice as far. And
the representation's own sun (Sun "UTC") with ParaView's light kit on: the
same images as the hand-made sun without the kit, where the kit alone lights
the night side.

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


def read_rgb(path):
    """The PNG's red, green and blue, rows from the bottom."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)


def centre_brightness(path, half=20):
    rgb = read_rgb(path)
    h, w, _ = rgb.shape
    return float(rgb[h // 2 - half:h // 2 + half, w // 2 - half:w // 2 + half].mean())


def check_lighting(plugin, image_dir):
    planet.load_plugin(plugin, remote=False)
    sphere, frames = planet.build_earth(resolution=64, ghost_cells=False)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = planet.show_planet(frames, view)
    display.CloudShadowStrength = 0.0
    sun = planet.set_sun_and_camera(view, 300, 300)
    utc = "2026-12-14T12:00:00Z"
    planet.set_sun_from_utc(sun, utc)
    d = [p / 20.0 for p in sun.Position]
    brightness = both_sides(view, d, image_dir, "sun")
    expect(brightness["sun side"] > 40.0 and brightness["night side"] < 0.25 * brightness["sun side"],
           "lit from the UTC instant's sun: day under it, night opposite")
    check_representation_sun(view, display, sun, d, utc, image_dir)
    return sphere


def both_sides(view, d, image_dir, name):
    """Screenshots from the sun's side and from the opposite one; their disc
    centres' brightness."""
    brightness = {}
    for side, sign in (("sun side", 1.0), ("night side", -1.0)):
        view.CameraPosition = [4.0 * sign * c for c in d]
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        path = os.path.join(image_dir, "%s-%s.png" % (name, side.split()[0]))
        simple.SaveScreenshot(path, view, ImageResolution=[300, 300])
        brightness[side] = centre_brightness(path)
        print("%s (%s): the disc's centre %.1f levels (%s)" % (side, name, brightness[side], path))
    return brightness


def check_representation_sun(view, display, light, d, utc, image_dir):
    """The Planet representation's Sun property with ParaView's light kit:
    without it the kit lights the night side; with Sun "UTC" the planet is
    drawn as under the hand-made sun alone."""
    simple.RemoveLight(light)
    view.UseLight = 1  # ParaView's light kit, as a new view has it
    kit = both_sides(view, d, image_dir, "kit")
    expect(kit["night side"] > 40.0, "the light kit alone lights the night side (no night)")
    display.SunUTC = utc
    display.Sun = 2  # UTC
    own = both_sides(view, d, image_dir, "repsun")
    for side in ("sun", "night"):
        a = read_rgb(os.path.join(image_dir, "sun-%s.png" % side))
        b = read_rgb(os.path.join(image_dir, "repsun-%s.png" % side))
        diff = abs(a - b)
        print("%s side: the representation's sun against the hand-made one: largest difference "
              "%d levels, %d values differ" % (side, diff.max(), (diff > 0).sum()))
        expect(diff.max() <= 2 and (diff > 0).mean() < 0.001,
               "Sun UTC with the light kit on: the %s side as under the hand-made sun alone" % side)
    ephemeris = planet.sun_ephemeris(utc)
    display.SunLongitude = ephemeris.GetProperty("SubsolarLongitude")[0]
    display.SunLatitude = ephemeris.GetProperty("SubsolarLatitude")[0]
    display.Sun = 1  # a direction: above the instant's subsolar point
    both_sides(view, d, image_dir, "dirsun")
    for side in ("sun", "night"):
        diff = abs(read_rgb(os.path.join(image_dir, "repsun-%s.png" % side)) -
                   read_rgb(os.path.join(image_dir, "dirsun-%s.png" % side)))
        expect(diff.max() <= 1, "Sun Direction above the subsolar point: the %s side as Sun UTC's "
               "(largest difference %d)" % (side, diff.max()))
    display.Sun = 2
    display.SunUTC = "not an instant"  # an error, and the sun stays
    again = both_sides(view, d, image_dir, "badutc")
    expect(abs(again["night side"] - own["night side"]) < 0.5,
           "an instant that does not parse leaves the sun where it was")
    # The sky shell's check goes on under this sun, with the kit on.


def central_rows(path):
    """Mean red, green and blue of each image row (from the bottom), over the middle half of the columns."""
    rgb = read_rgb(path)
    w = rgb.shape[1]
    return rgb[:, w // 4:3 * w // 4].mean(axis=1)


def check_sky_shell(image_dir):
    """The day limb, close up: the camera on the sun's side, aimed at the
    limb's tangent point, the sky upwards in the image."""
    view = simple.GetActiveView()
    display = simple.GetDisplayProperties(simple.GetActiveSource(), view)
    display.PlanetAtmosphere = 1  # the Earth's air
    display.AtmosphereModelRadius = 1.0  # the mesh's radius
    sun = planet.sun_ephemeris("2026-12-14T12:00:00Z").GetProperty("SunDirection")
    sun = [sun[i] for i in range(3)]  # check_lighting's sun
    # u: a unit vector perpendicular to the sun; the tangent point seen from 6 radii.
    up = [0.0, 0.0, 1.0]
    dot = sum(a * b for a, b in zip(up, sun))
    u = [a - dot * b for a, b in zip(up, sun)]
    n = math.sqrt(sum(a * a for a in u))
    u = [a / n for a in u]
    distance = 6.0
    theta = math.acos(1.0 / distance)
    tangent = [math.cos(theta) * s + math.sin(theta) * v for s, v in zip(sun, u)]
    camera = [distance * s for s in sun]
    ray = [t - c for t, c in zip(tangent, camera)]
    r = math.sqrt(sum(a * a for a in ray))
    ray = [a / r for a in ray]
    along = sum(t * d for t, d in zip(tangent, ray))
    outward = [t - along * d for t, d in zip(tangent, ray)]
    view.CameraPosition = camera
    view.CameraFocalPoint = tangent
    view.CameraViewUp = outward
    view.CameraViewAngle = 1.5  # the glow is tens of kilometres thick
    rows = {}
    for sky in (1, 0):
        display.SkyShell = sky
        path = os.path.join(image_dir, "sky-%s.png" % ("on" if sky else "off"))
        simple.SaveScreenshot(path, view, ImageResolution=[300, 300])
        rows[sky] = central_rows(path)
    # The limb: the highest row the planet lights without the shell.
    lit = [r for r in range(len(rows[0])) if rows[0][r].sum() > 15.0]
    limb = max(lit) if lit else len(rows[0]) // 2
    on = rows[1][limb + 2:limb + 8].mean(axis=0)
    off = rows[0][limb + 2:limb + 8].mean(axis=0)
    print("the limb at row %d; 2-8 rows above it, mean RGB with the shell %.1f %.1f %.1f, "
          "without %.1f %.1f %.1f" % ((limb,) + tuple(on) + tuple(off)))
    expect(bool(lit) and on[2] > 20.0 and on[2] > on[0] and off.max() < 2.0,
           "SkyShell: blue glow above the day limb (blue > red), black without it")
    display.SkyShell = 1
    # The precomputed model (AtmosphereScattering 1): the limb's glow of all
    # orders, another image; back to single scattering, the first again.
    single = os.path.join(image_dir, "sky-on.png")
    tables = os.path.join(image_dir, "sky-precomputed.png")
    again = os.path.join(image_dir, "sky-single-again.png")
    display.AtmosphereScattering = 1
    simple.SaveScreenshot(tables, view, ImageResolution=[300, 300])
    display.AtmosphereScattering = 0
    simple.SaveScreenshot(again, view, ImageResolution=[300, 300])
    glow = central_rows(tables)[limb + 2:limb + 8].mean(axis=0)
    changed = abs(read_rgb(tables) - read_rgb(single)).mean()
    back = abs(read_rgb(again) - read_rgb(single)).max()
    print("AtmosphereScattering precomputed: glow %.1f %.1f %.1f, mean change %.2f levels; back to "
          "single: largest difference %d" % (tuple(glow) + (changed, back)))
    expect(glow[2] > 20.0 and glow[2] > glow[0] and changed > 0.5 and back == 0,
           "AtmosphereScattering: the precomputed model's blue glow, another image; single again "
           "gives the first image")
    return camera, tangent, outward


def check_half_radius(sphere, camera, tangent, outward, image_dir):
    """ParaView's Sphere has radius 0.5: with AtmosphereModelRadius 0 (the
    data's radius) the atmosphere follows it, with no warning, and the limb
    seen from half as far is the radius-1 planet's image, its sky included;
    a model radius that disagrees with the data warns."""
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    view = simple.GetActiveView()
    display = simple.GetDisplayProperties(simple.GetActiveSource(), view)
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    sphere.Radius = 0.5
    display.AtmosphereModelRadius = 1.0
    simple.Render(view)
    mismatch = messages.GetOutput()
    before = len(mismatch)
    display.AtmosphereModelRadius = 0.0  # the data's
    view.CameraPosition = [0.5 * c for c in camera]
    view.CameraFocalPoint = [0.5 * c for c in tangent]
    view.CameraViewUp = outward
    view.CameraViewAngle = 1.5
    path = os.path.join(image_dir, "sky-half.png")
    simple.SaveScreenshot(path, view, ImageResolution=[300, 300])
    after = messages.GetOutput()[before:]
    vtkOutputWindow.SetInstance(previous)
    expect("radius" in mismatch, "a model radius of 1 on a sphere of 0.5 warns (%r)" % mismatch[-160:])
    expect("Warn" not in after and "ERR" not in after and "rror" not in after,
           "a radius-0.5 sphere with the data's radius: no warning (%r)" % after[-160:])
    a = read_rgb(os.path.join(image_dir, "sky-on.png"))
    b = read_rgb(path)
    diff = abs(a - b)
    rows = central_rows(path)
    lit = [r for r in range(len(rows)) if rows[r].sum() > 15.0]
    print("radius 0.5 against radius 1, camera at half the distance: largest difference %d "
          "levels; the planet lit up to row %s" % (diff.max(), max(lit) if lit else None))
    expect(diff.max() <= 1 and bool(lit),
           "radius 0.5: the limb and its sky as radius 1's from twice as far (within 1 level)")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--image-dir", default=".")
    args = parser.parse_args()
    sphere = check_lighting(args.plugin, args.image_dir)
    camera, tangent, outward = check_sky_shell(args.image_dir)
    check_half_radius(sphere, camera, tangent, outward, args.image_dir)
    check_almanac()
    if failures:
        sys.exit("%d check(s) failed" % len(failures))


if __name__ == "__main__":
    main()
