"""The plugin's test run inside ParaView's GUI (`paraview --script=THIS --exit`,
which passes no arguments: they come from the environment,
PLANETSHADING_PLUGIN, PLANETSHADING_IMAGE, PLANETSHADING_TABLE, and
PLANETSHADING_TESTING_DIR, this folder: the GUI runs the script without __file__). The image is
written only when "Planet" is among the GUI's representation types and the
plugin's sources (Planet Graticule: 12 meridians and 5 parallels at 30
degrees, 16 labels on its second output; Planet Coastlines) are there, so a GUI without them fails the check
that reads the image."""
import os
import sys

sys.path.insert(0, os.environ["PLANETSHADING_TESTING_DIR"])
import planet_paraview_run as run  # noqa: E402

image = os.environ["PLANETSHADING_IMAGE"]
display = run.run(os.environ["PLANETSHADING_PLUGIN"], image + ".tmp.png",
                  os.environ["PLANETSHADING_TABLE"])
types = display.GetProperty("Representation").Available
print("GUI representation types:", types)
# The plugin's sources, as the GUI's Sources menu has them.
from paraview import simple  # noqa: E402
graticule = simple.PlanetGraticule(Spacing=30)
graticule.UpdatePipeline()
lines = graticule.GetDataInformation().GetNumberOfCells()
labels = graticule.GetDataInformation(1).GetNumberOfPoints()  # the Labels output
print("GUI: Planet Graticule with", lines, "lines and", labels, "labels; Planet Coastlines:",
      hasattr(simple, "PlanetCoastlines"))
if "Planet" in types and lines == 17 and labels == 16 and hasattr(simple, "PlanetCoastlines"):
    os.replace(image + ".tmp.png", image)
