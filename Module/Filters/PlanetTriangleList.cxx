#include "PlanetTriangleList.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"

namespace planetshading
{
bool TriangleList::IsInputConnectivity(vtkPolyData* input)
{
  vtkCellArray* polys = input->GetPolys();
  return input->GetNumberOfStrips() == 0 && polys->GetNumberOfCells() > 0 &&
    polys->IsStorage64Bit() && polys->IsHomogeneous() == 3 &&
    sizeof(vtkIdType) == sizeof(vtkTypeInt64);
}

void TriangleList::Build(vtkPolyData* input, bool inputConnectivity)
{
  vtkCellArray* polys = input->GetPolys();
  NumberOfFaces = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  if (inputConnectivity || IsInputConnectivity(input)) // all triangles, 64-bit: as it is
  {
    Corners = reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
    Count = polys->GetNumberOfCells();
    return;
  }
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> localTris;
  Own.reserve(
    3 * (polys->GetNumberOfConnectivityIds() + input->GetStrips()->GetNumberOfConnectivityIds()));
  vtkIdType face = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkCellArray* cells : { polys, input->GetStrips() })
  {
    const bool isStrip = cells == input->GetStrips();
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++face)
    {
      it->GetCurrentCell(npts, pts);
      AppendCell(npts, pts, face, isStrip, input->GetPoints(), polygon, localTris);
    }
  }
  Corners = Own.data();
  Count = static_cast<vtkIdType>(Face.size());
}

/// Polygons are ear-cut (concave ones too); when ear cutting fails on a
/// degenerate polygon a fan is used, whose degenerate triangles the maths skips.
void TriangleList::AppendCell(vtkIdType npts, const vtkIdType* pts, vtkIdType face, bool isStrip,
                              vtkPoints* points, vtkPolygon* polygon, vtkIdList* localTris)
{
  if (npts < 3)
  {
    return;
  }
  if (isStrip)
  {
    for (vtkIdType i = 0; i + 2 < npts; ++i)
    {
      // Every second strip triangle has the opposite winding.
      if (i % 2 == 0)
      {
        Add(pts[i], pts[i + 1], pts[i + 2], face);
      }
      else
      {
        Add(pts[i + 1], pts[i], pts[i + 2], face);
      }
    }
    return;
  }
  if (npts == 3)
  {
    Add(pts[0], pts[1], pts[2], face);
    return;
  }
  polygon->PointIds->SetNumberOfIds(npts);
  polygon->Points->SetNumberOfPoints(npts);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    polygon->PointIds->SetId(i, i);
    polygon->Points->SetPoint(i, points->GetPoint(pts[i]));
  }
  localTris->Reset();
  if (polygon->Triangulate(localTris) && localTris->GetNumberOfIds() == 3 * (npts - 2))
  {
    for (vtkIdType i = 0; i < localTris->GetNumberOfIds(); i += 3)
    {
      Add(pts[localTris->GetId(i)], pts[localTris->GetId(i + 1)], pts[localTris->GetId(i + 2)],
          face);
    }
    return;
  }
  for (vtkIdType i = 1; i + 1 < npts; ++i)
  {
    Add(pts[0], pts[i], pts[i + 1], face);
  }
}
} // namespace planetshading
