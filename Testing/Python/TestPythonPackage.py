"""The Python package `planetshading`: every class of the four modules under
the package's name, and the filters and astronomy usable without loading a
rendering module (nor OpenGL).

Usage: TestPythonPackage.py   (PYTHONPATH at the build's package folder)
"""
import sys


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def rendering_loaded():
    modules = [m for m in sys.modules if "Rendering" in m and "RenderingCore" not in m]
    with open("/proc/self/maps") as maps:
        libraries = sorted({line.split()[-1] for line in maps
                            if "libGL" in line or "OpenGL" in line})
    return modules + libraries


import planetshading  # noqa: E402

EXPECTED = {
    "PlanetShadingFilters": ["vtkHeightMapToNormalMap", "vtkIcosphereSource", "vtkPlanetFieldToImage",
                             "vtkPlanetGraticuleSource", "vtkPlanetShorelineReader", "vtkPlanetSphereSource",
                             "vtkPlanetTileProvider", "vtkTangentSpaceFilter"],
    "PlanetShadingIO": ["vtkPlanetTileSource"],
    "PlanetShadingAstronomy": ["vtkPlanetAtmosphere", "vtkSunEphemeris"],
    "PlanetShadingRendering": ["vtkCompositePlanetMapper", "vtkPlanetAtmosphereMapper",
                               "vtkPlanetMapper", "vtkPlanetOverlayMapper", "vtkPlanetShaderComposer"],
}
ABSTRACT = {"vtkPlanetTileProvider"}
every = sorted(c for classes in EXPECTED.values() for c in classes)
if planetshading.__all__ != every:
    fail("the package lists %s, expected %s" % (planetshading.__all__, every))

# The filters and the astronomy alone.
from planetshading import vtkTangentSpaceFilter, vtkIcosphereSource  # noqa: E402
from planetshading import vtkSunEphemeris, vtkPlanetTileSource  # noqa: E402
tiles = vtkPlanetTileSource()
tiles.GlobalWarningDisplayOff()
tiles.SetFileName("/nonexistent/map.tif")
if tiles.Initialize() or "/nonexistent/map.tif" not in tiles.GetInitializeError():
    fail("a missing map: %r" % tiles.GetInitializeError())
ico = vtkIcosphereSource()
frames = vtkTangentSpaceFilter()
frames.GlobalWarningDisplayOff()
frames.SetInputConnection(ico.GetOutputPort())
frames.Update()
sun = vtkSunEphemeris()
if not sun.SetUTC("2024-06-20T20:51:00Z") or abs(sun.GetSubsolarLatitude() - 23.44) > 0.1:
    fail("subsolar latitude %g" % sun.GetSubsolarLatitude())
if rendering_loaded():
    fail("the filters, astronomy and IO loaded %s" % rendering_loaded())

# Then every class, each from the module that holds it, by the same name.
for module, classes in EXPECTED.items():
    for name in classes:
        cls = getattr(planetshading, name)
        if cls.__module__ != "planetshading." + module or cls.__name__ != name:
            fail("%s is %s.%s" % (name, cls.__module__, cls.__name__))
        if name in ABSTRACT:
            continue
        cls()
if "planetshading.PlanetShadingRendering" not in sys.modules:
    fail("the rendering module was not imported on demand")
try:
    planetshading.vtkNoSuchClass
    fail("an unknown name did not raise AttributeError")
except AttributeError:
    pass
print("python package: %d classes, filters, astronomy and IO without rendering" % len(every))
