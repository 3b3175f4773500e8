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
