"""Checks of the plugin's test runs (Debian's /usr/bin/python3 with VTK 9.1):

    planet_paraview_check.py BASELINE SERIAL_PNG SERIAL_TXT [NAME PNG TXT RANKS]...

- the serial image matches the baseline (VTK's regression metric, as the main
  suite's image tests; a missing baseline fails);
- each other run's image matches the serial image the same way, and value by
  value: at most 0.1 % of the values more than 8 levels apart (VTK's metric
  smooths and thresholds each pixel: it would not see a rank shading its
  piece differently);
- each other run's data was split across RANKS ranks (every rank computed
  points), its owned (non-ghost) points cover the serial run's, and every one
  has the serial run's frame (matched by position and texture coordinates)
  within 1e-6 per component.
"""
import os
import sys
import tempfile

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

THRESHOLD = 0.15  # the main suite's (Module/Rendering/Testing/Cxx/PlanetRegressionTest.h)
failures = 0


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += 0 if ok else 1


def images_match(test_png, valid_png):
    reader = vtkPNGReader()
    reader.SetFileName(test_png)
    testing = vtkTesting()
    for arg in ("-V", os.path.abspath(valid_png), "-T", tempfile.mkdtemp()):
        testing.AddArgument(arg)
    return testing.RegressionTest(reader, THRESHOLD) == vtkTesting.PASSED


def pixel_values(png):
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(int)


def values_match(test_png, valid_png, levels=8, fraction=0.001):
    """At most `fraction` of the values more than `levels` apart; prints the figures."""
    a, b = pixel_values(test_png), pixel_values(valid_png)
    if a.shape != b.shape:
        print(f"  image sizes differ: {a.shape} against {b.shape}")
        return False
    difference = numpy.abs(a - b)
    over = int(numpy.sum(difference > levels))
    print(f"  {over} of {difference.size} values more than {levels} levels apart, "
          f"largest difference {int(difference.max())}")
    return over <= fraction * difference.size


def keys_of(table):
    """A point's position and texture coordinates, rounded to 1e-7: the same point in two runs."""
    return [tuple(k) for k in numpy.round(table[:, :5] * 1e7).astype(numpy.int64)]


def frames_by_key(table):
    return dict(zip(keys_of(table), table[:, 5:14]))


def main(argv):
    baseline, serial_png, serial_txt = argv[1:4]
    check(images_match(serial_png, baseline), "1 rank: the image matches the baseline")
    serial = frames_by_key(numpy.loadtxt(serial_txt))
    runs = argv[4:]
    data = []
    if "--data" in runs:  # a NetCDF field: 1 and 2 ranks
        at = runs.index("--data")
        data, runs = runs[at + 1:at + 3], runs[:at]
    moon = []
    if "--moon" in runs:  # the normal-mapped Moon: pvbatch, then client- and server-side
        at = runs.index("--moon")  # rendering from pvpython, then from the GUI
        moon, runs = runs[at + 1:at + 6], runs[:at]
    if data:
        written = all(os.path.exists(png) for png in data)
        check(written, "data: both runs wrote their images")
        if written:
            check(values_match(data[1], data[0]),
                  "data: 2 ranks' image equals 1 rank's value by value (0.1 % over 8 levels)")
    for name, png in zip(("client-side rendering", "server-side rendering",
                          "the GUI, client-side rendering", "the GUI, server-side rendering"),
                         moon[1:]):
        written = os.path.exists(png)
        check(written, f"moon, {name}: the run wrote its image")
        if written:
            check(values_match(png, moon[0]),
                  f"moon, {name}: the image equals pvbatch's value by value (0.1 % over 8 levels)")
    for i in range(0, len(runs), 4):
        name, png, txt, ranks = runs[i], runs[i + 1], runs[i + 2], int(runs[i + 3])
        written = os.path.exists(png) and os.path.exists(txt)
        check(written, f"{name}: the run wrote its image and table")
        if not written:
            continue
        gathered = numpy.loadtxt(txt)
        table = gathered[gathered[:, 15] == 1]  # each point from the rank that owns it
        print(f"{name}: {len(gathered) - len(table)} ghost points left out")
        per_rank = [int(numpy.sum(table[:, 14] == r)) for r in range(ranks)]
        print(f"{name}: {len(table)} points gathered, per rank {per_rank}")
        check(all(n > 0 for n in per_rank) and sum(per_rank) == len(table),
              f"{name}: the data is split across the {ranks} ranks")
        keys = keys_of(table)
        missing, worst = 0, 0.0
        for key, frame in zip(keys, table[:, 5:14]):
            reference = serial.get(key)
            if reference is None:
                missing += 1
                continue
            worst = max(worst, float(numpy.max(numpy.abs(frame - reference))))
        print(f"{name}: {missing} points without a serial counterpart, "
              f"largest frame difference {worst:.3g}")
        covered = len(set(keys))
        print(f"{name}: the owned points cover {covered} of the serial run's {len(serial)} keys")
        check(covered == len(serial), f"{name}: every serial point is owned by one of the ranks")
        check(missing == 0 and worst <= 1e-6,
              f"{name}: every gathered frame equals the serial run's within 1e-6")
        check(images_match(png, serial_png), f"{name}: the image matches the 1-rank image")
        check(values_match(png, serial_png),
              f"{name}: the image equals the 1-rank image value by value (0.1 % over 8 levels)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
