"""The Moon, day colour and normal map, through the Planet representation:
pvbatch, or a pvpython client of a pvserver with ParaView rendering on the
client (the default for data under the remote-render threshold, where the
geometry is delivered to the client) or on the server. Writes the image and
fails when the geometry the mapper draws there lacks its tangent frames
(ParaView delivers data with VTK's legacy writer, which drops the TANGENTS
attribute's array: vtkPlanetRepresentation sends it as a plain array).

    pvbatch|pvpython planet_paraview_moon.py --plugin P --image out.png [--server H:P --threshold MB]

The GUI connected to a pvserver runs it through planet_paraview_moon_gui.py
(--connected: the client is already connected to the server).
"""
import argparse
import os
import sys

HERE = os.environ.get("PLANETSHADING_TESTING_DIR") or os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples"))
import paraview_planet as planet  # noqa: E402
from paraview import simple  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--image", required=True)
parser.add_argument("--server")
parser.add_argument("--connected", action="store_true", help="already connected to a pvserver (the GUI)")
parser.add_argument("--threshold", type=float, default=20.0,
                    help="RemoteRenderThreshold in MB: above the data's size renders on the client")
args = parser.parse_args()
if args.server:
    host, port = args.server.rsplit(":", 1)
    simple.Connect(host, int(port))
remote = bool(args.server) or args.connected
planet.load_plugin(args.plugin, remote=remote)
_, frames = planet.build_earth(resolution=64)
view = simple.GetActiveViewOrCreate("RenderView")
view.RemoteRenderThreshold = args.threshold
display = simple.Show(frames, view)
display.Representation = "Planet"
display.SelectTCoordArray = "uv"
layer = lambda name: simple.CreateTexture(os.path.join(planet.TEXTURES, name))
display.PlanetDayTexture = layer("moon_color.jpg")
display.PlanetNormalMapTexture = layer("moon_normal.png")
display.NormalMapGreenUp = 0  # Stellarium's map: green down the image
display.Specular = 0.0
planet.set_sun_and_camera(view, 300, 200)
simple.Render(view)
simple.SaveScreenshot(args.image, view, ImageResolution=[300, 200])
# What the mapper draws where the image is made: every block must carry the
# frames (the delivered geometry on a client).
drawn = display.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper().GetInputDataObject(0, 0)
blocks, with_frames = 0, 0
iterator = drawn.NewIterator()
iterator.InitTraversal()
while not iterator.IsDoneWithTraversal():
    block = iterator.GetCurrentDataObject()
    if block.GetNumberOfPoints() > 0:
        blocks += 1
        with_frames += block.GetPointData().GetArray("Tangents") is not None
    iterator.GoToNextItem()
print("moon:", args.image, "blocks drawn here:", blocks, "with tangent frames:", with_frames)
server_renders = remote and args.threshold == 0  # the client draws nothing then
if (blocks == 0 and not server_renders) or with_frames != blocks:
    print("FAILED: the geometry drawn here lacks its tangent frames (%d of %d blocks have them)"
          % (with_frames, blocks))
    sys.exit(1)
