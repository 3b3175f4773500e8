"""One run of the plugin's test (pvbatch, mpiexec pvbatch, pvpython
against a pvserver, or the GUI through planet_paraview_gui.py): the Earth of Examples/paraview_planet.py rendered to a
PNG, and the frames gathered on the client with the rank that computed each
point, written as a text table for planet_paraview_check.py.

    pvbatch planet_paraview_run.py --plugin P --image out.png --table out.txt [--server H:P]
"""
import argparse
import os
import sys

HERE = os.environ.get("PLANETSHADING_TESTING_DIR") or os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples"))
import paraview_planet as planet  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy  # noqa: E402


def gather_frames(frames):
    """Points, uv, frames, the computing rank of every point and whether that
    rank owns it (not a ghost point), on the client."""
    # The gather (vtkAppendPolyData) drops the TANGENTS attribute: copy it to a plain array.
    copy = simple.Calculator(Input=frames, ResultArrayName="TangentCopy", Function="Tangents")
    ranks = simple.ProcessIdScalars(Input=copy)
    data = servermanager.Fetch(ranks)
    pd = data.GetPointData()
    columns = [vtk_to_numpy(data.GetPoints().GetData()), vtk_to_numpy(pd.GetTCoords())[:, :2]]
    columns += [vtk_to_numpy(pd.GetArray(n)) for n in ("TangentCopy", "Binormals", "Normals")]
    columns.append(vtk_to_numpy(pd.GetArray("ProcessId")).reshape(-1, 1))
    # Points owned by another rank (kept when downstream asks for ghost levels).
    ghosts = pd.GetArray("vtkGhostType")
    owned = numpy.ones(len(columns[0])) if ghosts is None else vtk_to_numpy(ghosts) == 0
    columns.append(numpy.asarray(owned).reshape(-1, 1))
    return numpy.hstack([numpy.asarray(c, dtype=numpy.float64) for c in columns])


def run(plugin, image, table, server=None):
    """The whole run; returns the Planet display."""
    if server:
        host, port = server.rsplit(":", 1)
        simple.Connect(host, int(port))
    planet.load_plugin(plugin, remote=bool(server))
    _, frames = planet.build_earth(resolution=64)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = planet.show_planet(frames, view)
    # The aerial perspective needs true model positions, which VTK's shift and
    # scale of each rank's piece would hide: compared across the runs. (The
    # sky shell is drawn on one rank only: off, so the images compare.)
    display.PlanetAtmosphere = 1
    display.AtmosphereModelRadius = 1.0
    display.SkyShell = 0
    planet.set_sun_and_camera(view, 400, 300)
    simple.Render(view)
    simple.SaveScreenshot(image, view, ImageResolution=[400, 300])
    rows = gather_frames(frames)
    numpy.savetxt(table, rows, fmt="%.9g", header="x y z u v Tx Ty Tz Bx By Bz Nx Ny Nz rank owned")
    print("ranks:", servermanager.ActiveConnection.GetNumberOfDataPartitions(),
          "points:", len(rows), "image:", image)
    return display


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--image", required=True)
    parser.add_argument("--table", required=True)
    parser.add_argument("--server")
    args = parser.parse_args()
    run(args.plugin, args.image, args.table, args.server)


if __name__ == "__main__":
    main()
