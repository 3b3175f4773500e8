"""The plugin's Planet Sphere on N ranks (pvbatch or mpiexec -np N pvbatch):
Planet Sphere -> Tangent Space (which asks for a ghost level; the source makes
it), the owned points' texture coordinates and frames gathered with the rank
that computed them into a table; with --compare, two tables (1 rank and N)
must hold the same points with the same coordinates and frames (within 1e-6),
the N-rank one split across its ranks.

    [mpiexec -np N] pvbatch planet_paraview_sphere.py --plugin P --table out.txt
    python3 planet_paraview_sphere.py --compare serial.txt ranks.txt N
"""
import argparse
import sys

import numpy


def gather(plugin, table):
    from paraview import servermanager, simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    simple.LoadPlugin(plugin, remote=False)
    sphere = simple.PlanetSphere(Resolution=32, Radius=1.0)
    frames = simple.TangentSpace(Input=sphere)
    copy = simple.Calculator(Input=frames, ResultArrayName="TangentCopy", Function="Tangents")
    ranks = simple.ProcessIdScalars(Input=copy)
    data = servermanager.Fetch(ranks)
    pd = data.GetPointData()
    ghosts = pd.GetArray("vtkGhostType")
    owned = numpy.ones(data.GetNumberOfPoints(), bool) if ghosts is None else vtk_to_numpy(ghosts) == 0
    columns = [vtk_to_numpy(data.GetPoints().GetData()), vtk_to_numpy(pd.GetArray("TextureCoordinates")),
               vtk_to_numpy(pd.GetArray("TangentCopy")), vtk_to_numpy(pd.GetArray("ProcessId")).reshape(-1, 1)]
    rows = numpy.hstack([numpy.asarray(c, dtype=numpy.float64) for c in columns])[owned]
    numpy.savetxt(table, rows, fmt="%.9g", header="x y z u v Tx Ty Tz rank")
    print("planet sphere: ranks", servermanager.ActiveConnection.GetNumberOfDataPartitions(),
          "owned points", len(rows))


def compare(serial_txt, ranks_txt, ranks):
    key = lambda row: tuple(numpy.round(row[:5] * 1e6).astype(int))
    serial = {key(r): r for r in numpy.loadtxt(serial_txt)}
    table = numpy.loadtxt(ranks_txt)
    per_rank = [int(numpy.sum(table[:, 8] == r)) for r in range(ranks)]
    missing = sum(1 for r in table if key(r) not in serial)
    worst = max((float(numpy.max(numpy.abs(r[5:8] - serial[key(r)][5:8]))) for r in table if key(r) in serial),
                default=1.0)
    covered = len({key(r) for r in table})
    ok = all(n > 0 for n in per_rank) and missing == 0 and covered == len(serial) and worst <= 1e-6
    print("%s: planet sphere on %d ranks (per rank %s): %d of %d points, %d unknown, largest frame "
          "difference %.3g" % ("ok" if ok else "FAILED", ranks, per_rank, covered, len(serial), missing, worst))
    return 0 if ok else 1


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin")
    parser.add_argument("--table")
    parser.add_argument("--compare", nargs=3)
    args = parser.parse_args()
    if args.compare:
        sys.exit(compare(args.compare[0], args.compare[1], int(args.compare[2])))
    gather(args.plugin, args.table)
