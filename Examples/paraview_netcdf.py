"""A model field of a NetCDF (CF) file on the planet in ParaView: read by
ParaView's NetCDF reader (VTK's vtkNetCDFCFReader) on its sphere, drawn with
the Planet representation (the Earth's layers by spherical texture
coordinates, no uv needed) and coloured by the field, which becomes the data
layer: lit by the sun, NaN (fill values) showing the map, a scalar bar.

    pvbatch paraview_netcdf.py --plugin PlanetShadingPlugin.so --data FILE.nc --array NAME
        [--range LO,HI] [--above-clouds] [--opacity A] [--output field.png]

`scripts/make-sample-field.sh FILE.nc` makes a sample field (array "sst").
With `mpiexec -np N pvbatch`, each rank reads and draws its part of the grid.
"""
import argparse
import os

from paraview import simple

import paraview_planet as planet


def open_field(path):
    """ParaView's NetCDF reader on the sphere, fill values as NaN."""
    reader = simple.NetCDFReader(FileName=[path])
    reader.SphericalCoordinates = 1
    reader.ReplaceFillValueWithNan = 1
    return reader


def show_field(reader, array, view, value_range=None, above_clouds=False, opacity=1.0,
               textures=planet.TEXTURES):
    """The Planet representation of the grid, coloured by `array` (cell data)."""
    display = simple.Show(reader, view)
    display.Representation = "Planet"
    layer = lambda name: simple.CreateTexture(os.path.join(textures, name))
    display.PlanetDayTexture = layer("earth_day.jpg")
    display.PlanetNightTexture = layer("earth_night.jpg")
    display.PlanetCloudTexture = layer("earth_clouds.jpg")
    display.SphericalTextureCoordinates = 1  # the model grid has no texture coordinates
    display.SphericalLongitudeAtX = 0.0      # the reader's sphere: longitude 0 along +x
    display.Specular = 0.0
    display.Ambient = 0.0
    display.Diffuse = 1.0
    simple.ColorBy(display, ("CELLS", array))
    lut = simple.GetColorTransferFunction(array)
    lut.ApplyPreset("Cool to Warm", True)
    if value_range:
        lut.RescaleTransferFunction(*value_range)
    else:
        display.RescaleTransferFunctionToDataRange(False, True)
    display.DataLayer = 1 if above_clouds else 0
    display.DataOpacity = opacity
    display.SetScalarBarVisibility(view, True)
    return display, lut


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="PlanetShadingPlugin.so")
    parser.add_argument("--data", required=True, help="a NetCDF (CF) file on a lat-lon grid")
    parser.add_argument("--array", required=True, help="the field to draw")
    parser.add_argument("--range", help="LO,HI of the colour map (default: the data's)")
    parser.add_argument("--above-clouds", action="store_true", help="the field over the clouds")
    parser.add_argument("--opacity", type=float, default=1.0)
    parser.add_argument("--output", default="paraview-field.png", help="PNG to write")
    args = parser.parse_args()
    planet.load_plugin(args.plugin, remote=False)
    view = simple.GetActiveViewOrCreate("RenderView")
    value_range = [float(v) for v in args.range.split(",")] if args.range else None
    show_field(open_field(args.data), args.array, view, value_range, args.above_clouds,
               args.opacity)
    planet.set_sun_and_camera(view)
    simple.Render(view)
    simple.SaveScreenshot(args.output, view, ImageResolution=[800, 600])
    print("wrote", args.output)


if __name__ == "__main__":
    main()
