// Periodic seams and shared poles of a mesh's texture coordinates, cut before
// vtkTangentSpaceFilter computes frames (a private unit of the module).
//
// A sphere mapped by longitude (vtkTextureMapToSphere with PreventSeam off,
// icospheres and loaded planet models) has a column of triangles whose u runs
// from about 1 back to about 0: interpolated, they sweep the whole texture
// backwards, and their uv orientation is the opposite of every other
// triangle's, so they look mirrored. Such a cell is recognised by both signs:
// a u (or v) extent of more than half the texture, and a uv orientation
// turned over once per wrapped axis against the mesh's majority, which
// shifting its low corners by one period turns right. Those corners get copies with u + 1 (point
// data copied), which makes the texture and the frames continuous; the filter's seam welding then
// gives both sides one frame. A plane whose single quad spans the whole
// texture keeps its orientation and is left alone.
//
// Poles: a point with v = 0 or 1 shared by a fan of polygons has no meaningful
// u. Each of those polygons gets its own copy, with u the mean of its other
// corners' (the polygon's mid-longitude), so the texture does not pinch into a
// fan. Triangle strips are not cut (they are counted).
#ifndef PlanetSeamCutter_h
#define PlanetSeamCutter_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace planetshading
{
/// A texture coordinate v this close to 0 or 1 is at a pole.
constexpr double kPoleTolerance = 1e-9;
/// A polygon whose u (or v) spans more than this may cross a periodic seam.
constexpr double kWrapExtent = 0.5;

struct SeamCounts
{
  vtkIdType SeamCells = 0;  ///< polygons that crossed a periodic seam
  vtkIdType SeamPoints = 0; ///< points added to cut the seams
  vtkIdType PolePoints = 0; ///< points added so each pole polygon has its own
  vtkIdType SeamStrips = 0; ///< triangle strips that cross a seam (not cut)
};

/**
 * The input with its periodic seams cut (in u; in v too when `inV`) and its
 * shared pole points split; the input itself when there is nothing to cut.
 * Needs 2- or 3-component point texture coordinates.
 */
vtkSmartPointer<vtkPolyData> CutPeriodicSeams(vtkPolyData* input, bool inV, SeamCounts& counts);

/**
 * What CutPeriodicSeams cuts: polygons wider than kWrapExtent in u (or in v
 * when `inV`), and points at a pole (IsPoleCoordinate) that three polygons
 * or more share, whose other corners go more than half way round in u. For a
 * mesh of triangles only, vtkTangentSpaceFilter's sums check the first on
 * the way and list the triangles with a corner at a pole, and the mesh is cut
 * only when they find a wide triangle or HasPoleToCut.
 */
template <typename T>
bool SpansWrapExtent(T a, T b, T c)
{
  // The cutter's extent, max - min, in its order of operations.
  const double x = a, y = b, z = c;
  return std::max(x, std::max(y, z)) - std::min(x, std::min(y, z)) > kWrapExtent;
}
template <typename T>
bool IsPoleCoordinate(T v)
{
  return std::abs(double(v)) < kPoleTolerance || std::abs(double(v) - 1.0) < kPoleTolerance;
}

/// A triangle with a corner at a pole, as the sums saw it: its point ids,
/// their u, and which corners are at a pole (bit k: IsPoleCoordinate of
/// corner k's v). Kept from the sums because on a sphere these triangles are
/// spread over the whole mesh: reading their coordinates again missed the
/// cache on nearly every one.
struct PoleTriangle
{
  vtkIdType Corners[3];
  double U[3];
  unsigned AtPole;
};

/// Whether CutPeriodicSeams would give pole points of their own to some of
/// `poleTriangles`, every triangle of a mesh of triangles that has a corner
/// at a pole, in any order.
bool HasPoleToCut(const std::vector<PoleTriangle>& poleTriangles);
} // namespace planetshading

#endif
