"""The Python-wrapped vtkTangentSpaceFilter gives the same arrays, bit for bit,
as the C++ pipeline (the TangentFrames example, which writes a .vtp), with the
same defaults, and its options work from Python; vtkSunEphemeris and
vtkPlanetAtmosphere answer from Python too.

Usage: TestTangentSpacePython.py TANGENTFRAMES TEMP_DIR
"""
import math
import os
import subprocess
import sys

from planetshading import vtkTangentSpaceFilter
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

program, temp = sys.argv[1:3]
os.makedirs(temp, exist_ok=True)
vtp = os.path.join(temp, "frames-cxx.vtp")
subprocess.run([program, vtp, "48", "24"], check=True, capture_output=True)
reader = vtkXMLPolyDataReader()
reader.SetFileName(vtp)
reader.Update()
cxx = reader.GetOutput().GetPointData()

sphere = vtkTexturedSphereSource()
sphere.SetThetaResolution(48)
sphere.SetPhiResolution(24)
frames = vtkTangentSpaceFilter()
frames.SetInputConnection(sphere.GetOutputPort())
frames.Update()
py = frames.GetOutput().GetPointData()

failures = 0
for name in ("Tangents", "Binormals", "Normals"):
    # the sphere source's normals are unnamed: compare the NORMALS attribute
    a, b = (py.GetNormals(), cxx.GetNormals()) if name == "Normals" else (py.GetArray(name), cxx.GetArray(name))
    same = a is not None and b is not None and bytes(memoryview(a)) == bytes(memoryview(b))
    print(("ok: " if same else "FAILED: ") + "%s identical in Python and C++ (%d tuples)"
          % (name, a.GetNumberOfTuples() if a else 0))
    failures += not same

frames.TangentsWithHandednessOn()
frames.ComputeBinormalsOff()
frames.SetWeightingToUniform()
frames.Update()
out = frames.GetOutput().GetPointData()
options = (out.GetArray("Tangents").GetNumberOfComponents() == 4
           and out.GetArray("Binormals") is None and frames.GetWeighting() == 0
           and frames.GetNumberOfPointsRepairedFromNeighbors() == 2)
print(("ok: " if options else "FAILED: ") + "options and counts from Python")
failures += not options

# The sun of a UTC instant, from Python: the 2024 June solstice (USNO).
from planetshading import vtkSunEphemeris  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkLight  # noqa: E402

clock = vtkSunEphemeris()
light = vtkLight()
parsed = clock.SetUTC("2024-06-20T20:51:00Z")
clock.ApplyToLight(light)
sun = (abs(clock.GetDeclination() - 23.436) < 0.05 and not light.GetPositional()
       and clock.GetUTCString() == "2024-06-20T20:51:00Z")
print(("ok: " if parsed and sun else "FAILED: ") + "vtkSunEphemeris from Python: declination %.4f"
      % clock.GetDeclination())
failures += not (parsed and sun)

# The atmosphere's model from Python: presets, and the shaders' algorithm
# within 3 % of the reference on a ray onto the disc (phase 60 degrees).
from planetshading import vtkPlanetAtmosphere  # noqa: E402

air = vtkPlanetAtmosphere()
earth_top = air.GetTopRadius()
air.SetMarsPreset()
mars_red = air.GetRayleighScattering()[0] > air.GetRayleighScattering()[2]
air.SetEarthPreset()
sun_dir = (math.sin(math.radians(60.0)), -0.5, 0.0)
ref_s, ref_t, alg_s, alg_t = [0.0] * 3, [0.0] * 3, [0.0] * 3, [0.0] * 3
air.Reference((0.3, -4.4, 0.2), (0.0, 1.0, 0.0), 1e30, sun_dir, 2000, 200, ref_s, ref_t)
air.Shader((0.3, -4.4, 0.2), (0.0, 1.0, 0.0), 1e30, sun_dir, air.GetViewSamples(), alg_s, alg_t)
close = all(abs(a - r) <= 0.03 * r for a, r in zip(alg_s, ref_s)) and min(ref_s) > 0.0
atmosphere = abs(earth_top - (1.0 + 100e3 / 6371e3)) < 1e-12 and mars_red and close
print(("ok: " if atmosphere else "FAILED: ") + "vtkPlanetAtmosphere from Python: S %s, reference %s"
      % (["%.4f" % v for v in alg_s], ["%.4f" % v for v in ref_s]))
failures += not atmosphere

# The composite mapper and the field-data counts from Python: one settings
# object, shared; the counts travel with the data.
from planetshading import vtkCompositePlanetMapper, vtkPlanetMapper  # noqa: E402

composite = vtkCompositePlanetMapper()
settings = vtkPlanetMapper()
settings.SetNightLightGain(2.5)
composite.SetPlanetMapper(settings)
frames.RepairCountsInFieldDataOn()
frames.Update()
counts = frames.GetOutput().GetFieldData().GetArray("TangentSpacePointsRepairedFromNeighbors")
shared = (composite.GetPlanetMapper().GetNightLightGain() == 2.5 and counts is not None
          and counts.GetValue(0) == frames.GetNumberOfPointsRepairedFromNeighbors())
composite.SetPlanetMapper(None)  # a fresh default, never null
shared = shared and composite.GetPlanetMapper().GetNightLightGain() == 1.0
print(("ok: " if shared else "FAILED: ") + "vtkCompositePlanetMapper settings and field-data counts")
failures += not shared
print("%d passed, %d failed" % (7 - failures, failures))
sys.exit(1 if failures else 0)
