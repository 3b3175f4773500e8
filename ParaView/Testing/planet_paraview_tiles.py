"""A day layer read as tiles (the Planet representation's PlanetDayFile) on
1 or N ranks: pvbatch --symmetric, so that each rank reports what its own
mapper read. Planet Sphere gives each rank a band of latitudes, and each rank
reads only the tiles its band shows. Writes the image (rank 0) and each
rank's count of tiles read; with --compare, the N-rank image equals the
1-rank one and each rank read fewer tiles than the one rank did.

    [mpiexec -np N] pvbatch --symmetric planet_paraview_tiles.py --plugin P --map COG \
        --image out.png --counts PREFIX
    python3 planet_paraview_tiles.py --compare one.png many.png PREFIX1 PREFIXN N
"""
import argparse
import glob
import sys
import time


def render(args):
    import os
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples"))
    import paraview_planet as planet
    from paraview import servermanager, simple
    rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
    simple.LoadPlugin(args.plugin, remote=False)
    sphere = simple.PlanetSphere(Resolution=96, Radius=1.0)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(sphere, view)
    display.Representation = "Planet"
    display.SelectTCoordArray = "TextureCoordinates"
    display.PlanetDayFile = args.map
    display.Specular = 0.0
    display.Ambient = 0.0
    display.Diffuse = 1.0
    simple.Render(view)  # the first render resets the camera: place it after
    sun = planet.set_sun_and_camera(view, 300, 300)
    sun.Position = [-19.0, -3.5, 3.0]  # behind the camera
    # Close over the Gulf of Guinea, on the equator: both ranks' halves show.
    view.CameraPosition = [-1.9, -0.35, 0.0]
    view.CameraFocalPoint = [-0.8, -0.15, 0.0]
    # The loaders read while the view renders again; every rank renders alike.
    for _ in range(25):
        simple.Render(view)
        time.sleep(0.1)
    simple.SaveScreenshot(args.image, view, ImageResolution=[300, 300])
    display.SMProxy.UpdatePropertyInformation()
    read = display.SMProxy.GetProperty("TilesRead").GetElement(0)
    with open("%s-rank%d.txt" % (args.counts, rank), "w") as f:
        f.write("%d\n" % read)
    print("tiles: rank %d read %d tiles of %s" % (rank, read, args.map))


def compare(one_png, many_png, one_prefix, many_prefix, ranks):
    from vtkmodules.vtkIOImage import vtkPNGReader
    images = []
    for path in (one_png, many_png):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        images.append(bytes(memoryview(image.GetPointData().GetScalars())))
    same_size = len(images[0]) == len(images[1])
    worst = max(abs(a - b) for a, b in zip(*images)) if same_size else 255
    # RGB values more than 2 levels apart: only where the pieces meet (a
    # pixel block there takes its level of detail from one piece's triangles).
    over = sum(abs(a - b) > 2 for a, b in zip(*images)) if same_size else len(images[0])
    count = lambda prefix: [int(open(p).read()) for p in sorted(glob.glob(prefix + "-rank*.txt"))]
    one, many = count(one_prefix), count(many_prefix)
    ok = (len(one) == 1 and len(many) == ranks and all(0 < n < one[0] for n in many) and
          over <= 0.0005 * len(images[0]))
    print("%s: tiled day layer: 1 rank read %s tiles, %d ranks read %s each; images at most %d "
          "levels apart, %d of %d values over 2" % ("ok" if ok else "FAILED", one, ranks, many,
                                                    worst, over, len(images[0])))
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--compare":
        sys.exit(compare(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], int(sys.argv[6])))
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--map", required=True)
    parser.add_argument("--image", required=True)
    parser.add_argument("--counts", required=True)
    render(parser.parse_args())
