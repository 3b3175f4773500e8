// The triangles of a vtkPolyData's polygons and strips, for
// vtkTangentSpaceFilter: 3 point ids each and the face each came from; the
// input's own connectivity when it is all triangles (a private unit of the
// module).
#ifndef PlanetTriangleList_h
#define PlanetTriangleList_h

#include "vtkType.h"

#include <vector>

class vtkIdList;
class vtkPoints;
class vtkPolyData;
class vtkPolygon;

namespace planetshading
{
/// The triangles that polys and strips decompose into: 3 point ids each, and
/// the face (poly, then strip) each came from.
struct TriangleList
{
  std::vector<vtkIdType> Own;
  const vtkIdType* Corners = nullptr;
  std::vector<vtkIdType> Face; // empty: triangle i is face i
  vtkIdType Count = 0;
  vtkIdType NumberOfFaces = 0;

  vtkIdType FaceOf(vtkIdType t) const { return Face.empty() ? t : Face[t]; }

  /// `inputConnectivity`: IsInputConnectivity(input) is known to be true (it
  /// scans every cell's size, so it is not asked twice).
  void Build(vtkPolyData* input, bool inputConnectivity = false);
  /// Whether Build takes input's connectivity as it is: triangles only (no
  /// strips), with 64-bit ids.
  static bool IsInputConnectivity(vtkPolyData* input);

private:
  void AppendCell(vtkIdType npts, const vtkIdType* pts, vtkIdType face, bool isStrip,
                  vtkPoints* points, vtkPolygon* polygon, vtkIdList* localTris);
  void Add(vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType face)
  {
    Own.insert(Own.end(), { a, b, c });
    Face.push_back(face);
  }
};
} // namespace planetshading

#endif
