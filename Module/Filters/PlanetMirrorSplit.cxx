// Mirrored texture coordinates: a point whose triangles disagree on
// handedness gets one copy per side (PlanetFrameBuilder.h).
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace planetshading
{
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::SplitMirroredPoints()
{
  // Handedness of each face: the sign most of its triangles have.
  std::vector<std::int8_t> triSign(Tris.Count);
  vtkSMPTools::For(0, Tris.Count,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType t = begin; t < end; ++t)
                     {
                       triSign[t] = static_cast<std::int8_t>(FrameOf(t, false).Sign);
                     }
                   });
  std::vector<vtkIdType> balance(Tris.NumberOfFaces, 0);
  for (vtkIdType t = 0; t < Tris.Count; ++t)
  {
    balance[Tris.FaceOf(t)] += triSign[t];
  }
  std::vector<std::int8_t> side(Tris.NumberOfFaces);
  bool anyMirrored = false;
  for (vtkIdType f = 0; f < Tris.NumberOfFaces; ++f)
  {
    side[f] = balance[f] < 0 ? -1 : 1;
    anyMirrored = anyMirrored || balance[f] < 0;
  }
  if (!anyMirrored)
  {
    return;
  }
  std::vector<std::uint8_t> used(NumInputPoints, 0); // bit 0: by a + face, bit 1: by a - face
  for (vtkIdType t = 0; t < Tris.Count; ++t)
  {
    const std::uint8_t bit = side[Tris.FaceOf(t)] < 0 ? 2 : 1;
    for (int k = 0; k < 3; ++k)
    {
      used[Tris.Corners[3 * t + k]] |= bit;
    }
  }
  SplitCopy.assign(NumInputPoints, -1);
  for (vtkIdType v = 0; v < NumInputPoints; ++v)
  {
    if (used[v] == 3)
    {
      SplitCopy[v] = NumInputPoints + static_cast<vtkIdType>(SplitSource.size());
      SplitSource.push_back(v);
    }
  }
  C.Split = static_cast<vtkIdType>(SplitSource.size());
  FaceSide.swap(side);
}

#define PLANET_INSTANTIATE(P, U, N) \
  template void TangentSpaceBuilder<P, U, N>::SplitMirroredPoints();
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
