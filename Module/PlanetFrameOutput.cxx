// The frame builder's output: every point's tangent, handedness, binormal and
// normal as floats (PlanetFrameBuilder.h).
//
// When the unit tangents' block was mapped (a large mesh, or a process's
// first execution: PlanetZeroedMemory.h), the two largest output arrays take
// no fresh pages: on this project's virtual machines a fresh page costs more
// than the maths that fills it. They are written over that block, which held
// the per-point sums, then the unit tangents (24 bytes a point,
// ComputeTangents), and the block is cut into them:
// - The binormals (12 bytes a point) go to the block's end, beyond the
//   tangents, and become a block of their own.
// - Then the float tangents (12 or 16 bytes) go over the first unit tangents,
//   each point's landing only on points of lower index (RewriteInPlace).
// A block from malloc stays the builder's, for malloc to recycle: the output
// gets blocks of its own.
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstring>

namespace planetshading
{
namespace
{
// Points whose float tangents are built in a buffer on the stack, then copied
// over their unit tangents in one go.
constexpr vtkIdType kOutputPiece = 512;
} // namespace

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
void TangentSpaceBuilder<PT, UT, NT>::WriteBinormalsAndNormals(float* binormals) const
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
          WritePoint(first + i, UnitTangent(first + i), nv[i], nullptr, binormals, Out.Normals);
        }
      }
    });
}

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::WriteTangents()
{
  const int nc = Out.TangentComponents;
  RewriteInPlace(NumberOfOutputPoints(), sizeof(dvec3), nc * sizeof(float),
                 [&](vtkIdType begin, vtkIdType end)
                 {
                   float piece[kOutputPiece * 4];
                   for (vtkIdType first = begin; first < end; first += kOutputPiece)
                   {
                     const vtkIdType count = std::min(kOutputPiece, end - first);
                     for (vtkIdType i = 0; i < count; ++i)
                     {
                       WriteTangent(first + i, UnitTangent(first + i), piece + nc * i);
                     }
                     // The whole piece is read: now over its unit tangents.
                     std::memcpy(UnitTangents + first * nc * sizeof(float), piece,
                                 count * nc * sizeof(float));
                   }
                 });
}

template <typename PT, typename UT, typename NT>
typename TangentSpaceBuilder<PT, UT, NT>::Written TangentSpaceBuilder<PT, UT, NT>::WriteFrames()
{
  if (!InPlace)
  {
    return { DirectTangents.Release(), Out.Binormals ? DirectBinormals.Release() : nullptr };
  }
  const std::size_t n = static_cast<std::size_t>(NumberOfOutputPoints());
  const std::size_t binormalBytes = std::max<std::size_t>(n, 1) * 3 * sizeof(float);
  const std::size_t tangentBytes =
    std::max<std::size_t>(n, 1) * Out.TangentComponents * sizeof(float);
  void* tail = Out.Binormals ? ZeroedTail(UnitTangents, n * sizeof(dvec3), binormalBytes) : nullptr;
  auto* binormals =
    static_cast<float*>(tail ? tail : (Out.Binormals ? AllocateZeroed(binormalBytes) : nullptr));
  if (binormals || Out.Normals)
  {
    WriteBinormalsAndNormals(binormals);
  }
  WriteTangents();
  char* tangents = UnitTangents;
  F.Release(); // its bytes are the output's now
  UnitTangents = nullptr;
  if (tail)
  {
    SplitZeroed(tangents, tangentBytes, tail);
    return { reinterpret_cast<float*>(tangents), binormals };
  }
  ShrinkZeroed(tangents, tangentBytes);
  return { reinterpret_cast<float*>(tangents), binormals };
}

#define PLANET_INSTANTIATE(P, U, N)                                                                \
  template void TangentSpaceBuilder<P, U, N>::WriteBinormalsAndNormals(float*) const;              \
  template void TangentSpaceBuilder<P, U, N>::WriteTangents();                                     \
  template TangentSpaceBuilder<P, U, N>::Written TangentSpaceBuilder<P, U, N>::WriteFrames();
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
