"""The Earth in ParaView with the PlanetShading plugin (pvpython or pvbatch).

    pvbatch Examples/paraview_planet.py --plugin build-paraview/plugin/lib/paraview-5.11/plugins/PlanetShadingPlugin/PlanetShadingPlugin.so
    mpiexec -np 4 pvbatch Examples/paraview_planet.py --plugin ... --output earth.png
    pvbatch Examples/paraview_planet.py --plugin ... --utc 2026-12-14T12:00:00Z --atmosphere

A sphere (split across the MPI ranks, each rank makes its piece), texture
coordinates by longitude and latitude, one level of ghost cells, the plugin's
Tangent Space filter, and the Planet representation with the bundled Earth
layers (day, night lights, clouds, water glint, cloud shadows), lit by one
sun (with --utc, where the sun stood at that instant, from the plugin's
SunEphemeris proxy). With --server HOST:PORT the pipeline runs on a pvserver (start it with
`mpiexec -np N pvserver --server-port=PORT`); the plugin is loaded on both
sides.
"""
import argparse
import os

from paraview import simple  # the plugin's proxies appear in it once loaded

HERE = os.path.dirname(os.path.abspath(__file__))
TEXTURES = os.path.join(HERE, "..", "Testing", "Data", "Textures")


def load_plugin(path, remote):
    """Loads the plugin on the client, and on the server when connected to one."""
    simple.LoadPlugin(path, remote=False)
    if remote:
        simple.LoadPlugin(path, remote=True)


def build_earth(textures=TEXTURES, resolution=128, ghost_cells=True):
    """The pipeline up to the frames: returns (sphere, frames)."""
    sphere = simple.Sphere(ThetaResolution=2 * resolution, PhiResolution=resolution, Radius=1.0)
    # Equirectangular texture coordinates, as the bundled maps want them:
    # u = longitude / 360 from +x towards +y, v = 0.5 + latitude / 180 (Texture
    # Map to Sphere puts v = 0 at the north pole). The filter cuts the seam.
    uv = simple.Calculator(Input=sphere, ResultArrayName="uv", ResultTCoords=1, ResultArrayType="Float",
                           Function="iHat*atan2(coordsY,coordsX)/6.283185307179586"
                                    "+jHat*(0.5+asin(coordsZ/mag(coords))/3.141592653589793)")
    upstream = simple.GhostCellsGenerator(Input=uv) if ghost_cells else uv
    frames = simple.TangentSpace(Input=upstream)
    return sphere, frames


def show_planet(frames, view, textures=TEXTURES):
    """The Planet representation with the bundled Earth layers."""
    display = simple.Show(frames, view)
    display.Representation = "Planet"
    display.SelectTCoordArray = "uv"  # ParaView picks the texture coordinates by name
    layer = lambda name: simple.CreateTexture(os.path.join(textures, name))
    display.PlanetDayTexture = layer("earth_day.jpg")
    display.PlanetNightTexture = layer("earth_night.jpg")
    display.PlanetCloudTexture = layer("earth_clouds.jpg")
    display.PlanetWaterMaskTexture = layer("earth_water.png")
    display.CloudShadowStrength = 0.6
    display.Specular = 0.0
    display.Ambient = 0.0
    display.Diffuse = 1.0
    return display


def set_sun_and_camera(view, width=800, height=600):
    """One sun (a scene light) over the central Pacific, the camera over the
    western Pacific (u = 0, 180 degrees west, lies along +x): the terminator
    crosses East Asia, with its city lights beyond it."""
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.Background = [0, 0, 0]
    try:  # ParaView 5.11 puts a palette's background in front of Background
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.UseLight = 0  # no light kit
    sun = simple.AddLight(view=view)
    sun.Coords = "Scene"
    sun.Type = "Directional"  # the sun is far
    sun.Position = [19.7, 3.5, 2.0]
    sun.FocalPoint = [0.0, 0.0, 0.0]
    sun.Intensity = 1.0
    view.CameraPosition = [3.17, -2.66, 1.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    return sun


def sun_ephemeris(utc):
    """The plugin's SunEphemeris proxy at a UTC instant (YYYY-MM-DDTHH:MM:SSZ),
    its information properties up to date."""
    from paraview import servermanager
    pxm = servermanager.ProxyManager()
    ephemeris = servermanager._getPyProxy(pxm.SMProxyManager.NewProxy("misc", "SunEphemeris"))
    ephemeris.UTC = utc
    ephemeris.UpdateVTKObjects()
    ephemeris.UpdatePropertyInformation()
    return ephemeris


def set_sun_from_utc(sun, utc, distance=20.0):
    """Puts the directional light `sun` where the sun stood at `utc`, for the
    planet at the origin, unturned (u = 0 at 180 degrees west, as the bundled
    maps); returns the subsolar (latitude, longitude)."""
    ephemeris = sun_ephemeris(utc)
    direction = ephemeris.GetProperty("SunDirection")
    sun.Position = [distance * direction[i] for i in range(3)]
    sun.FocalPoint = [0.0, 0.0, 0.0]
    return ephemeris.GetProperty("SubsolarLatitude")[0], ephemeris.GetProperty("SubsolarLongitude")[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="PlanetShadingPlugin.so")
    parser.add_argument("--output", default="paraview-earth.png", help="PNG to write")
    parser.add_argument("--server", help="HOST:PORT of a running pvserver")
    parser.add_argument("--textures", default=TEXTURES, help="folder of the Earth layers")
    parser.add_argument("--no-ghost-cells", action="store_true", help="skip the ghost cells")
    parser.add_argument("--utc", help="light the Earth as at this UTC instant, YYYY-MM-DDTHH:MM:SSZ")
    parser.add_argument("--atmosphere", action="store_true",
                        help="the Earth's air: aerial perspective, and the glow around the limb "
                             "when one process renders")
    args = parser.parse_args()
    if args.server:
        host, port = args.server.rsplit(":", 1)
        simple.Connect(host, int(port))
    load_plugin(args.plugin, remote=bool(args.server))
    _, frames = build_earth(args.textures, ghost_cells=not args.no_ghost_cells)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = show_planet(frames, view, args.textures)
    if args.atmosphere:
        display.PlanetAtmosphere = 1  # the Earth's
        display.AtmosphereModelRadius = 1.0  # the sphere's radius
    sun = set_sun_and_camera(view)
    if args.utc:
        lat, lon = set_sun_from_utc(sun, args.utc)
        print("sun overhead at %.2f N %.2f E (%s)" % (lat, lon, args.utc))
    simple.Render(view)
    simple.SaveScreenshot(args.output, view, ImageResolution=[800, 600])
    print("wrote", args.output)


if __name__ == "__main__":
    main()
