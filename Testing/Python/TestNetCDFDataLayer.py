"""Model grids from VTK's NetCDF reader drawn with the planet look: CF files
made here from CDL text with ncgen (a lat-lon grid with a fill value, and a
curvilinear grid with 2-D coordinates), read by vtkNetCDFCFReader with
SphericalCoordinates on, through vtkGeometryFilter and vtkPolyDataNormals,
drawn by vtkPlanetMapper with spherical texture coordinates (no uv) and the
data layer. Looking straight down at known longitudes and latitudes (the sun
behind the camera), the pixel under the view's centre shows the lookup
table's colour of that cell's value, fill values show the day map, and the
day map lies under the data (longitude 0 along +x: SetSphericalLongitudeAtX(0)).
A model's cloud fraction stands in for the cloud density (vtkPlanetFieldToImage).
An MPAS-like mesh (12 cells, made here) read by vtkMPASReader shows each cell's
value at its centre, at the mesh's own radius (6371 km). A file cut in its
header gets the reader's error and no crash.

Usage: TestNetCDFDataLayer.py TEMP_DIR   (PYTHONPATH at the planetshading package; an X display)
"""
import math
import os
import shutil
import subprocess
import sys

from planetshading import vtkPlanetMapper
from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray  # noqa: F811
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIONetCDF import vtkNetCDFCFReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderWindow, vtkRenderer,
                                         vtkTexture, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

temp = sys.argv[1]
os.makedirs(temp, exist_ok=True)
failures = []
SIZE = 120
FILL = -999.0


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def sst(lat, lon):
    """The field: warm at the equator, a little warmer to the east."""
    return 30.0 - 0.3 * abs(lat) + 0.01 * (lon % 360.0)


def land(lat, lon):
    """Fill values in a box: 10-50 N, 100-150 E."""
    return 10.0 < lat < 50.0 and 100.0 < lon % 360.0 < 150.0


def ncgen(name, cdl):
    cdl_path = os.path.join(temp, name + ".cdl")
    nc_path = os.path.join(temp, name + ".nc")
    with open(cdl_path, "w") as f:
        f.write(cdl)
    subprocess.run(["ncgen", "-o", nc_path, cdl_path], check=True)
    return nc_path


def lat_lon_file():
    lats = [-85.0 + 10.0 * j for j in range(18)]
    lons = [5.0 + 10.0 * i for i in range(36)]
    values = [FILL if land(la, lo) else sst(la, lo) for la in lats for lo in lons]
    return ncgen("latlon", """netcdf latlon {
dimensions: lat = 18 ; lon = 36 ;
variables:
  double lat(lat) ; lat:units = "degrees_north" ;
  double lon(lon) ; lon:units = "degrees_east" ;
  float sst(lat, lon) ; sst:units = "degC" ; sst:_FillValue = -999.f ;
data:
  lat = %s ;
  lon = %s ;
  sst = %s ;
}
""" % (", ".join(map(str, lats)), ", ".join(map(str, lons)), ", ".join("%.4f" % v for v in values)))


def curvilinear_file():
    """A grid of 2-D coordinates, turned 20 degrees in longitude row by row."""
    ny, nx = 16, 32
    lat = [[-75.0 + 10.0 * j for i in range(nx)] for j in range(ny)]
    lon = [[(5.0 + 11.25 * i + 1.25 * j) % 360.0 for i in range(nx)] for j in range(ny)]
    values = [sst(lat[j][i], lon[j][i]) for j in range(ny) for i in range(nx)]
    flat = lambda rows: ", ".join("%.4f" % v for row in rows for v in row)
    return ncgen("curvilinear", """netcdf curvilinear {
dimensions: y = %d ; x = %d ;
variables:
  double lat(y, x) ; lat:units = "degrees_north" ; lat:standard_name = "latitude" ;
  double lon(y, x) ; lon:units = "degrees_east" ; lon:standard_name = "longitude" ;
  float sst(y, x) ; sst:units = "degC" ; sst:coordinates = "lon lat" ;
data:
  lat = %s ;
  lon = %s ;
  sst = %s ;
}
""" % (ny, nx, flat(lat), flat(lon), ", ".join("%.4f" % v for v in values))), lat, lon


def read(path, errors=None):
    reader = vtkNetCDFCFReader()
    if errors is not None:
        reader.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
        reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    reader.SetFileName(path)
    reader.SphericalCoordinatesOn()
    reader.SetReplaceFillValueWithNan(True)
    reader.UpdateInformation()
    for i in range(reader.GetNumberOfVariableArrays()):
        reader.SetVariableArrayStatus(reader.GetVariableArrayName(i), 1)
    reader.Update()
    return reader


def day_map():
    """West of 0 dark (level 60), east of it bright (level 180), 180 W at the left edge."""
    image = vtkImageData()
    image.SetDimensions(64, 32, 1)
    pixels = vtkUnsignedCharArray()
    pixels.SetNumberOfComponents(3)
    pixels.SetNumberOfTuples(64 * 32)
    for j in range(32):
        for i in range(64):
            v = 60 if i < 32 else 180
            pixels.SetTuple3(j * 64 + i, v, v, v)
    image.GetPointData().SetScalars(pixels)
    texture = vtkTexture()
    texture.SetInputData(image)
    return texture


def mpas_file():
    """An MPAS mesh of 12 cells (the icosahedron's vertices as the cells'
    centres, its 20 faces' centres as the MPAS vertices; 1-based indices) on
    the Earth's sphere, a value per cell: 10 + the cell's index."""
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
         (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    R = 6371229.0
    norm = lambda p: [c / math.sqrt(sum(x * x for x in p)) for c in p]
    cells = [norm(v) for v in V]
    verts = [norm([sum(V[i][k] for i in f) / 3 for k in range(3)]) for f in F]
    def around(c):
        fs = [j for j, f in enumerate(F) if c in f]
        # order the faces counterclockwise seen from outside
        n = cells[c]
        e1 = norm([verts[fs[0]][k] - n[k] * sum(verts[fs[0]][m] * n[m] for m in range(3)) for k in range(3)])
        e2 = [n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]]
        ang = lambda j: math.atan2(sum(verts[j][k] * e2[k] for k in range(3)), sum(verts[j][k] * e1[k] for k in range(3)))
        return sorted(fs, key=ang)
    voc = [around(c) for c in range(12)]
    cov = [list(f) for f in F]
    lonlat = lambda p: (math.atan2(p[1], p[0]), math.asin(p[2]))
    value = [10.0 + c for c in range(12)]
    fmt = lambda xs: ", ".join("%.10g" % x for x in xs)
    cdl = """netcdf mpas {
    dimensions:
      Time = UNLIMITED ; nCells = 12 ; nVertices = 20 ; maxEdges = 5 ; vertexDegree = 3 ; nVertLevels = 1 ;
    variables:
      double xCell(nCells) ; double yCell(nCells) ; double zCell(nCells) ;
      double lonCell(nCells) ; double latCell(nCells) ;
      double xVertex(nVertices) ; double yVertex(nVertices) ; double zVertex(nVertices) ;
      double lonVertex(nVertices) ; double latVertex(nVertices) ;
      int verticesOnCell(nCells, maxEdges) ; int nEdgesOnCell(nCells) ;
      int cellsOnVertex(nVertices, vertexDegree) ;
      double temperature(Time, nCells, nVertLevels) ;
      double ts(Time, nCells) ;
    // global attributes:
      :on_a_sphere = "YES" ; :sphere_radius = %.1f ;
    data:
      xCell = %s ; yCell = %s ; zCell = %s ;
      lonCell = %s ; latCell = %s ;
      xVertex = %s ; yVertex = %s ; zVertex = %s ;
      lonVertex = %s ; latVertex = %s ;
      verticesOnCell = %s ;
      nEdgesOnCell = %s ;
      cellsOnVertex = %s ;
      temperature = %s ;
      ts = %s ;
    }
    """ % (R, fmt([R * c[0] for c in cells]), fmt([R * c[1] for c in cells]), fmt([R * c[2] for c in cells]),
           fmt([lonlat(c)[0] for c in cells]), fmt([lonlat(c)[1] for c in cells]),
           fmt([R * v[0] for v in verts]), fmt([R * v[1] for v in verts]), fmt([R * v[2] for v in verts]),
           fmt([lonlat(v)[0] for v in verts]), fmt([lonlat(v)[1] for v in verts]),
           ", ".join(str(j + 1) for row in voc for j in row), ", ".join("5" for _ in range(12)),
           ", ".join(str(c + 1) for row in cov for c in row), fmt(value), fmt(value))
    return ncgen("mpas", cdl), cells, value


def lut():
    table = vtkLookupTable()
    table.SetNumberOfTableValues(64)
    table.SetHueRange(0.66, 0.0)
    table.SetTableRange(0.0, 35.0)
    table.Build()
    return table


def direction(lon, lat):
    lo, la = math.radians(lon), math.radians(lat)
    return (math.cos(la) * math.cos(lo), math.cos(la) * math.sin(lo), math.sin(la))


class View:
    def __init__(self, reader, array):
        surface = vtkGeometryFilter()
        surface.SetInputConnection(reader.GetOutputPort())
        normals = vtkPolyDataNormals()  # smooth lighting on the grid's facets
        normals.SetInputConnection(surface.GetOutputPort())
        normals.SplittingOff()
        self.mapper = vtkPlanetMapper()
        self.mapper.SetInputConnection(normals.GetOutputPort())
        self.mapper.SetSphericalTextureCoordinates(True)
        self.mapper.SetSphericalLongitudeAtX(0.0)  # the reader's geographic frame
        self.mapper.SetScalarModeToUseCellFieldData()
        self.mapper.SelectColorArray(array)
        self.mapper.SetScalarRange(0.0, 35.0)
        self.table = lut()
        self.mapper.SetLookupTable(self.table)
        self.actor = vtkActor()
        self.actor.SetMapper(self.mapper)
        vtkPlanetMapper.SetLayerTexture(self.actor.GetProperty(), vtkPlanetMapper.DAY, day_map())
        prop = self.actor.GetProperty()
        prop.SetAmbient(0.0)
        prop.SetDiffuse(1.0)
        prop.SetSpecular(0.0)
        self.sun = vtkLight()
        self.sun.SetLightTypeToSceneLight()
        self.sun.SetPositional(True)
        self.sun.SetConeAngle(180)
        self.renderer = vtkRenderer()
        self.renderer.AddActor(self.actor)
        self.renderer.AddLight(self.sun)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(SIZE, SIZE)
        self.window.AddRenderer(self.renderer)

    def centre(self, lon, lat, distance=3.0):
        """The centre pixel looking straight down at (lon, lat), the sun behind the camera."""
        d = direction(lon, lat)
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(0, 0, 0)
        camera.SetPosition(*(distance * c for c in d))
        camera.SetViewUp(0, 0, 1) if abs(lat) < 80 else camera.SetViewUp(1, 0, 0)
        camera.SetViewAngle(10)
        self.sun.SetPosition(*(26.0 / 3.0 * distance * c for c in d))
        self.sun.SetFocalPoint(0, 0, 0)
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        image = grab.GetOutput()
        return image.GetPointData().GetScalars().GetTuple3((SIZE // 2) * SIZE + SIZE // 2)


def colour(table, value):
    """The table's colour of `value` as display levels."""
    rgb = [0.0, 0.0, 0.0]
    table.GetColor(value, rgb)
    return tuple(round(255.0 * c) for c in rgb)


def near(a, b, tolerance):
    return max(abs(x - y) for x, y in zip(a, b)) <= tolerance


# A lat-lon grid: the value of the cell under the view, fill values and the day map.
reader = read(lat_lon_file())
grid = reader.GetOutput()
check(grid.GetNumberOfCells() == 18 * 36, "lat-lon: %d cells read" % grid.GetNumberOfCells())
view = View(reader, "sst")
for lon, lat in ((45.0, 5.0), (275.0, -35.0), (185.0, 65.0), (15.0, -75.0)):
    pixel = view.centre(lon, lat)
    expected = colour(view.table, sst(lat, lon))
    check(near(pixel, expected, 2), "lat-lon: at %g E %g N the table's colour of %.2f: %s, expected %s"
          % (lon, lat, sst(lat, lon), pixel, tuple(expected)))
check("data(below clouds)" in view.mapper.GetLayerKey() and "spherical uv(turned)" in view.mapper.GetLayerKey(),
      "lat-lon: the key: " + view.mapper.GetLayerKey())
bright = view.centre(125.0, 30.0)  # fill values, east of 0: the bright half of the day map
view.mapper.ScalarVisibilityOff()
bright_plain = view.centre(125.0, 30.0)
dark_plain = view.centre(-60.0, 30.0)
view.mapper.ScalarVisibilityOn()
check(bright == bright_plain and bright[0] > 170, "lat-lon: a fill value shows the day map: %s" % (bright,))
check(dark_plain[0] < 70, "lat-lon: the day map's west under 60 W: %s (its east %s)" % (dark_plain, bright_plain))

# A curvilinear grid (2-D coordinates): its cells' values where they lie.
path, lats, lons = curvilinear_file()
reader2 = read(path)
view2 = View(reader2, "sst")
view2.mapper.SetScalarModeToUsePointFieldData()  # values at the grid's nodes
for j, i in ((4, 10), (9, 20), (12, 3)):
    pixel = view2.centre(lons[j][i], lats[j][i])
    expected = colour(view2.table, sst(lats[j][i], lons[j][i]))
    check(near(pixel, expected, 2), "curvilinear: at node (%d, %d), %.2f E %.2f N, %s, expected %s"
          % (j, i, lons[j][i], lats[j][i], pixel, tuple(expected)))

# A model's cloud fraction as the cloud layer's density (vtkPlanetFieldToImage):
# white clouds where the field is 1, the clear map where it is 0, and their
# shadows (the mapper's, from the density) beside them.
from planetshading import vtkPlanetFieldToImage  # noqa: E402
clt_values = ["1" if 0 < la < 30 and 20 < lo < 80 else "0" for la in
              [-85.0 + 10.0 * j for j in range(18)] for lo in [5.0 + 10.0 * i for i in range(36)]]
clt_path = ncgen("clouds", """netcdf clouds {
dimensions: lat = 18 ; lon = 36 ;
variables:
  double lat(lat) ; lat:units = "degrees_north" ;
  double lon(lon) ; lon:units = "degrees_east" ;
  float clt(lat, lon) ; clt:units = "1" ;
data:
  lat = %s ;
  lon = %s ;
  clt = %s ;
}
""" % (", ".join(str(-85.0 + 10.0 * j) for j in range(18)), ", ".join(str(5.0 + 10.0 * i) for i in range(36)),
       ", ".join(clt_values)))
clouds_reader = read(clt_path)
density = vtkPlanetFieldToImage()
density.SetInputConnection(clouds_reader.GetOutputPort())
density.SetInputArrayToProcess(0, 0, 0, 1, "clt")  # cell data
density.SetWidth(360)
density.SetHeight(180)
density.Update()
white = vtkImageData()
white.SetDimensions(4, 2, 1)
white.AllocateScalars(3, 3)  # unsigned char, RGB
white.GetPointData().GetScalars().Fill(255)
cloud_view = View(reader, "sst")
cloud_view.mapper.ScalarVisibilityOff()  # the day map and the clouds alone
clear = cloud_view.centre(50.0, 15.0), cloud_view.centre(50.0, -40.0)
for layer, image in ((vtkPlanetMapper.CLOUDS, white), (vtkPlanetMapper.CLOUD_MASK, density.GetOutput())):
    t = vtkTexture()
    t.SetInputData(image)
    vtkPlanetMapper.SetLayerTexture(cloud_view.actor.GetProperty(), layer, t)
cloud_view.mapper.SetCloudShadowStrength(0.75)
cloudy = cloud_view.centre(50.0, 15.0), cloud_view.centre(50.0, -40.0)
check(min(cloudy[0]) > 230 and max(clear[0]) < 200,
      "model clouds: white where the cloud fraction is 1: %s (clear %s)" % (cloudy[0], clear[0]))
check(cloudy[1] == clear[1], "model clouds: the clear map where it is 0: %s" % (cloudy[1],))
check("cloud shadows" in cloud_view.mapper.GetLayerKey(),
      "model clouds cast shadows: " + cloud_view.mapper.GetLayerKey())

# An MPAS-like mesh through vtkMPASReader (its dual grid: the cells' values
# at its points), drawn at its own radius: the colour map's colour of each
# cell's value where the cell's centre is.
from vtkmodules.vtkIONetCDF import vtkMPASReader  # noqa: E402
mpas_path, mpas_cells, mpas_values = mpas_file()
mpas = vtkMPASReader()
mpas.SetFileName(mpas_path)
mpas.UpdateInformation()
mpas.SetPointArrayStatus("ts", 1)
mpas.Update()
check(mpas.GetOutput().GetNumberOfPoints() >= 12 and mpas.GetOutput().GetPointData().GetArray("ts") is not None,
      "MPAS: %d points, %d cells, the cells' values as point data"
      % (mpas.GetOutput().GetNumberOfPoints(), mpas.GetOutput().GetNumberOfCells()))
mpas_view = View(mpas, "ts")
mpas_view.mapper.SetScalarModeToUsePointFieldData()
mpas_view.mapper.InterpolateScalarsBeforeMappingOn()
steps = vtkLookupTable()
steps.SetNumberOfTableValues(12)
steps.SetHueRange(0.66, 0.0)
steps.SetTableRange(9.5, 21.5)
steps.Build()
mpas_view.mapper.SetLookupTable(steps)
mpas_view.mapper.SetScalarRange(9.5, 21.5)
mpas_view.table = steps
radius = 6371229.0
for c in (0, 4, 9):
    p = mpas_cells[c]
    lon, lat = math.degrees(math.atan2(p[1], p[0])), math.degrees(math.asin(p[2]))
    pixel = mpas_view.centre(lon, lat, distance=3.0 * radius)
    expected = colour(steps, mpas_values[c])
    check(near(pixel, expected, 2), "MPAS: cell %d (%.1f E %.1f N, value %g): %s, expected %s"
          % (c, lon, lat, mpas_values[c], pixel, expected))

# A file cut inside its header: the reader's error, no output, no crash. (A
# file cut inside its data is read by the NetCDF library as if the missing
# values were zeros, as ncdump shows them: the classic format has no size or
# checksum to tell; it is drawn, without a crash.)
for name, size in (("truncated-header", 100), ("truncated-data", 300)):
    truncated = os.path.join(temp, name + ".nc")
    with open(reader.GetFileName(), "rb") as f:
        head = f.read(size)
    with open(truncated, "wb") as f:
        f.write(head)
    errors = []
    bad = read(truncated, errors)
    output = bad.GetOutput()
    if size == 100:
        check(len(errors) > 0 and (output is None or output.GetNumberOfCells() == 0),
              "a file cut in its header: %d reader errors, no cells" % len(errors))
    else:
        View(bad, "sst").centre(45.0, 5.0)
        check(output is not None, "a file cut in its data: read and drawn, no crash")
sys.exit(1 if failures else 0)
