// Periodic seams and shared poles in vtkTangentSpaceFilter:
// - vtkSphereSource + vtkTextureMapToSphere (PreventSeam off): the seam column
//   is cut (counted), nothing is split as mirrored, every polygon's texture
//   coordinates are continuous, the tangents point east within 0.05 degrees
//   of the analytic direction away from the poles, and each pole triangle has
//   its own pole point;
// - PreventSeam on (real mirroring): split as before, no seam cut;
// - an icosphere with spherical uv: the same;
// - CutPeriodicSeams off: today's behaviour (the seam column split as mirrored);
// - on a plane whose one quad spans the texture, nothing is cut;
// - a torus that wraps in u and in v: both seams cut with CutPeriodicSeamsInV;
// - triangle strips across a seam: not cut, a warning counts them;
// - the seams checked in the sums (triangles, 64-bit ids) give what cutting
//   first gives (32-bit ids), the seam cells first or last;
// - what the sums find for the points (mirroring, the weld's candidates, an
//   unusable normal) does not depend on the order of the cells;
// - the weld searches boundary points only: a triangle soup (every corner a
//   point of its own, all on edges of one triangle) gets the shared mesh's
//   frames, and two coincident closed tori weld only their seams.
#include "TangentTestUtilities.h"
#include "vtkIcosphereSource.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureMapToSphere.h"

#include <algorithm>
#include <random>
#include <vector>

using namespace tangent_test;

namespace
{

/// An icosphere with u = longitude / 360 in [0, 1) and v = 0.5 + latitude / 180.
vtkSmartPointer<vtkPolyData> MappedIcosphere()
{
  vtkNew<vtkIcosphereSource> ico;
  ico->SetSubdivisions(6);
  ico->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(ico->GetOutput());
  vtkNew<vtkFloatArray> uv;
  uv->SetNumberOfComponents(2);
  uv->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const double* p = mesh->GetPoint(i);
    double u = std::atan2(p[1], p[0]) / (2 * M_PI);
    u += u < 0 ? 1.0 : 0.0;
    uv->SetTuple2(i, u, 0.5 + std::asin(std::max(-1.0, std::min(1.0, p[2]))) / M_PI);
  }
  mesh->GetPointData()->SetTCoords(uv);
  return mesh;
}

/// A torus whose u (around the ring) and v (around the tube) both wrap from
/// about 1 back to 0 with no seam points of their own: cells use the first
/// row and column again.
vtkSmartPointer<vtkPolyData> WrappedTorus(int nu, int nv)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> tc;
  tc->SetNumberOfComponents(2);
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double u = double(i) / nu, v = double(j) / nv;
      const double a = 2 * M_PI * u, b = 2 * M_PI * v, r = 1.0 + 0.3 * std::cos(b);
      pts->InsertNextPoint(r * std::cos(a), r * std::sin(a), 0.3 * std::sin(b));
      tc->InsertNextTuple2(u, v);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const vtkIdType a = j * nu + i, b = j * nu + (i + 1) % nu, c = ((j + 1) % nv) * nu + i,
                      d = ((j + 1) % nv) * nu + (i + 1) % nu;
      const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetPointData()->SetTCoords(tc);
  return pd;
}

/// Largest angle (degrees) between the tangents and the direction of
/// increasing u, the analytic east (-y, x, 0) for u growing with longitude,
/// over points with |z| < 0.9; counts tangents pointing west.
double EastError(vtkPolyData* out, int& west)
{
  vtkDataArray* t = out->GetPointData()->GetTangents();
  double worst = 0.0;
  west = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const double* p = out->GetPoint(i);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (std::abs(p[2]) > 0.9 * r)
    {
      continue;
    }
    const Vec east{ -p[1], p[0], 0.0 };
    const Vec tangent = Tuple(t, i);
    west += Dot(tangent, east) < 0.0;
    worst = std::max(worst, AngleDeg(tangent, east));
  }
  return worst;
}

/// Largest u extent of any polygon of the output.
double WidestCell(vtkPolyData* out)
{
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  double widest = 0.0;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    double lo = 1e300, hi = -1e300;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      lo = std::min(lo, tc->GetComponent(pts[k], 0));
      hi = std::max(hi, tc->GetComponent(pts[k], 0));
    }
    widest = std::max(widest, hi - lo);
  }
  return widest;
}

/// MakeTorus with its analytic normals.
vtkSmartPointer<vtkPolyData> TorusWithNormals(int nu, int nv)
{
  auto torus = MakeTorus(nu, nv);
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(torus->GetNumberOfPoints());
  for (vtkIdType i = 0; i < torus->GetNumberOfPoints(); ++i)
  {
    const double* p = torus->GetPoint(i);
    const double a = std::atan2(p[1], p[0]);
    const Vec ring{ p[0] - std::cos(a), p[1] - std::sin(a), p[2] }; // from the tube's centre
    const double r = Norm(ring);
    normals->SetTuple3(i, ring.x / r, ring.y / r, ring.z / r);
  }
  torus->GetPointData()->SetNormals(normals);
  return torus;
}

/// Every triangle with three points of its own (positions, uv and normals
/// copied); source[i] is the mesh point that soup point i copies.
vtkSmartPointer<vtkPolyData> TriangleSoup(vtkPolyData* mesh, std::vector<vtkIdType>& source)
{
  auto soup = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  soup->GetPointData()->CopyAllocate(mesh->GetPointData());
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    it->GetCurrentCell(npts, ids);
    vtkIdType own[3];
    for (int k = 0; k < 3; ++k)
    {
      own[k] = pts->InsertNextPoint(mesh->GetPoint(ids[k]));
      soup->GetPointData()->CopyData(mesh->GetPointData(), ids[k], own[k]);
      source.push_back(ids[k]);
    }
    polys->InsertNextCell(3, own);
  }
  soup->SetPoints(pts);
  soup->SetPolys(polys);
  return soup;
}

void CheckWeldSearch()
{
  // A soup: every point is on two edges of one triangle.
  auto torus = TorusWithNormals(48, 24);
  std::vector<vtkIdType> source;
  auto soup = TriangleSoup(torus, source);
  vtkNew<vtkTangentSpaceFilter> shared, separate;
  shared->SetInputData(torus);
  shared->Update();
  separate->SetInputData(soup);
  separate->Update();
  double worst = 0.0;
  vtkDataArray* ts = separate->GetOutput()->GetPointData()->GetTangents();
  vtkDataArray* tm = shared->GetOutput()->GetPointData()->GetTangents();
  for (vtkIdType i = 0; i < soup->GetNumberOfPoints(); ++i)
  {
    worst = std::max(worst, AngleDeg(Tuple(ts, i), Tuple(tm, source[i])));
  }
  std::cout << "  triangle soup of a torus: " << separate->GetNumberOfWeldedPoints() << " of "
            << soup->GetNumberOfPoints() << " points welded, worst difference from the shared "
            << "mesh " << worst << " deg\n";
  tangent_test::Check(separate->GetNumberOfWeldedPoints() == soup->GetNumberOfPoints() &&
                        worst < 1e-4,
                      "a triangle soup: every corner welded, the shared mesh's frames");

  // Two coincident closed tori: their interior points touch but are no seam.
  vtkNew<vtkTangentSpaceFilter> one, two;
  one->CutPeriodicSeamsInVOn();
  one->SetInputData(WrappedTorus(48, 24));
  one->Update();
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(WrappedTorus(48, 24));
  both->AddInputData(WrappedTorus(48, 24));
  two->CutPeriodicSeamsInVOn();
  two->SetInputConnection(both->GetOutputPort());
  two->Update();
  std::cout << "  one closed torus: " << one->GetNumberOfWeldedPoints()
            << " welded points (its cut seams); two coincident ones: "
            << two->GetNumberOfWeldedPoints() << " of " << two->GetOutput()->GetNumberOfPoints()
            << "\n";
  tangent_test::Check(one->GetNumberOfWeldedPoints() > 0 &&
                        two->GetNumberOfWeldedPoints() == 2 * one->GetNumberOfWeldedPoints(),
                      "two coincident closed tori: only their seams welded");

  // The weld's grid fits the points' bounding box, which the filter keeps
  // while the points are unmodified: two grids whose facing edges are 1e-5
  // of their size apart do not weld; had the box of the same points 1000
  // times larger been kept, the weld's cells would span the gap.
  vtkNew<vtkAppendPolyData> pair;
  auto left = MakeGrid(9, 9), right = MakeGrid(9, 9);
  for (vtkIdType i = 0; i < right->GetNumberOfPoints(); ++i)
  {
    double p[3];
    right->GetPoint(i, p);
    right->GetPoints()->SetPoint(i, p[0] + 1.0 + 1e-5, p[1], p[2]);
  }
  pair->AddInputData(left);
  pair->AddInputData(right);
  pair->Update();
  auto grids = vtkSmartPointer<vtkPolyData>::New();
  grids->DeepCopy(pair->GetOutput());
  vtkPoints* points = grids->GetPoints();
  auto scale = [points](double factor)
  {
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      points->SetPoint(i, factor * p[0], factor * p[1], factor * p[2]);
    }
    points->Modified();
  };
  vtkNew<vtkTangentSpaceFilter> gap;
  gap->SetInputData(grids);
  scale(1000.0);
  gap->Update();
  const vtkIdType weldedLarge = gap->GetNumberOfWeldedPoints();
  scale(0.001);
  gap->Update();
  std::cout << "  two grids 1e-5 apart: " << weldedLarge << " welded, then scaled by 0.001 in "
            << "place: " << gap->GetNumberOfWeldedPoints() << " welded\n";
  tangent_test::Check(weldedLarge == 0 && gap->GetNumberOfWeldedPoints() == 0,
                      "the weld's grid follows the points when they are modified");
}

void Check(const char* what, vtkPolyData* mesh, double tolerance, bool expectPoles)
{
  vtkNew<vtkTangentSpaceFilter> f;
  f->SetInputData(mesh);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  int west = 0;
  const double error = EastError(out, west);
  std::cout << "  " << what << ": " << f->GetNumberOfSeamCells() << " seam cells, "
            << f->GetNumberOfSeamPoints() << " seam points, " << f->GetNumberOfPolePoints()
            << " pole points, " << f->GetNumberOfSplitPoints() << " split; east error " << error
            << " deg, " << west << " tangents west; widest cell " << WidestCell(out) << " in u\n";
  tangent_test::Check(f->GetNumberOfSeamCells() > 0 && f->GetNumberOfSeamPoints() > 0 &&
                        f->GetNumberOfSplitPoints() == 0,
                      std::string(what) + ": the seam cut, nothing split as mirrored");
  tangent_test::Check(WidestCell(out) < 0.5,
                      std::string(what) + ": texture coordinates continuous");
  tangent_test::Check(error < tolerance && west == 0,
                      std::string(what) + ": tangents east within " + std::to_string(tolerance) +
                        " deg away from the poles");
  tangent_test::Check(AllFiniteUnit(out->GetPointData()->GetTangents()),
                      std::string(what) + ": finite unit tangents");
  tangent_test::Check(!expectPoles || f->GetNumberOfPolePoints() > 0,
                      std::string(what) + ": one pole point per pole polygon");
}
enum class CellOrder
{
  AsIs,
  Reversed,
  Shuffled // a fixed permutation
};

/// A copy of the mesh with its polygons stored with 32-bit ids or 64-bit
/// ones, in the given order.
vtkSmartPointer<vtkPolyData> WithPolys(vtkPolyData* mesh, bool ids32, CellOrder order)
{
  std::vector<std::vector<vtkIdType>> cells;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    cells.emplace_back(pts, pts + npts);
  }
  if (order == CellOrder::Reversed)
  {
    std::reverse(cells.begin(), cells.end());
  }
  if (order == CellOrder::Shuffled)
  {
    std::mt19937 random(13);
    std::shuffle(cells.begin(), cells.end(), random);
  }
  vtkNew<vtkCellArray> polys;
  if (ids32)
  {
    polys->Use32BitStorage();
  }
  else
  {
    polys->Use64BitStorage();
  }
  for (const auto& cell : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(mesh);
  out->SetPolys(polys);
  return out;
}

/// Whether two outputs hold the same points, polygons and point arrays,
/// value for value.
bool SameOutput(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
      a->GetNumberOfPolys() != b->GetNumberOfPolys() ||
      a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return false;
  }
  std::vector<vtkDataArray*> arrays{ a->GetPoints()->GetData() };
  std::vector<vtkDataArray*> others{ b->GetPoints()->GetData() };
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    arrays.push_back(a->GetPointData()->GetArray(i));
    others.push_back(b->GetPointData()->GetArray(i)); // in the same order; some have no name
  }
  for (std::size_t i = 0; i < arrays.size(); ++i)
  {
    if (!others[i] || arrays[i]->GetNumberOfValues() != others[i]->GetNumberOfValues())
    {
      return false;
    }
    for (vtkIdType v = 0; v < arrays[i]->GetNumberOfValues(); ++v)
    {
      if (arrays[i]->GetVariantValue(v) != others[i]->GetVariantValue(v))
      {
        return false;
      }
    }
  }
  auto ia = vtk::TakeSmartPointer(a->GetPolys()->NewIterator());
  auto ib = vtk::TakeSmartPointer(b->GetPolys()->NewIterator());
  for (ia->GoToFirstCell(), ib->GoToFirstCell(); !ia->IsDoneWithTraversal();
       ia->GoToNextCell(), ib->GoToNextCell())
  {
    vtkIdType na, nb;
    const vtkIdType *pa, *pb;
    ia->GetCurrentCell(na, pa);
    ib->GetCurrentCell(nb, pb);
    if (na != nb || !std::equal(pa, pa + na, pb))
    {
      return false;
    }
  }
  return true;
}

/// WrappedTorus with v squeezed into [0.25, 0.75): only u wraps, and no point
/// is at v = 0 or 1 (a pole to the seam check).
vtkSmartPointer<vtkPolyData> WrappedInUOnly(int nu, int nv)
{
  auto mesh = WrappedTorus(nu, nv);
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
  {
    uv->SetComponent(i, 1, 0.25 + 0.5 * uv->GetComponent(i, 1));
  }
  return mesh;
}

/// vtkTexturedSphereSource's sphere with each pole one point that all its
/// triangles share, at u = 0.5: a shared pole whose triangles span at most
/// half the texture (found by its use count alone).
vtkSmartPointer<vtkPolyData> SharedPoleSphere(int theta, int phi)
{
  auto mesh = TexturedSphere(theta, phi);
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  vtkIdType pole[2] = { -1, -1 }; // v = 0, v = 1
  vtkNew<vtkCellArray> polys;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    std::vector<vtkIdType> ids(pts, pts + npts);
    for (vtkIdType& id : ids)
    {
      const double v = uv->GetComponent(id, 1);
      if (v == 0.0 || v == 1.0)
      {
        vtkIdType& shared = pole[v == 1.0];
        shared = shared < 0 ? id : shared;
        id = shared;
      }
    }
    polys->InsertNextCell(npts, ids.data());
  }
  for (vtkIdType p : pole)
  {
    uv->SetComponent(p, 0, 0.5);
  }
  mesh->SetPolys(polys);
  return mesh;
}

/// The filter checks the seams of a mesh of triangles with 64-bit ids in its
/// sums, and cuts the mesh only when they find a wrapping triangle or a
/// shared pole; with 32-bit ids the cutter runs first. Both must give the
/// same output and counts, wherever in the mesh the seam cells are.
void CheckSeamsCheckedInSums()
{
  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Mesh;
    bool InV;
  };
  const Case cases[] = {
    { "vtkSphereSource + vtkTextureMapToSphere", MappedSphere(64, 32, false), false },
    { "PreventSeam on", MappedSphere(64, 32, true), false },
    { "icosphere with spherical uv", MappedIcosphere(), false },
    { "torus wrapping in u and v", WrappedTorus(48, 24), true },
    { "torus wrapping in u only, no v = 0 or 1", WrappedInUOnly(48, 24), false },
    { "vtkTexturedSphereSource: nothing to cut", TexturedSphere(64, 32), false },
    { "shared poles, no cell wider than half the texture", SharedPoleSphere(64, 32), false },
    { "grid: v = 0 and 1 along two edges, no pole", MakeGrid(9, 9), false },
  };
  for (const Case& c : cases)
  {
    for (bool reversed : { false, true })
    {
      vtkSmartPointer<vtkTangentSpaceFilter> f[2];
      for (int ids32 = 0; ids32 < 2; ++ids32)
      {
        f[ids32] = vtkSmartPointer<vtkTangentSpaceFilter>::New();
        f[ids32]->SetCutPeriodicSeamsInV(c.InV);
        f[ids32]->SetInputData(
          WithPolys(c.Mesh, ids32 == 1, reversed ? CellOrder::Reversed : CellOrder::AsIs));
        f[ids32]->Update();
      }
      const bool sameCounts = f[0]->GetNumberOfSeamCells() == f[1]->GetNumberOfSeamCells() &&
        f[0]->GetNumberOfSeamPoints() == f[1]->GetNumberOfSeamPoints() &&
        f[0]->GetNumberOfPolePoints() == f[1]->GetNumberOfPolePoints() &&
        f[0]->GetNumberOfSplitPoints() == f[1]->GetNumberOfSplitPoints() &&
        f[0]->GetNumberOfWeldedPoints() == f[1]->GetNumberOfWeldedPoints() &&
        f[0]->GetNumberOfSkippedTriangles() == f[1]->GetNumberOfSkippedTriangles();
      std::cout << "  seams checked in the sums, " << c.Name << (reversed ? ", cells reversed" : "")
                << ": " << f[0]->GetNumberOfSeamCells() << " seam cells, "
                << f[0]->GetNumberOfPolePoints() << " pole points\n";
      tangent_test::Check(sameCounts && SameOutput(f[0]->GetOutput(), f[1]->GetOutput()),
                          std::string("seams checked in the sums = cut first: ") + c.Name +
                            (reversed ? ", cells reversed" : ""));
    }
  }
}

/// vtkTexturedSphereSource's sphere with u folded at 0.25 (u < 0.25 becomes
/// 0.5 - u: the triangles before are mirrored, and the fold's points split;
/// early in point order, where reversed cells reach the points last) and one
/// input normal zeroed (replaced from the faces).
vtkSmartPointer<vtkPolyData> FoldedSphere(int theta, int phi)
{
  auto mesh = TexturedSphere(theta, phi);
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
  {
    const double u = uv->GetComponent(i, 0);
    uv->SetComponent(i, 0, u < 0.25 ? 0.5 - u : u);
  }
  mesh->GetPointData()->GetNormals()->SetTuple3(mesh->GetNumberOfPoints() / 2, 0.0, 0.0, 0.0);
  return mesh;
}

/// What the sums find for their points (mirrored uv to split, the seam
/// weld's candidates, an unusable input normal) does not depend on the order
/// of the cells, on a mesh of more points than they let pass before taking a
/// point's sums as complete: reversed and shuffled cells give the counts of
/// the cells in order, and the same tangents within 1e-3 degrees.
void CheckCellOrder(int threads)
{
  auto mesh = FoldedSphere(256, 128);
  vtkSmartPointer<vtkTangentSpaceFilter> f[3];
  vtkSMPTools::Config config;
  config.MaxNumberOfThreads = threads;
  vtkSMPTools::LocalScope(config,
                          [&]
                          {
                            for (int order = 0; order < 3; ++order)
                            {
                              f[order] = vtkSmartPointer<vtkTangentSpaceFilter>::New();
                              f[order]->SetInputData(
                                WithPolys(mesh, false, static_cast<CellOrder>(order)));
                              f[order]->GlobalWarningDisplayOff(); // the zeroed normal
                              f[order]->Update();
                            }
                          });
  std::cout << "  " << threads << " threads:\n";
  std::cout << "  folded sphere, cells in order: " << f[0]->GetNumberOfSplitPoints() << " split, "
            << f[0]->GetNumberOfWeldedPoints() << " welded, " << f[0]->GetNumberOfRepairedNormals()
            << " normals repaired\n";
  tangent_test::Check(f[0]->GetNumberOfSplitPoints() > 0 && f[0]->GetNumberOfWeldedPoints() > 0 &&
                        f[0]->GetNumberOfRepairedNormals() == 1,
                      "folded sphere: split at the fold, welded at the seam, one normal repaired");
  const char* names[3] = { "in order", "reversed", "shuffled" };
  for (int order = 1; order < 3; ++order)
  {
    vtkPolyData* a = f[0]->GetOutput();
    vtkPolyData* b = f[order]->GetOutput();
    double worst = a->GetNumberOfPoints() == b->GetNumberOfPoints() ? 0.0 : 180.0;
    for (vtkIdType i = 0; worst < 180.0 && i < a->GetNumberOfPoints(); ++i)
    {
      worst = std::max(worst,
                       AngleDeg(Tuple(a->GetPointData()->GetTangents(), i),
                                Tuple(b->GetPointData()->GetTangents(), i)));
    }
    const bool sameCounts = f[0]->GetNumberOfSplitPoints() == f[order]->GetNumberOfSplitPoints() &&
      f[0]->GetNumberOfWeldedPoints() == f[order]->GetNumberOfWeldedPoints() &&
      f[0]->GetNumberOfRepairedNormals() == f[order]->GetNumberOfRepairedNormals() &&
      f[0]->GetNumberOfPointsRepairedFromNeighbors() ==
        f[order]->GetNumberOfPointsRepairedFromNeighbors();
    std::cout << "  folded sphere, cells " << names[order] << ": "
              << f[order]->GetNumberOfSplitPoints() << " split, "
              << f[order]->GetNumberOfWeldedPoints() << " welded, "
              << f[order]->GetNumberOfRepairedNormals() << " normals repaired; tangents within "
              << worst << " deg of the cells in order\n";
    tangent_test::Check(sameCounts && worst < 1e-3,
                        std::string("folded sphere, cells ") + names[order] +
                          ": the counts and tangents of the cells in order");
  }
}
} // namespace

int TestTangentSpaceSeams(int, char*[])
{
  Check("vtkSphereSource + vtkTextureMapToSphere", MappedSphere(64, 32, false), 0.05, true);
  Check("icosphere with spherical uv", MappedIcosphere(), 0.05, false);

  {
    vtkNew<vtkTangentSpaceFilter> f;
    f->SetInputData(MappedSphere(64, 32, true));
    f->Update();
    std::cout << "  PreventSeam on: " << f->GetNumberOfSeamCells() << " seam cells, "
              << f->GetNumberOfSplitPoints() << " split\n";
    tangent_test::Check(f->GetNumberOfSeamCells() == 0 && f->GetNumberOfSplitPoints() > 0,
                        "PreventSeam on (real mirroring): split as before, no seam cut");
  }
  {
    vtkNew<vtkTangentSpaceFilter> f;
    f->CutPeriodicSeamsOff();
    f->SetInputData(MappedSphere(64, 32, false));
    f->Update();
    tangent_test::Check(f->GetNumberOfSeamCells() == 0 && f->GetNumberOfSplitPoints() > 0,
                        "CutPeriodicSeams off: the seam column split as mirrored, as before");
  }
  {
    // Both directions wrap on a torus: CutPeriodicSeamsInV cuts v too.
    vtkNew<vtkTangentSpaceFilter> f;
    f->CutPeriodicSeamsInVOn();
    f->SetInputData(WrappedTorus(48, 24));
    f->Update();
    vtkPolyData* out = f->GetOutput();
    double worst = 0.0;
    int backwards = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const double* p = out->GetPoint(i);
      const Vec ring{ -p[1], p[0], 0.0 }; // +u: around the ring
      const Vec t = Tuple(out->GetPointData()->GetTangents(), i);
      backwards += Dot(t, ring) < 0.0;
      worst = std::max(worst, AngleDeg(t, ring));
    }
    std::cout << "  torus wrapping in u and v: " << f->GetNumberOfSeamCells() << " seam cells, "
              << f->GetNumberOfSeamPoints() << " seam points, " << f->GetNumberOfSplitPoints()
              << " split; tangent error " << worst << " deg, " << backwards << " backwards\n";
    tangent_test::Check(
      f->GetNumberOfSeamCells() == 2 * (48 + 24) - 2 && // the corner quad is in both
        f->GetNumberOfSplitPoints() == 0 && backwards == 0 && worst < 1.0,
      "a torus wrapping in u and v: both seams cut, frames along +u");
  }
  {
    // Strips across the seam are not cut: a warning counts them.
    vtkNew<vtkStripper> stripper;
    stripper->SetInputData(MappedSphere(64, 32, false));
    vtkNew<vtkTangentSpaceFilter> f;
    vtkNew<vtkTest::ErrorObserver> warnings;
    f->AddObserver(vtkCommand::WarningEvent, warnings);
    f->SetInputConnection(stripper->GetOutputPort());
    f->Update();
    const std::string w = warnings->GetWarningMessage();
    std::cout << "  strips: "
              << (w.empty() ? std::string("no warning") : w.substr(w.rfind("): ") + 3, 60))
              << "...\n";
    tangent_test::Check(w.find("triangle strips cross a periodic seam") != std::string::npos &&
                          f->GetNumberOfSeamCells() == 0,
                        "strips across the seam: not cut, a warning counts them");
  }
  {
    auto plane = MakeGrid(2, 2); // one quad: u and v from 0 to 1
    vtkNew<vtkTangentSpaceFilter> f;
    f->SetInputData(plane);
    f->Update();
    tangent_test::Check(f->GetNumberOfSeamCells() == 0 && f->GetNumberOfPolePoints() == 0 &&
                          f->GetOutput()->GetNumberOfPoints() == 4,
                        "a quad that spans the texture: nothing cut");
  }
  CheckWeldSearch();
  CheckSeamsCheckedInSums();
  CheckCellOrder(1);
  CheckCellOrder(2);
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
