"""A NetCDF field coloured with the Planet look in pvbatch (1 rank, or N with
mpiexec): a CF lat-lon file made here with ncgen (10-degree cells, fill values
in a box), read by ParaView's NetCDF reader on its sphere, shown as Planet
with the day map by spherical texture coordinates and coloured by the field.
Looking straight down at a cell with the sun behind the camera, the pixel is
the colour map's colour of the cell's value (within 2 levels); looking at
the fill values, the day map shows. Writes the image for the 1-rank /
N-rank comparison (planet_paraview_check.py).

    [mpiexec -np N] pvbatch planet_paraview_data.py --plugin P --image out.png --work DIR
"""
import argparse
import math
import os
import subprocess
import sys

HERE = os.environ.get("PLANETSHADING_TESTING_DIR") or os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples"))
import paraview_netcdf as netcdf  # noqa: E402
import paraview_planet as planet  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--image", required=True)
parser.add_argument("--work", required=True)
args = parser.parse_args()
rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()


def sst(lat, lon):
    return 30.0 - 0.3 * abs(lat) + 0.01 * lon


def filled(lat, lon):
    return 10.0 < lat < 50.0 and 100.0 < lon < 150.0


path = os.path.join(args.work, "field-rank%d.nc" % rank)  # each rank its own copy: no race
lats = [-85.0 + 10.0 * j for j in range(18)]
lons = [5.0 + 10.0 * i for i in range(36)]
values = ["-999" if filled(la, lo) else "%.3f" % sst(la, lo) for la in lats for lo in lons]
os.makedirs(args.work, exist_ok=True)
with open(path + ".cdl", "w") as f:
    f.write("netcdf field {\ndimensions: lat = 18 ; lon = 36 ;\nvariables:\n"
            "  double lat(lat) ; lat:units = \"degrees_north\" ;\n"
            "  double lon(lon) ; lon:units = \"degrees_east\" ;\n"
            "  float sst(lat, lon) ; sst:_FillValue = -999.f ;\n"
            "data:\n  lat = %s ;\n  lon = %s ;\n  sst = %s ;\n}\n"
            % (", ".join(map(str, lats)), ", ".join(map(str, lons)), ", ".join(values)))
subprocess.run(["ncgen", "-o", path, path + ".cdl"], check=True)

planet.load_plugin(args.plugin, remote=False)
view = simple.GetActiveViewOrCreate("RenderView")
reader = netcdf.open_field(path)
display, lut = netcdf.show_field(reader, "sst", view, value_range=(0.0, 35.0))
display.PlanetNightTexture = None  # the day map alone under the data
display.PlanetCloudTexture = None
display.SetScalarBarVisibility(view, False)
sun = planet.set_sun_and_camera(view, 200, 200)
sun.Type = "Positional"
sun.ConeAngle = 180


def centre(lon, lat):
    """The centre pixel looking straight down at (lon, lat), the sun behind the camera."""
    d = (math.cos(math.radians(lat)) * math.cos(math.radians(lon)),
         math.cos(math.radians(lat)) * math.sin(math.radians(lon)), math.sin(math.radians(lat)))
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraPosition = [3.0 * c for c in d]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 10
    sun.Position = [26.0 * c for c in d]
    shot = os.path.join(args.work, "centre.png")
    simple.SaveScreenshot(shot, view, ImageResolution=[200, 200])  # written by rank 0
    if rank != 0:
        return None
    reader = vtkPNGReader()
    reader.SetFileName(shot)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    return scalars.GetTuple(100 * 200 + 100)[:3] if scalars else None


failures = 0
for lon, lat in ((45.0, 5.0), (275.0, -35.0)):
    pixel = centre(lon, lat)
    rgb = [0.0, 0.0, 0.0]
    lut.GetClientSideObject().GetColor(sst(lat, lon), rgb)
    expected = [round(255 * c) for c in rgb]
    if rank == 0:
        ok = pixel is not None and max(abs(a - b) for a, b in zip(pixel, expected)) <= 2
        print("%s: at %g E %g N the colour map's colour of %.2f: %s, expected %s"
              % ("ok" if ok else "FAILED", lon, lat, sst(lat, lon), pixel, expected))
        failures += 0 if ok else 1
filled_pixel = centre(125.0, 30.0)
simple.ColorBy(display, None)
plain = centre(125.0, 30.0)
simple.ColorBy(display, ("CELLS", "sst"))
if rank == 0:
    ok = filled_pixel is not None and filled_pixel == plain
    print("%s: a fill value shows the day map: %s (not coloured: %s)"
          % ("ok" if ok else "FAILED", filled_pixel, plain))
    failures += 0 if ok else 1
# The view for the 1-rank / N-rank comparison.
view.CameraPosition = [2.2, 2.2, 1.4]
view.CameraViewAngle = 30
sun.Position = [20, 12, 8]
simple.SaveScreenshot(args.image, view, ImageResolution=[200, 200])
if rank == 0:
    print("data:", args.image, "ranks:", servermanager.ActiveConnection.GetNumberOfDataPartitions())
if failures:
    sys.exit(1)  # (pvbatch tears its views down itself at a normal end)
