"""The plugin's test run inside ParaView's GUI (`paraview --script=THIS --exit`,
which passes no arguments: they come from the environment,
PLANETSHADING_PLUGIN, PLANETSHADING_IMAGE, PLANETSHADING_TABLE, and
PLANETSHADING_TESTING_DIR, this folder: the GUI runs the script without __file__). The image is
written only when "Planet" is among the GUI's representation types, so a GUI
without it fails the check that reads the image."""
import os
import sys

sys.path.insert(0, os.environ["PLANETSHADING_TESTING_DIR"])
import planet_paraview_run as run  # noqa: E402

image = os.environ["PLANETSHADING_IMAGE"]
display = run.run(os.environ["PLANETSHADING_PLUGIN"], image + ".tmp.png",
                  os.environ["PLANETSHADING_TABLE"])
types = display.GetProperty("Representation").Available
print("GUI representation types:", types)
if "Planet" in types:
    os.replace(image + ".tmp.png", image)
