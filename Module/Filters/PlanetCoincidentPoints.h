// Points that share a position, for vtkTangentSpaceFilter's seam welding (a
// private unit of the module).
//
// Positions are quantised on a grid of `relativeCell` times the bounding-box
// diagonal, whose origin is offset by an irrational fraction of a cell so that
// symmetric coordinates such as 0 do not sit on cell boundaries; points in the
// same cell coincide. Equal cells are found with an open-addressing hash table
// filled in point order, so the groups are the same whatever the number of
// threads. Compared with vtkStaticPointLocator::MergePoints in TangentBenchmark
// (docs/benchmarks.md).
#ifndef PlanetCoincidentPoints_h
#define PlanetCoincidentPoints_h

#include "vtkType.h"

#include <vector>

namespace planetshading
{
/**
 * The groups (of two or more, each in point order, ordered by their first
 * point) of coincident points among `numInput` points at `xyz` (3 values each)
 * followed by copies: point numInput + i is at the position of point
 * copies[i]. Points with a NaN or Inf coordinate coincide with nothing.
 * `among`, when given, restricts the search to those points (ascending ids);
 * the grid still fits the bounding box of all input points, so the groups
 * are those of the whole search restricted to them. Instantiated for float
 * and double positions.
 */
template <typename PT>
std::vector<std::vector<vtkIdType>> FindCoincidentPoints(
  const PT* xyz, vtkIdType numInput, const std::vector<vtkIdType>& copies, double relativeCell,
  const std::vector<vtkIdType>* among = nullptr);
} // namespace planetshading

#endif
