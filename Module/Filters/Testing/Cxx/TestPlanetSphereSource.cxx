// vtkPlanetSphereSource: every point on the sphere with its texture
// coordinates (u from +x, v from the south pole) and outward normal, the
// triangles turning outward; in pieces (3, one ghost level) the owned cells
// add up to the whole sphere's, and vtkTangentSpaceFilter's frames on the
// owned points equal those of one piece (within 1e-6).
#include "vtkPlanetSphereSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTangentSpaceFilter.h"
#include "vtkTriangle.h"

#include <cmath>
#include <iostream>
#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <tuple>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

using Key = std::tuple<long, long, long, long, long>;

/// A point's place and texture coordinates, rounded: the same in every piece.
Key KeyOf(vtkPolyData* mesh, vtkIdType p)
{
  double x[3], t[2];
  mesh->GetPoint(p, x);
  mesh->GetPointData()->GetTCoords()->GetTuple(p, t);
  auto r = [](double v) { return std::lround(v * 1e6); };
  return Key(r(x[0]), r(x[1]), r(x[2]), r(t[0]), r(t[1]));
}
} // namespace

int TestPlanetSphereSource(int, char*[])
{
  vtkNew<vtkPlanetSphereSource> sphere;
  sphere->SetResolution(16);
  sphere->SetRadius(2.0);
  sphere->Update();
  vtkPolyData* whole = sphere->GetOutput();
  double worst = 0.0, worstNormal = 0.0;
  for (vtkIdType p = 0; p < whole->GetNumberOfPoints(); ++p)
  {
    double x[3], t[2], n[3];
    whole->GetPoint(p, x);
    whole->GetPointData()->GetTCoords()->GetTuple(p, t);
    whole->GetPointData()->GetNormals()->GetTuple(p, n);
    const double lat = (t[1] - 0.5) * M_PI, lon = t[0] * 2.0 * M_PI;
    const double d[3] = { std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat) };
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(x[k] - 2.0 * d[k]));
      worstNormal = std::max(worstNormal, std::abs(n[k] - d[k]));
    }
  }
  Expect(worst < 1e-6 && worstNormal < 1e-6,
    "every point at its texture coordinates' place on the sphere, with its normal");
  int inward = 0;
  for (vtkIdType c = 0; c < whole->GetNumberOfCells(); ++c)
  {
    double normal[3], centre[3] = { 0, 0, 0 };
    vtkTriangle::ComputeNormal(whole->GetPoints(), 3, whole->GetCell(c)->GetPointIds()->GetPointer(0), normal);
    for (int v = 0; v < 3; ++v)
    {
      double x[3];
      whole->GetPoint(whole->GetCell(c)->GetPointId(v), x);
      for (int k = 0; k < 3; ++k)
      {
        centre[k] += x[k] / 3;
      }
    }
    inward += normal[0] * centre[0] + normal[1] * centre[1] + normal[2] * centre[2] <= 0;
  }
  Expect(whole->GetNumberOfCells() == 2 * 32 * 16 - 2 * 32 && inward == 0,
    "2N x N quads as triangles, one per quad at the poles, all turning outward (" +
      std::to_string(whole->GetNumberOfCells()) + " cells, " + std::to_string(inward) + " inward)");

  // One piece's frames, then three pieces with a ghost level.
  vtkNew<vtkTangentSpaceFilter> serial;
  serial->SetInputConnection(sphere->GetOutputPort());
  serial->Update();
  std::map<Key, std::array<double, 3>> reference;
  vtkPolyData* one = serial->GetOutput();
  for (vtkIdType p = 0; p < one->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> t;
    one->GetPointData()->GetArray("Tangents")->GetTuple(p, t.data());
    reference[KeyOf(one, p)] = t;
  }
  vtkIdType owned = 0;
  double worstFrame = 0.0;
  for (int piece = 0; piece < 3; ++piece)
  {
    vtkNew<vtkPlanetSphereSource> part;
    part->SetResolution(16);
    part->SetRadius(2.0);
    vtkNew<vtkTangentSpaceFilter> frames;
    frames->SetInputConnection(part->GetOutputPort());
    frames->UpdatePiece(piece, 3, 1);
    vtkPolyData* out = frames->GetOutput();
    vtkDataArray* cellGhosts = out->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    vtkDataArray* pointGhosts = out->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      owned += !cellGhosts || cellGhosts->GetTuple1(c) == 0;
    }
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      if (pointGhosts && pointGhosts->GetTuple1(p) != 0)
      {
        continue;
      }
      const auto found = reference.find(KeyOf(out, p));
      double t[3];
      out->GetPointData()->GetArray("Tangents")->GetTuple(p, t);
      worstFrame = found == reference.end() ? 1.0
                                            : std::max({ worstFrame, std::abs(t[0] - found->second[0]),
                                                         std::abs(t[1] - found->second[1]),
                                                         std::abs(t[2] - found->second[2]) });
    }
  }
  Expect(owned == whole->GetNumberOfCells(), "three pieces own the whole sphere's cells, once each (" +
      std::to_string(owned) + ")");
  Expect(worstFrame <= 1e-6, "the pieces' frames on their own points equal one piece's (largest difference " +
      std::to_string(worstFrame) + ")");
  return failures == 0 ? 0 : 1;
}
