#!/usr/bin/env python3
"""planet_viewer.py: the Python twin of PlanetViewer's pipeline.

    planet_viewer.py [0|1|2] [--offscreen] [--output FILE.png] [--size WxH]
                     [--camera LON,LAT[,DIST]] [--look-at LON,LAT] [--view-angle DEG]
                     [--sun LON,LAT] [--rotation DEG]
                     [--utc YYYY-MM-DDTHH:MM:SSZ] [--photometry MODEL]
                     [--cloud-shadows S] [--cloud-height KM]
                     [--atmosphere on|off] [--exposure E] [--scattering single|precomputed]
                     [--night-gain G] [--textures DIR] [--resolution N]
                     [--mesh uv|sphere|ico]
                     [--data FILE.nc --array NAME [--range LO,HI]
                      [--colormap cool-warm|rainbow|grey] [--opacity A]
                      [--data-layer below|above|multiply]]
                     [--graticule DEG [--labels]] [--coastlines c|l|i|h|f] [--borders]
                     [--lit-lines]
                     [--day FILE] [--night FILE] [--clouds FILE] [--cloud-mask FILE]
                     [--normal FILE] [--water FILE] [--tile-cache MIB] [--hide LAYER[,...]]

0 the Earth with all four layers, 1 the Moon normal-mapped, 2 Mars
normal-mapped (relief derived from its albedo); the Earth and Mars with their
atmospheres (sky shell and aerial perspective) unless --atmosphere off; with
--data, a field of a NetCDF (CF) file as the data layer on the model's own
grid, with a scalar bar. Run it with Debian's
/usr/bin/python3 and PYTHONPATH pointing at the built or installed
`planetshading` package, e.g.
    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/planet_viewer.py 1
"""
import argparse
import math
import os
import sys

from planetshading import (vtkHeightMapToNormalMap, vtkIcosphereSource, vtkPlanetAtmosphere,
                           vtkPlanetAtmosphereMapper, vtkPlanetGraticuleSource, vtkPlanetMapper,
                           vtkPlanetOverlayMapper, vtkPlanetShorelineReader, vtkPlanetTileSource, vtkSunEphemeris,
                           vtkTangentSpaceFilter)
from vtkmodules.vtkCommonCore import vtkCommand, vtkLookupTable, vtkPoints
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter, vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource, vtkTexturedSphereSource
from vtkmodules.vtkIONetCDF import vtkNetCDFCFReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import vtkActor2D, vtkColorTransferFunction, vtkMapper
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPointData, vtkPolyData
from vtkmodules.vtkRenderingLabel import vtkLabeledDataMapper
import subprocess
import tempfile
from vtkmodules.vtkImagingCore import (vtkImageAppendComponents, vtkImageExtractComponents,
                                       vtkImageResize)
from vtkmodules.vtkIOImage import vtkImageReader2Factory, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkRenderer,
                                         vtkTexture, vtkWindowToImageFilter)
import vtkmodules.vtkInteractionStyle  # noqa: F401  (trackball camera)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL implementation)

PHOTOMETRY = ("lambert", "lunar-lambert", "lommel-seeliger")
DATA_LAYERS = ("below", "above", "multiply")  # vtkPlanetMapper's order
# the options naming each layer's file, in vtkPlanetMapper's layer order
LAYER_OPTIONS = ("--day", "--night", "--clouds", "--cloud-mask", "--normal", "--water")
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_TEXTURES = os.path.join(HERE, "..", "Testing", "Data", "Textures")


def numbers(text, count, sep=","):
    try:
        values = [float(v) for v in text.split(sep)]
    except ValueError:
        raise argparse.ArgumentTypeError("expected numbers separated by '%s', got '%s'" % (sep, text))
    if len(values) not in count or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError("expected %s numbers, got '%s'" % (" or ".join(map(str, count)), text))
    return values


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("body", nargs="?", type=int, choices=(0, 1, 2), default=0)
    p.add_argument("--offscreen", action="store_true")
    p.add_argument("--output")
    p.add_argument("--size", type=lambda t: [int(v) for v in numbers(t, (2,), "x")], default=[800, 600])
    p.add_argument("--camera", type=lambda t: numbers(t, (2, 3)), default=[-25.0, 20.0])
    p.add_argument("--look-at", type=lambda t: numbers(t, (2,)),
                   help="look at the ground point LON,LAT instead of the centre")
    p.add_argument("--view-angle", type=float, default=30.0)
    p.add_argument("--sun", type=lambda t: numbers(t, (2,)))
    p.add_argument("--rotation", type=float, default=45.0 - 180.0 - 20.0)
    p.add_argument("--utc", help="the sun of a UTC instant, YYYY-MM-DDTHH:MM:SSZ")
    p.add_argument("--photometry", choices=PHOTOMETRY,
                   help="default: lambert for the Earth, lunar-lambert for the Moon and Mars")
    p.add_argument("--cloud-shadows", type=float, default=0.75, help="0 to 1, 0: off")
    p.add_argument("--cloud-height", type=float, default=7.0, help="kilometres")
    p.add_argument("--atmosphere", choices=("on", "off"),
                   help="default: on for the Earth and Mars (the Moon has none)")
    p.add_argument("--exposure", type=float, default=1.0, help="the atmosphere's exposure")
    p.add_argument("--scattering", choices=("single", "precomputed"), default="single",
                   help="the atmosphere's model: single scattering, or the precomputed tables "
                        "(all orders, ozone, the sky's light on the ground)")
    p.add_argument("--night-gain", type=float, default=3.0)
    p.add_argument("--textures", default=os.environ.get("PLANETSHADING_TEXTURES", DEFAULT_TEXTURES))
    p.add_argument("--resolution", type=int, default=256)
    p.add_argument("--mesh", choices=("uv", "sphere", "ico"), default="uv",
                   help="the uv sphere with frames, or vtkSphereSource / vtkIcosphereSource "
                        "drawn with spherical texture coordinates per fragment")
    p.add_argument("--data", help="a NetCDF (CF) file whose field is drawn as the data layer")
    p.add_argument("--array", help="the field's name in --data")
    p.add_argument("--range", type=lambda t: numbers(t, (2,)), help="LO,HI of the colour map")
    p.add_argument("--colormap", choices=("cool-warm", "rainbow", "grey"), default="cool-warm")
    p.add_argument("--opacity", type=float, default=1.0, help="the data layer's opacity, 0 to 1")
    p.add_argument("--data-layer", choices=DATA_LAYERS, default="below")
    p.add_argument("--graticule", type=float, default=0.0, help="degrees between graticule lines")
    p.add_argument("--labels", action="store_true", help="the graticule's labels")
    p.add_argument("--coastlines", choices=tuple("clihf"), help="GSHHG coastlines (GMT) at this resolution")
    p.add_argument("--borders", action="store_true", help="national borders (GMT)")
    p.add_argument("--lit-lines", action="store_true",
                   help="the lines lit by the sun as the ground (else unlit); with the atmosphere "
                        "they are seen through the air either way")
    for option, what in zip(LAYER_OPTIONS, ("day colour", "city lights", "cloud colour",
                                            "cloud density", "normal map", "water mask")):
        p.add_argument(option, metavar="FILE",
                       help="the %s from any global map GDAL reads, of any size, read as tiles" % what)
    p.add_argument("--tile-cache", type=int, default=256, help="each tiled layer's GPU cache in MiB")
    p.add_argument("--hide", default="", metavar="LAYER[,LAYER...]",
                   help="layers that start switched off: day, night, clouds, cloud-mask, normal, water")
    args = p.parse_args(argv)
    if args.offscreen and not args.output:
        p.error("--offscreen needs --output FILE.png")
    if args.output and not args.output.lower().endswith(".png"):
        p.error("--output must name a .png file")
    if not os.path.isdir(args.textures):
        p.error("--textures: '%s' is not a folder" % args.textures)
    if not 0.0 <= args.cloud_shadows <= 1.0:
        p.error("--cloud-shadows expects a strength from 0 to 1")
    if not 0.1 <= args.view_angle <= 120.0:
        p.error("--view-angle expects degrees from 0.1 to 120")
    if not 0.0 < args.exposure <= 1000.0:
        p.error("--exposure expects a factor above 0 and up to 1000")
    if not 0.0 <= args.cloud_height <= 1000.0:
        p.error("--cloud-height expects kilometres from 0 to 1000")
    if bool(args.data) != bool(args.array):
        p.error("--array needs --data FILE.nc" if args.array else "--data needs --array NAME")
    if args.data and not os.path.isfile(args.data):
        p.error("--data: no file '%s'" % args.data)
    if args.range and not args.range[0] < args.range[1]:
        p.error("--range expects LO,HI with LO < HI")
    if args.graticule and not 1.0 <= args.graticule <= 90.0:
        p.error("--graticule expects degrees between lines, from 1 to 90")
    if args.labels and not args.graticule:
        p.error("--labels needs --graticule DEG")
    if args.lit_lines and not (args.graticule or args.coastlines or args.borders):
        p.error("--lit-lines needs --graticule, --coastlines or --borders")
    args.hidden = set()
    for name in filter(None, args.hide.split(",")):
        if "--" + name not in LAYER_OPTIONS:
            p.error("--hide expects layers among day, night, clouds, cloud-mask, normal, water; got '%s'" % name)
        args.hidden.add(LAYER_OPTIONS.index("--" + name))
    if vtkPlanetMapper.CLOUDS in args.hidden:
        args.hidden.add(vtkPlanetMapper.CLOUD_MASK)  # a mask means nothing without clouds
    if not 4 <= args.tile_cache <= 4096:
        p.error("--tile-cache expects a whole number of MiB from 4 to 4096")
    if not 0.0 <= args.opacity <= 1.0:
        p.error("--opacity expects a value from 0 to 1")
    if args.utc:
        clock = vtkSunEphemeris()
        clock.AddObserver("ErrorEvent", lambda caller, event: None)  # said below
        if not clock.SetUTC(args.utc):
            p.error("--utc: cannot read the UTC instant '%s' (YYYY-MM-DDTHH:MM:SSZ)" % args.utc)
        args.clock = clock
    return args


def read_image(folder, name, what):
    path = os.path.join(folder, name)
    if not os.path.isfile(path):
        sys.exit("planet_viewer.py: missing texture %s (%s)" % (path, what))
    reader = vtkImageReader2Factory.CreateImageReader2(path)
    if reader is None:
        sys.exit("planet_viewer.py: cannot read texture %s: not a PNG or JPEG image (%s)" % (path, what))
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def with_alpha(rgb, grey):
    """An RGB image with a grey image (scaled to its size) as its alpha."""
    fit = vtkImageResize()
    fit.SetInputData(grey)
    fit.SetOutputDimensions(rgb.GetDimensions())
    first = vtkImageExtractComponents()
    first.SetInputConnection(fit.GetOutputPort())
    first.SetComponents(0)
    colour = vtkImageExtractComponents()
    colour.SetInputData(rgb)
    colour.SetComponents(0, 1, 2)
    rgba = vtkImageAppendComponents()
    rgba.AddInputConnection(colour.GetOutputPort())
    rgba.AddInputConnection(first.GetOutputPort())
    rgba.Update()
    return rgba.GetOutput()


def texture(image):
    t = vtkTexture()
    t.SetInputData(image)
    return t


def colour_map(name, lo, hi):
    """Moreland's cool-warm diverging map, VTK's rainbow, or grey, over [lo, hi]."""
    if name == "cool-warm":
        ctf = vtkColorTransferFunction()
        ctf.SetColorSpaceToDiverging()
        ctf.AddRGBPoint(lo, 0.230, 0.299, 0.754)
        ctf.AddRGBPoint(hi, 0.706, 0.016, 0.150)
        return ctf
    table = vtkLookupTable()
    table.SetNumberOfTableValues(256)
    if name == "grey":
        table.SetHueRange(0.0, 0.0)
        table.SetSaturationRange(0.0, 0.0)
        table.SetValueRange(0.0, 1.0)
    else:
        table.SetHueRange(0.667, 0.0)
    table.Build()
    table.SetRange(lo, hi)
    return table


def read_field(args):
    """The field of --data as the planet's mesh: the reader's sphere turned to
    the viewer's frame (180 W along +x) and scaled to radius 1; with its colours."""
    reader = vtkNetCDFCFReader()
    errors = []
    reader.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    reader.SetFileName(args.data)
    reader.SphericalCoordinatesOn()
    reader.SetReplaceFillValueWithNan(True)
    reader.UpdateInformation()
    for i in range(reader.GetNumberOfVariableArrays()):
        reader.SetVariableArrayStatus(reader.GetVariableArrayName(i), 1)
    reader.Update()
    grid = reader.GetOutputDataObject(0)
    if errors or grid is None or grid.GetNumberOfCells() == 0:
        sys.exit("planet_viewer.py: cannot read the NetCDF file %s" % args.data)
    values, cells = grid.GetCellData().GetArray(args.array), True
    if values is None:
        values, cells = grid.GetPointData().GetArray(args.array), False
    if values is None:
        names = [grid.GetCellData().GetArrayName(i) for i in range(grid.GetCellData().GetNumberOfArrays())]
        names += [grid.GetPointData().GetArrayName(i) for i in range(grid.GetPointData().GetNumberOfArrays())]
        sys.exit("planet_viewer.py: --array: no array '%s' in %s (it has: %s)"
                 % (args.array, args.data, ", ".join(names) or "none"))
    lo, hi = args.range if args.range else values.GetRange()
    hi = hi if lo < hi else lo + 1.0
    surface = vtkGeometryFilter()
    surface.SetInputConnection(reader.GetOutputPort())
    surface.Update()
    bounds = surface.GetOutput().GetBounds()
    radius = 0.5 * (bounds[1] - bounds[0])
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(surface.GetOutputPort())
    normals.SplittingOff()
    turn = vtkTransform()
    turn.RotateZ(180.0)
    turn.Scale(1.0 / radius, 1.0 / radius, 1.0 / radius)
    frame = vtkTransformFilter()
    frame.SetTransform(turn)
    frame.SetInputConnection(normals.GetOutputPort())
    frame.Update()
    print("data: %s (%s, %d values, %g to %g)"
          % (args.array, "cells" if cells else "points", values.GetNumberOfTuples(), lo, hi))
    return frame, cells, (lo, hi), colour_map(args.colormap, lo, hi), reader


def graticule_labels(graticule, rotation, renderer):
    """The graticule's labels as PlanetViewer draws them: turned with the
    planet, only those on the camera's side of it (p . (c - p) > 0, chosen
    again before each render)."""
    turn = vtkTransform()
    turn.RotateZ(rotation)
    turned = vtkTransformPolyDataFilter()
    turned.SetInputConnection(graticule.GetOutputPort(1))
    turned.SetTransform(turn)
    front = vtkPolyData()

    def select(renderer, _event):
        turned.Update()
        every = turned.GetOutput()
        c = renderer.GetActiveCamera().GetPosition()
        points, vertices, data = vtkPoints(), vtkCellArray(), vtkPointData()
        data.CopyAllocate(every.GetPointData())
        for i in range(every.GetNumberOfPoints()):
            p = every.GetPoint(i)
            if sum(a * (b - a) for a, b in zip(p, c)) > 0.0:
                kept = points.InsertNextPoint(p)
                vertices.InsertNextCell(1, [kept])
                data.CopyData(every.GetPointData(), i, kept)
        front.SetPoints(points)
        front.SetVerts(vertices)
        front.GetPointData().ShallowCopy(data)

    renderer.AddObserver(vtkCommand.StartEvent, select)
    mapper = vtkLabeledDataMapper()
    mapper.SetInputData(front)
    mapper.SetLabelModeToLabelFieldData()
    mapper.SetFieldDataName("Label")
    text = mapper.GetLabelTextProperty()
    text.SetFontSize(13)
    text.SetColor(0.85, 0.85, 0.85)
    text.SetJustificationToCentered()
    text.SetVerticalJustificationToBottom()
    text.ShadowOn()
    labels = vtkActor2D()
    labels.SetMapper(mapper)
    labels.PickableOff()
    return labels, (turned, front, select)


def overlays(args, renderer, air):
    """PlanetViewer's overlays (Viewer/ViewerOverlays): the graticule (and its
    labels) and GMT's coastlines and borders, lines just above the surface
    pulled towards the camera in depth (vtkPlanetOverlayMapper's default),
    unlit or lit (--lit-lines), seen through `air` when there is one; added to
    `renderer`."""
    sources = []
    labels = None
    if args.graticule:
        graticule = vtkPlanetGraticuleSource()
        graticule.SetSpacing(args.graticule)
        graticule.SetStep(0.5)
        sources.append((graticule, (0.75, 0.75, 0.75), 1.0))
        if args.labels:
            labels = graticule_labels(graticule, args.rotation, renderer)
    for res, flag, colour, wanted in ((args.coastlines, "-W", (1.0, 0.85, 0.35), args.coastlines),
                                      (args.coastlines or "l", "-N1", (0.95, 0.95, 0.95), args.borders)):
        if not wanted:
            continue
        folder = tempfile.mkdtemp()  # GMT writes gmt.history where it runs
        path = os.path.join(folder, "lines.txt")
        with open(path, "w") as out:
            done = subprocess.run(["gmt", "coast", "-R-180/180/-90/90", "-D" + res, flag, "-M"],
                                  stdout=out, stderr=subprocess.PIPE, cwd=folder, text=True)
        if done.returncode != 0:
            sys.exit("planet_viewer.py: cannot make the lines with GMT (gmt coast -D%s %s; install "
                     "Debian's gmt and gmt-gshhg-*): %s" % (res, flag, done.stderr.strip()))
        reader = vtkPlanetShorelineReader()
        reader.SetFileName(path)
        reader.Update()
        sources.append((reader, colour, 1.5))
    actors = []
    for source, colour, width in sources:
        mapper = vtkPlanetOverlayMapper()
        mapper.SetInputConnection(source.GetOutputPort())
        mapper.ScalarVisibilityOff()
        mapper.SetLit(args.lit_lines)
        mapper.SetNightLevel(0.2)  # as PlanetViewer's: lit lines stay in sight at night
        mapper.SetAtmosphere(air)
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*colour)
        actor.GetProperty().SetLineWidth(width)
        actor.GetProperty().LightingOff()
        actor.SetOrientation(0, 0, args.rotation)
        actors.append((actor, source))
        renderer.AddActor(actor)
    if actors:
        vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()
    if labels:
        renderer.AddActor2D(labels[0])
        actors.append(labels)
    return actors


def geo_direction(lon, lat, rotation):
    lon, lat = math.radians(lon + 180.0 + rotation), math.radians(lat)
    return (math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat))


def build(args):
    sphere = vtkTexturedSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(2 * args.resolution)
    sphere.SetPhiResolution(args.resolution)
    frames = vtkTangentSpaceFilter()  # tangents, binormals and normals
    frames.SetInputConnection(sphere.GetOutputPort())
    mapper = vtkPlanetMapper()
    mapper.SetInputConnection(frames.GetOutputPort())
    if args.mesh != "uv":  # no texture coordinates: spherical ones per fragment
        if args.mesh == "sphere":
            sphere = vtkSphereSource()
            sphere.SetRadius(1.0)
            sphere.SetThetaResolution(2 * args.resolution)
            sphere.SetPhiResolution(args.resolution)
        else:  # about as many triangles as the uv sphere
            sphere = vtkIcosphereSource()
            levels = round(math.log(4.0 * args.resolution ** 2 / 20.0) / math.log(4.0))
            sphere.SetSubdivisions(max(1, min(8, levels)))
        mapper.SetInputConnection(sphere.GetOutputPort())
        mapper.SetSphericalTextureCoordinates(True)
    field = None
    if args.data:  # the model's grid is the planet's mesh, without uv
        field = read_field(args)
        frame, cells, value_range, colours, _ = field
        mapper.SetInputConnection(frame.GetOutputPort())
        mapper.SetSphericalTextureCoordinates(True)
        mapper.SetLookupTable(colours)
        mapper.UseLookupTableScalarRangeOff()
        mapper.SetScalarRange(*value_range)
        if cells:
            mapper.SetScalarModeToUseCellFieldData()
        else:
            mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(args.array)
        mapper.SetDataOpacity(args.opacity)
        mapper.SetDataLayerMode(DATA_LAYERS.index(args.data_layer))
    else:
        mapper.ScalarVisibilityOff()  # the meshes' own arrays are no data layer
    mapper.SetNightLightGain(args.night_gain)
    # the Moon and Mars are not Lambertian: their full disc is bright to the limb
    model = args.photometry or ("lambert" if args.body == 0 else "lunar-lambert")
    mapper.SetPhotometry(PHOTOMETRY.index(model))
    planet = vtkActor()
    planet.SetMapper(mapper)
    planet.SetOrientation(0, 0, args.rotation)
    prop = planet.GetProperty()
    prop.SetColor(1, 1, 1)  # the seed's white material
    prop.SetAmbient(0.0)
    prop.SetDiffuse(1.0)
    prop.SetSpecular(0.0)  # the Earth's specular is the ocean glint, on water only
    prop.SetSpecularPower(30)
    d = args.textures
    layers = {}
    if args.body == 0:
        clouds = texture(read_image(d, "earth_clouds.jpg", "Earth cloud colour and density"))
        # the water mask for the ocean glint rides in the day texture's alpha
        day = with_alpha(read_image(d, "earth_day.jpg", "Earth day colour"),
                         read_image(d, "earth_water.png", "Earth water mask, from GSHHG"))
        mapper.SetGlintFromDayAlpha(True)
        mapper.SetCloudShadowStrength(args.cloud_shadows)
        mapper.SetCloudHeight(args.cloud_height)
        mapper.SetPlanetRadius(6371.0)
        layers = {vtkPlanetMapper.DAY: texture(day),
                  vtkPlanetMapper.NIGHT: texture(read_image(d, "earth_night.jpg", "Earth city lights")),
                  vtkPlanetMapper.CLOUDS: clouds, vtkPlanetMapper.CLOUD_MASK: clouds}
    elif args.body == 1:
        layers = {vtkPlanetMapper.DAY: texture(read_image(d, "moon_color.jpg", "Moon colour")),
                  vtkPlanetMapper.NORMAL_MAP: texture(read_image(d, "moon_normal.png", "Moon normal map"))}
        mapper.SetNormalMapGreenUp(False)  # Stellarium's map: green points down the image
    else:
        colour = read_image(d, "mars_color.jpg", "Mars colour")
        relief = vtkHeightMapToNormalMap()  # albedo as a height proxy: no Mars normal map is packaged
        relief.SetInputData(colour)
        relief.SetHeightScale(0.004)
        relief.Update()
        layers = {vtkPlanetMapper.DAY: texture(colour), vtkPlanetMapper.NORMAL_MAP: texture(relief.GetOutput())}
    tiles = tiled_layers(args)
    if args.body == 0 and vtkPlanetMapper.DAY in tiles:
        # the bundled day image carried the water mask in its alpha: a tiled
        # day colour takes the mask as a layer of its own (unless --water gave one)
        water = vtkImageExtractComponents()
        water.SetInputData(day)
        water.SetComponents(3)
        water.Update()
        layers[vtkPlanetMapper.SPECULAR_MASK] = texture(water.GetOutput())
        mapper.SetGlintFromDayAlpha(False)
    for layer, t in layers.items():
        if layer not in args.hidden:
            vtkPlanetMapper.SetLayerTexture(prop, layer, t)
    mapper.SetTileCacheSize(args.tile_cache)
    for layer, source in tiles.items():
        if layer not in args.hidden:
            mapper.SetLayerTiles(layer, source)

    sun = vtkLight()
    sun.SetLightTypeToSceneLight()
    sun.SetPositional(True)
    sun.SetConeAngle(180)
    if args.sun:
        x, y, z = geo_direction(args.sun[0], args.sun[1], args.rotation)
        distance = 15.0 * math.sqrt(3.0)  # as far as the seed's sun, as PlanetViewer
        sun.SetPosition(distance * x, distance * y, distance * z)
    else:
        sun.SetPosition(15, 15, 15)  # the seed's sun
    sun.SetFocalPoint(0, 0, 0)
    if args.utc:
        args.clock.ApplyToLight(sun, planet)  # directional, from the subsolar point
    renderer = vtkRenderer()
    renderer.AddActor(planet)
    air = None
    if args.body != 1 and args.atmosphere != "off":  # the Moon has no air
        air = vtkPlanetAtmosphere()
        if args.body == 2:
            air.SetMarsPreset()
        air.SetExposure(args.exposure)
        air.SetScatteringModel(vtkPlanetAtmosphere.PRECOMPUTED if args.scattering == "precomputed"
                               else vtkPlanetAtmosphere.SINGLE_SCATTERING)
        mapper.SetAtmosphere(air)  # the aerial perspective over the surface
        sky_mapper = vtkPlanetAtmosphereMapper()  # the glow around the limb
        sky_mapper.SetAtmosphere(air)
        sky = vtkActor()
        sky.SetMapper(sky_mapper)
        renderer.AddActor(sky)
    renderer.AddLight(sun)
    renderer.SetBackground(0, 0, 0)
    lines = overlays(args, renderer, air)
    if field:
        bar = vtkScalarBarActor()  # as PlanetViewer's
        bar.SetLookupTable(field[3])
        bar.SetTitle(args.array)
        bar.SetNumberOfLabels(5)
        bar.SetMaximumWidthInPixels(90)
        bar.SetPosition(0.88, 0.1)
        bar.SetWidth(0.1)
        bar.SetHeight(0.8)
        bar.GetTitleTextProperty().SetFontSize(14)
        bar.GetLabelTextProperty().SetFontSize(12)
        renderer.AddViewProp(bar)
    distance = args.camera[2] if len(args.camera) == 3 else 4.4
    x, y, z = geo_direction(args.camera[0], args.camera[1], args.rotation)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*(geo_direction(args.look_at[0], args.look_at[1], args.rotation)
                           if args.look_at else (0, 0, 0)))
    camera.SetPosition(distance * x, distance * y, distance * z)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(args.view_angle)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetSize(*args.size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    return window, mapper, (frames, sphere, layers, air, field, lines, tiles)


def tiled_layers(args):
    """The layers given as files (--day FILE, ...), opened, by layer."""
    tiles = {}
    for layer, option in enumerate(LAYER_OPTIONS):
        path = getattr(args, option[2:].replace("-", "_"))
        if path:
            source = vtkPlanetTileSource()
            source.SetFileName(path)
            if not source.Initialize():
                sys.exit("planet_viewer.py: %s: %s" % (option, source.GetInitializeError()))
            tiles[layer] = source
    return tiles


def render_complete(window, mapper):
    """Renders until every tile the view asks for is shown (batch images)."""
    window.Render()
    renders = 1
    while not mapper.GetTilesComplete() and renders < 1000:
        mapper.WaitForTiles()
        window.Render()
        renders += 1


def write_png(window, mapper, path):
    render_complete(window, mapper)
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    partial = path + ".partial"  # never a half-written image under the real name
    writer.SetFileName(partial)
    writer.Write()
    os.replace(partial, path)
    print("wrote %s (%dx%d)" % (path, *window.GetSize()))


def main(argv):
    args = parse(argv)
    window, mapper, keep = build(args)
    if args.offscreen:
        window.SetOffScreenRendering(1)
        write_png(window, mapper, args.output)
        print("layers:", mapper.GetLayerKey())
        return 0
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    window.Render()
    if args.output:
        write_png(window, mapper, args.output)
    if keep[-1]:
        # tiled layers sharpen as their tiles arrive: render again while the view waits for some
        def sharpen(obj, event):
            if not mapper.GetTilesComplete():
                window.Render()
        interactor.Initialize()
        interactor.AddObserver(vtkCommand.TimerEvent, sharpen)
        interactor.CreateRepeatingTimer(50)
    interactor.Start()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
