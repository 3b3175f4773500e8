// The frame builder's output (PlanetFrameBuilder.h): the rounds in which
// ComputeTangents writes the tangents over the per-point sums, and the
// arrays handed to the filter.
//
// When the sums' block was mapped (a large mesh, or a process's first
// execution: PlanetZeroedMemory.h), the tangents take no fresh pages: on
// a virtual machine a fresh page can cost more than the maths
// that fills it. They are written over that block as the points are
// computed, each point's landing only on the sums of points of lower index,
// and the block is then cut to them. The binormals, and the tangents of a
// block from malloc (which malloc recycles), get arrays of their own.
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>

namespace planetshading
{
std::vector<std::pair<vtkIdType, vtkIdType>> InPlaceRounds(vtkIdType n, std::size_t from,
                                                           std::size_t to)
{
  constexpr vtkIdType kSerialPoints = 65536;
  std::vector<std::pair<vtkIdType, vtkIdType>> rounds;
  vtkIdType lo = std::min(n, kSerialPoints);
  rounds.emplace_back(0, lo);
  while (lo < n)
  {
    // The largest hi with to * hi <= from * lo; above lo, since to < from
    // and lo >= 65536.
    const vtkIdType hi =
      std::min<vtkIdType>(n, lo * static_cast<vtkIdType>(from) / static_cast<vtkIdType>(to));
    rounds.emplace_back(lo, hi);
    lo = hi;
  }
  return rounds;
}

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::WriteBinormals(float* binormals) const
{
  vtkSMPTools::For(
    0, NumberOfOutputPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      // By blocks of points: the normals' square roots and
      // divisions run side by side.
      dvec3 nv[kFrameBlock];
      for (vtkIdType first = begin; first < end; first += kFrameBlock)
      {
        const int count = static_cast<int>(std::min<vtkIdType>(kFrameBlock, end - first));
        NormalsOf(first, count, nv);
        for (int i = 0; i < count; ++i)
        {
          // Every point has its tangent now, repaired ones too.
          const float* t = Tangents + Out.TangentComponents * (first + i);
          WritePoint(first + i, dvec3(t[0], t[1], t[2]), nv[i], nullptr, binormals, nullptr);
        }
      }
    });
}

template <typename PT, typename UT, typename NT>
typename TangentSpaceBuilder<PT, UT, NT>::Written TangentSpaceBuilder<PT, UT, NT>::WriteFrames()
{
  float* binormals = Binormals ? OwnBinormals.Release() : nullptr;
  if (!InPlace)
  {
    return { OwnTangents.Release(), binormals };
  }
  const std::size_t n = static_cast<std::size_t>(NumberOfOutputPoints());
  const std::size_t tangentBytes =
    std::max<std::size_t>(n, 1) * Out.TangentComponents * sizeof(float);
  void* tail = nullptr;
  if (BinormalsLast)
  {
    // Over the frames' end, beyond the tangents; a block of their own where
    // there is no room (a few points).
    const std::size_t binormalBytes = std::max<std::size_t>(n, 1) * 3 * sizeof(float);
    tail = ZeroedTail(Tangents, tangentBytes, binormalBytes);
    binormals = static_cast<float*>(tail ? tail : AllocateZeroed(binormalBytes));
    WriteBinormals(binormals);
  }
  F.Release(); // its first bytes are the tangents now
  if (tail)
  {
    SplitZeroed(Tangents, tangentBytes, tail);
  }
  else
  {
    ShrinkZeroed(Tangents, tangentBytes);
  }
  return { Tangents, binormals };
}

#define PLANET_INSTANTIATE(P, U, N)                                                                \
  template void TangentSpaceBuilder<P, U, N>::WriteBinormals(float*) const;                        \
  template TangentSpaceBuilder<P, U, N>::Written TangentSpaceBuilder<P, U, N>::WriteFrames();
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
