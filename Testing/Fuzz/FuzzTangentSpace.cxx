// libFuzzer target: random small meshes (points, uv, optional normals, polys
// and strips, with NaN/Inf/huge/tiny values) through vtkTangentSpaceFilter.
// Asserts what the filter promises: it never crashes; when it succeeds, every
// tangent and binormal is finite and unit length, the input arrays pass on
// unchanged and every input point is still there; when it fails, the output is
// empty.
#include "vtkTangentSpaceFilter.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace
{
/// Reads the fuzz input as a stream of bytes (zeros past the end).
struct Bytes
{
  const uint8_t* Data;
  size_t Size, At = 0;
  uint8_t Next() { return At < Size ? Data[At++] : 0; }
  /// A coordinate: mostly ordinary values, sometimes special ones.
  double Value()
  {
    const uint8_t kind = Next();
    const double small = (Next() - 128) / 16.0;
    switch (kind % 16)
    {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return std::numeric_limits<double>::infinity() * (small < 0 ? -1 : 1);
      case 2:
        return small * 1e30;
      case 3:
        return small * 1e-30;
      case 4:
        return 0.0;
      default:
        return small;
    }
  }
};

void Require(bool ok, const char* what)
{
  if (!ok)
  {
    std::fprintf(stderr, "FUZZ ASSERTION FAILED: %s\n", what);
    std::abort();
  }
}

bool FiniteUnit(vtkDataArray* a)
{
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double v[4];
    a->GetTuple(i, v);
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!std::isfinite(len) || std::abs(len - 1.0) > 1e-5)
    {
      return false;
    }
  }
  return true;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static bool quiet = []
  {
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)quiet;
  Bytes in{ data, size };
  const uint8_t flags = in.Next();
  const int numPoints = 1 + in.Next() % 48;
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->SetDataType(flags & 1 ? VTK_DOUBLE : VTK_FLOAT);
  vtkNew<vtkDoubleArray> uv;
  uv->SetNumberOfComponents(flags & 2 ? 3 : 2);
  uv->SetName("uv");
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetName("InNormals");
  for (int i = 0; i < numPoints; ++i)
  {
    points->InsertNextPoint(in.Value(), in.Value(), in.Value());
    const double t[3] = { in.Value(), in.Value(), 0.0 };
    uv->InsertNextTuple(t);
    normals->InsertNextTuple3(in.Value(), in.Value(), in.Value());
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->SetTCoords(uv);
  if (flags & 4)
  {
    mesh->GetPointData()->SetNormals(normals);
  }
  vtkNew<vtkCellArray> polys, strips, lines;
  const int numCells = in.Next() % 40;
  for (int c = 0; c < numCells; ++c)
  {
    const uint8_t shape = in.Next();
    const int n = shape % 4 == 3 ? 2 : 3 + shape % 5;
    vtkIdType ids[8];
    for (int k = 0; k < n; ++k)
    {
      ids[k] = in.Next() % numPoints;
    }
    (shape % 4 == 3 ? lines : (shape & 64) ? strips : polys)->InsertNextCell(n, ids);
  }
  mesh->SetPolys(polys);
  mesh->SetStrips(strips);
  mesh->SetLines(lines);

  vtkNew<vtkPolyData> before;
  before->DeepCopy(mesh);
  vtkNew<vtkTangentSpaceFilter> filter;
  filter->SetInputData(mesh);
  filter->SetWeighting(in.Next() % 3);
  filter->SetSplitMirroredVertices(flags & 8);
  filter->SetWeldSeams(flags & 16);
  filter->SetTangentsWithHandedness(flags & 32);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* tangents = out->GetPointData()->GetArray("Tangents");
  if (!tangents)
  {
    Require(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0,
            "a failed execution leaves the output empty");
    return 0;
  }
  Require(out->GetNumberOfPoints() >= numPoints, "no input point lost");
  Require(tangents->GetNumberOfTuples() == out->GetNumberOfPoints(), "a tangent per point");
  Require(FiniteUnit(tangents), "finite unit tangents");
  Require(FiniteUnit(out->GetPointData()->GetArray("Binormals")), "finite unit binormals");
  Require(out->GetNumberOfLines() == mesh->GetNumberOfLines(), "lines pass through");
  // The input itself is untouched.
  Require(mesh->GetNumberOfPoints() == before->GetNumberOfPoints() &&
            std::memcmp(mesh->GetPoints()->GetVoidPointer(0),
                        before->GetPoints()->GetVoidPointer(0),
                        before->GetPoints()->GetData()->GetDataSize() *
                          before->GetPoints()->GetData()->GetDataTypeSize()) == 0,
          "input points unchanged");
  return 0;
}
