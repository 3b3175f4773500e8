// Analytic frames on planes: T = +x, B = +y, w = +1; mirrored u gives w = -1;
// quads from vtkPlaneSource and triangle strips give the same frames; the
// binormal points along +v; options change the arrays as documented.
#include "TangentTestUtilities.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkPlaneSource.h"
#include "vtkStripper.h"
#include "vtkTriangleFilter.h"

using namespace tangent_test;

namespace
{
bool AllEqual(vtkDataArray* a, const Vec& want, double tol)
{
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    const Vec v = Tuple(a, i);
    if (std::abs(v.x - want.x) > tol || std::abs(v.y - want.y) > tol ||
        std::abs(v.z - want.z) > tol)
    {
      std::cerr << "  tuple " << i << " = (" << v.x << ", " << v.y << ", " << v.z << ")\n";
      return false;
    }
  }
  return a != nullptr;
}

void CheckPlaneFrames(vtkPolyData* out, double w, const std::string& what)
{
  vtkDataArray* t = out->GetPointData()->GetArray("Tangents");
  vtkDataArray* b = out->GetPointData()->GetArray("Binormals");
  Check(t && t->GetNumberOfComponents() == 4, what + ": 4-component tangents");
  Check(AllEqual(t, { w, 0, 0 }, 0.0), what + ": T = w * (+x) exactly (T follows +u)");
  Check(AllEqual(b, { 0, 1, 0 }, 0.0), what + ": B = +y exactly (B follows +v)");
  for (vtkIdType i = 0; t && i < t->GetNumberOfTuples(); ++i)
  {
    if (!Check(t->GetComponent(i, 3) == w, what + ": handedness w"))
    {
      break;
    }
  }
}
} // namespace

int TestTangentSpacePlane(int, char*[])
{
  // Plain plane: u = x, v = y.
  {
    auto grid = MakeGrid(5, 4);
    vtkNew<vtkTangentSpaceFilter> f;
    f->TangentsWithHandednessOn();
    f->SetInputData(grid);
    f->Update();
    vtkPolyData* out = f->GetOutput();
    CheckPlaneFrames(out, 1.0, "plane");
    Check(AllEqual(out->GetPointData()->GetNormals(), { 0, 0, 1 }, 0.0),
          "plane: computed normals are +z");
    Check(out->GetNumberOfPoints() == grid->GetNumberOfPoints(), "plane: no points added");
    Check(f->GetNumberOfSkippedTriangles() == 0, "plane: nothing skipped");
  }
  // Mirrored u: T along -x, B still +y, w = -1; every triangle is mirrored,
  // so nothing is split.
  {
    auto grid = MakeGrid(5, 4, true);
    vtkNew<vtkTangentSpaceFilter> f;
    f->TangentsWithHandednessOn();
    f->SetInputData(grid);
    f->Update();
    CheckPlaneFrames(f->GetOutput(), -1.0, "mirrored plane");
    Check(f->GetNumberOfSplitPoints() == 0, "mirrored plane: nothing split");
  }
  // The seed's formula B' = T' x N points along -v: ours is its negation.
  {
    auto grid = MakeGrid(3, 3);
    vtkNew<vtkTangentSpaceFilter> f;
    f->SetInputData(grid);
    f->Update();
    vtkPointData* pd = f->GetOutput()->GetPointData();
    const Vec t = Tuple(pd->GetTangents(), 4), n = Tuple(pd->GetNormals(), 4),
              b = Tuple(pd->GetArray("Binormals"), 4);
    const Vec seed{ t.y * n.z - t.z * n.y, t.z * n.x - t.x * n.z, t.x * n.y - t.y * n.x };
    Check(seed.y == -1.0 && b.y == 1.0, "binormal is -(T x N) = N x T, along +v");
    Check(pd->GetTangents()->GetNumberOfComponents() == 3, "3-component tangents by default");
    Check(pd->GetTangents()->GetDataType() == VTK_FLOAT, "tangents are float (VTK 9.1 VBO)");
  }
  // Quads from vtkPlaneSource (u along the first axis), and the same plane as
  // triangle strips: identical frames, input topology kept.
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(6, 3);
    plane->Update();
    vtkNew<vtkTangentSpaceFilter> f;
    f->TangentsWithHandednessOn();
    f->SetInputConnection(plane->GetOutputPort());
    f->Update();
    CheckPlaneFrames(f->GetOutput(), 1.0, "vtkPlaneSource quads");
    Check(f->GetOutput()->GetNumberOfPolys() == 18 &&
            f->GetOutput()->GetPolys()->GetMaxCellSize() == 4,
          "quads stay quads in the output");

    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkStripper> stripper;
    stripper->SetInputConnection(tri->GetOutputPort());
    stripper->Update();
    Check(stripper->GetOutput()->GetNumberOfStrips() > 0, "stripper made strips");
    vtkNew<vtkTangentSpaceFilter> fs;
    fs->TangentsWithHandednessOn();
    fs->SetInputConnection(stripper->GetOutputPort());
    fs->Update();
    CheckPlaneFrames(fs->GetOutput(), 1.0, "triangle strips");
    Check(fs->GetOutput()->GetNumberOfStrips() == stripper->GetOutput()->GetNumberOfStrips(),
          "strips stay strips");
  }
  // ComputeBinormals off: no Binormals array.
  {
    vtkNew<vtkTangentSpaceFilter> f;
    f->ComputeBinormalsOff();
    f->SetInputData(MakeGrid(3, 3));
    f->Update();
    Check(f->GetOutput()->GetPointData()->GetArray("Binormals") == nullptr,
          "ComputeBinormalsOff leaves the binormals out");
  }
  // Split mirrored vertices: left half u = x, right half mirrored (u = 1 - x
  // around x = 0.5). The middle column is shared by both handedness.
  {
    auto grid = MakeGrid(5, 3);
    vtkDataArray* tc = grid->GetPointData()->GetTCoords();
    vtkNew<vtkIntArray> marker; // point data must be copied to the new points
    marker->SetName("Marker");
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    {
      const double x = grid->GetPoint(i)[0];
      tc->SetComponent(i, 0, x <= 0.5 ? x : 1.0 - x);
      marker->InsertNextValue(static_cast<int>(i) * 7);
    }
    grid->GetPointData()->AddArray(marker);
    vtkNew<vtkIntArray> cellMarker;
    cellMarker->SetName("CellMarker");
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      cellMarker->InsertNextValue(static_cast<int>(c));
    }
    grid->GetCellData()->AddArray(cellMarker);

    for (bool split : { true, false })
    {
      vtkNew<vtkTangentSpaceFilter> f;
      f->TangentsWithHandednessOn();
      f->SetSplitMirroredVertices(split);
      f->SetInputData(grid);
      f->Update();
      vtkPolyData* out = f->GetOutput();
      vtkDataArray* t = out->GetPointData()->GetArray("Tangents");
      Check(AllFiniteUnit(t), "split test: finite unit tangents");
      if (split)
      {
        Check(f->GetNumberOfSplitPoints() == 3, "the 3 middle-column points are split");
        Check(out->GetNumberOfPoints() == grid->GetNumberOfPoints() + 3, "3 points appended");
        auto* m = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Marker"));
        bool copied = m != nullptr;
        for (vtkIdType i = grid->GetNumberOfPoints(); copied && i < out->GetNumberOfPoints(); ++i)
        {
          const double* p = out->GetPoint(i);
          copied =
            std::abs(p[0] - 0.5) < 1e-12 && m->GetValue(i) % 7 == 0 && m->GetValue(i) / 7 % 5 == 2;
        }
        Check(copied, "split points are copies of the middle column with their point data");
        Check(out->GetCellData()->GetArray("CellMarker") != nullptr, "cell data passed on");
        // every point: left side +x / w=+1, right side -x / w=-1
        bool sidesOk = true;
        for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
        {
          vtkIdType npts;
          const vtkIdType* pts;
          out->GetCellPoints(c, npts, pts);
          double cx = 0;
          for (vtkIdType k = 0; k < npts; ++k)
          {
            cx += out->GetPoint(pts[k])[0] / npts;
          }
          const double w = cx < 0.5 ? 1.0 : -1.0;
          for (vtkIdType k = 0; k < npts; ++k)
          {
            const Vec tv = Tuple(t, pts[k]);
            sidesOk = sidesOk && tv.x == w && t->GetComponent(pts[k], 3) == w;
          }
        }
        Check(sidesOk, "each half keeps its own exact frame after splitting");
      }
      else
      {
        Check(out->GetNumberOfPoints() == grid->GetNumberOfPoints(), "no split: same points");
        // The middle column's mirrored halves cancel; it is repaired, not NaN.
        Check(f->GetNumberOfPointsRepairedFromNeighbors() +
                  f->GetNumberOfPointsWithDefaultTangent() ==
                3,
              "without splitting the middle column's tangents cancel and are repaired");
      }
    }
  }
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
