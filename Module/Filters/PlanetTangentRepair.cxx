// Points left without a tangent take their neighbours' mean tangent on
// their own tangent plane, else a default perpendicular (PlanetFrameBuilder.h).
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace planetshading
{
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::RepairTangents()
{
  const vtkIdType n = NumberOfOutputPoints();
  std::vector<vtkIdType> missing; // in point order: binary search finds a slot
  // The points' flags eight at a time: points to repair are few.
  constexpr std::uint64_t kMissingInAny = 0x0101010101010101ull * TANGENT_MISSING;
  for (vtkIdType first = 0; first < n; first += 8)
  {
    std::uint64_t eight = kMissingInAny;
    if (first + 8 <= n)
    {
      std::memcpy(&eight, &Flags[first], sizeof eight);
    }
    for (vtkIdType v = first; (eight & kMissingInAny) && v < std::min(n, first + 8); ++v)
    {
      if (Flags[v] & TANGENT_MISSING)
      {
        missing.push_back(v);
      }
    }
  }
  if (missing.empty())
  {
    return;
  }
  auto slotOf = [&](vtkIdType v)
  { return std::lower_bound(missing.begin(), missing.end(), v) - missing.begin(); };
  // Every triangle, skipped ones included, links its corners as neighbours.
  // When no point to repair has a used triangle (Seen has no sign: points
  // whose triangles are all degenerate, such as a sphere's poles), all their
  // triangles are among the unused ones the sums listed, and only those are
  // visited, in the same order.
  const bool onlyUnused = UnusedComplete &&
    std::none_of(missing.begin(), missing.end(),
                 [this](vtkIdType v) { return (Flags[v] & REACHED_BY_USED_TRIANGLE) != 0; });
  const vtkIdType visits = onlyUnused ? static_cast<vtkIdType>(Unused.size()) : Tris.Count;
  std::vector<dvec3> fromNeighbors(missing.size(), dvec3(0.0));
  for (vtkIdType i = 0; i < visits; ++i)
  {
    const vtkIdType t = onlyUnused ? Unused[i] : i;
    const vtkIdType c[3] = { Corner(t, 0), Corner(t, 1), Corner(t, 2) };
    if (!((Flags[c[0]] | Flags[c[1]] | Flags[c[2]]) & TANGENT_MISSING))
    {
      continue;
    }
    const dvec3 sum = OutputTangent(c[0]) + OutputTangent(c[1]) + OutputTangent(c[2]);
    for (int k = 0; k < 3; ++k)
    {
      if (Flags[c[k]] & TANGENT_MISSING)
      {
        fromNeighbors[slotOf(c[k])] += sum;
      }
    }
  }
  for (std::size_t i = 0; i < missing.size(); ++i)
  {
    const vtkIdType v = missing[i];
    const dvec3 nv = NormalOf(v);
    dvec3 t = OrthogonalTangent(fromNeighbors[i], nv);
    if (t != dvec3(0.0))
    {
      Flags[v] |= TANGENT_FROM_NEIGHBORS;
      ++C.FromNeighbors;
    }
    else
    {
      t = PerpendicularTo(nv);
      Flags[v] |= TANGENT_DEFAULT;
      ++C.Default;
    }
    WriteOutput(v, t, nv);
  }
}

#define PLANET_INSTANTIATE(P, U, N) template void TangentSpaceBuilder<P, U, N>::RepairTangents();
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
