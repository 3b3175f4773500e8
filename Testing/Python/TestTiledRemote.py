"""A tiled layer read over HTTP through GDAL's /vsicurl/, from a server on
127.0.0.1 that this test starts (range requests, as NASA's, USGS's and cloud
buckets' servers answer): a close-up completes having fetched a small part of
the file; with the server stopped the view keeps its resident tiles, draws
the parent level where tiles fail, and says so once; with the server back
(slow to answer) the view completes again and says that reads work again.

Usage: TestTiledRemote.py TEXTURE_DIR TEMP_DIR   (PYTHONPATH at the package; an X display)
The server runs in a process of its own (this script with --serve): VTK's
Python calls hold the interpreter's lock while GDAL waits for the server.
"""
import http.server
import os
import subprocess
import sys
import threading
import time

from planetshading import vtkPlanetMapper, vtkPlanetTileSource
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

class RangeHandler(http.server.BaseHTTPRequestHandler):
    """GET and HEAD of the one file, with Range: bytes=A-B; counts what it sends."""
    path_on_disk = ""
    count_file = ""
    delay = 0.0
    sent = 0
    lock = threading.Lock()

    def log_message(self, *args):
        pass

    def head_or_get(self, body):
        time.sleep(RangeHandler.delay)
        size = os.path.getsize(RangeHandler.path_on_disk)
        start, end = 0, size - 1
        ranged = self.headers.get("Range", "").startswith("bytes=")
        if ranged:
            a, b = self.headers["Range"][6:].split("-")
            start, end = int(a), min(size - 1, int(b) if b else size - 1)
        self.send_response(206 if ranged else 200)
        self.send_header("Accept-Ranges", "bytes")
        self.send_header("Content-Length", str(end - start + 1))
        if ranged:
            self.send_header("Content-Range", "bytes %d-%d/%d" % (start, end, size))
        self.end_headers()
        if body:
            with open(RangeHandler.path_on_disk, "rb") as f:
                f.seek(start)
                data = f.read(end - start + 1)
            self.wfile.write(data)
            with RangeHandler.lock:  # the server answers on several threads
                RangeHandler.sent += len(data)
                with open(RangeHandler.count_file + ".part", "w") as f:
                    f.write(str(RangeHandler.sent))
                os.replace(RangeHandler.count_file + ".part", RangeHandler.count_file)

    def do_HEAD(self):
        self.head_or_get(False)

    def do_GET(self):
        self.head_or_get(True)


def serve_main(path, port, delay, count_file, port_file):
    RangeHandler.path_on_disk, RangeHandler.count_file = path, count_file
    RangeHandler.delay = delay
    server = http.server.ThreadingHTTPServer(("127.0.0.1", port), RangeHandler)
    server.allow_reuse_address = True
    with open(port_file + ".part", "w") as f:
        f.write(str(server.server_address[1]))
    os.replace(port_file + ".part", port_file)
    server.serve_forever()


if len(sys.argv) > 1 and sys.argv[1] == "--serve":
    serve_main(sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5], sys.argv[6])
    sys.exit(0)

textures, temp = sys.argv[1:3]
os.makedirs(temp, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


# An 8192 x 4096 COG of the bundled day map (GDAL's tools).
cog = os.path.join(temp, "day-8192.tif")
if not os.path.exists(cog):
    subprocess.run(["gdal_translate", "-q", "-of", "COG", "-outsize", "8192", "4096", "-r", "bilinear",
                    "-a_srs", "EPSG:4326", "-a_ullr", "-180", "90", "180", "-90",
                    "-co", "BLOCKSIZE=256", "-co", "COMPRESS=DEFLATE",
                    os.path.join(textures, "earth_day.jpg"), cog + ".part"], check=True)
    os.replace(cog + ".part", cog)
size = os.path.getsize(cog)
count_file = os.path.join(temp, "sent")
port_file = os.path.join(temp, "port")


def serve(port=0, delay=0.0):
    """Starts the server process; returns it and its port."""
    for f in (count_file, port_file):
        if os.path.exists(f):
            os.remove(f)
    process = subprocess.Popen([sys.executable, __file__, "--serve", cog, str(port), str(delay),
                                count_file, port_file])
    for _ in range(200):
        if os.path.exists(port_file):
            with open(port_file) as f:
                return process, int(f.read())
        time.sleep(0.05)
    process.kill()
    sys.exit("FAILED: the HTTP server did not start")


def sent():
    if not os.path.exists(count_file):
        return 0
    with open(count_file) as f:
        return int(f.read() or 0)


server, port = serve()
os.environ["GDAL_DISABLE_READDIR_ON_OPEN"] = "EMPTY_DIR"  # no listing of the folder
os.environ["GDAL_HTTP_TIMEOUT"] = "5"  # seconds: a stopped server fails fast

tiles = vtkPlanetTileSource()
tiles.SetFileName("/vsicurl/http://127.0.0.1:%d/day-8192.tif" % port)
check(tiles.Initialize() and tiles.GetWidth() == 8192 and tiles.GetNumberOfOverviews() > 0,
      "opens the COG over HTTP: %dx%d, %d overviews" % (tiles.GetWidth(), tiles.GetHeight(),
                                                       tiles.GetNumberOfOverviews()))
sphere = vtkTexturedSphereSource()
sphere.SetThetaResolution(256)
sphere.SetPhiResolution(128)
mapper = vtkPlanetMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
mapper.SetLayerTiles(vtkPlanetMapper.DAY, tiles)
mapper.SetTileRetryInterval(0.2)
warnings = []


@calldata_type(VTK_STRING)
def on_warning(obj, event, message):
    warnings.append(message)


mapper.AddObserver(vtkCommand.WarningEvent, on_warning)
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().LightingOff()
renderer = vtkRenderer()
renderer.AddActor(actor)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(300, 300)
window.AddRenderer(renderer)
camera = renderer.GetActiveCamera()


def look(x, y, z):
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(x, y, z)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(30)
    renderer.ResetCameraClippingRange()


def render_until_complete(limit=400):
    """Renders until nothing is pending nor failed."""
    for n in range(limit):
        mapper.WaitForTiles()
        window.Render()
        if mapper.GetTilesComplete() and mapper.GetNumberOfFailedTiles(vtkPlanetMapper.DAY) == 0:
            return n + 1
        time.sleep(0.02)
    return limit


def centre_brightness():
    """The brightest channel at the view's centre."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ShouldRerenderOff()
    grab.Update()
    return max(grab.GetOutput().GetScalarComponentAsDouble(150, 150, 0, c) for c in range(3))


look(-1.1, -0.1, 0.35)  # close over the Atlantic
renders = render_until_complete()
fetched = sent()
check(mapper.GetTilesComplete() and fetched < 0.25 * size,
      "a close-up completes after %d renders, having fetched %d of %d bytes (%.1f %%)"
      % (renders, fetched, size, 100.0 * fetched / size))
resident = mapper.GetNumberOfResidentTiles(vtkPlanetMapper.DAY)

# The server goes away; the view moves to where nothing is resident.
server.kill()
server.wait()
look(1.1, 0.1, -0.35)  # the other side
for _ in range(30):
    mapper.WaitForTiles()
    window.Render()
    time.sleep(0.02)
failed = mapper.GetNumberOfFailedTiles(vtkPlanetMapper.DAY)
check(failed > 0 and mapper.GetNumberOfResidentTiles(vtkPlanetMapper.DAY) >= resident - 4,
      "server stopped: %d tiles failed, %d resident kept (had %d)"
      % (failed, mapper.GetNumberOfResidentTiles(vtkPlanetMapper.DAY), resident))
brightness = centre_brightness()
check(brightness > 10, "the parent level is drawn where tiles failed (not black: %d)" % brightness)
check(len(warnings) == 1, "said once what failed (%d warnings): %s"
      % (len(warnings), " ".join(warnings[0].split())[-160:] if warnings else ""))

# Back, and slow (50 ms a request).
server, port = serve(port, 0.05)
renders = render_until_complete()
check(mapper.GetTilesComplete() and mapper.GetNumberOfFailedTiles(vtkPlanetMapper.DAY) == 0,
      "server back (slow): the view completes after %d renders" % renders)
check(len(warnings) == 2 and "reads again" in warnings[1],
      "and says that reads work again: %s" % (" ".join(warnings[1].split())[-100:] if len(warnings) > 1 else ""))
server.kill()
server.wait()
print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
