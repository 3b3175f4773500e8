// The frame builder's sums, normals and tangents (PlanetFrameBuilder.h).
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace planetshading
{
// Each thread owns a contiguous range of points and visits all triangles in
// order, adding only to its own points: every point sums its triangles in
// triangle order whatever the number of threads, so results are bit-identical.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::Accumulate()
{
  const vtkIdType n = NumberOfOutputPoints();
  F = ZeroedArray<Frame>(n);
  Flags = ZeroedArray<std::uint8_t>(n);
  N = InN ? ZeroedArray<dvec3>() : ZeroedArray<dvec3>(n);
  const bool sumNormals = N.size() > 0;
  const int chunks = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  std::vector<Counts> chunkCounts(chunks);
  vtkSMPTools::For(0, chunks, 1,
                   [&](vtkIdType chunkBegin, vtkIdType chunkEnd)
                   {
                     for (vtkIdType chunk = chunkBegin; chunk < chunkEnd; ++chunk)
                     {
                       const vtkIdType lo = n * chunk / chunks, hi = n * (chunk + 1) / chunks;
                       // Counted locally: the chunks' counts share a cache line.
                       Counts counts;
                       for (vtkIdType t = 0; t < Tris.Count; ++t)
                       {
                         const vtkIdType c[3] = { Corner(t, 0), Corner(t, 1), Corner(t, 2) };
                         const bool in[3] = { c[0] >= lo && c[0] < hi, c[1] >= lo && c[1] < hi,
                                              c[2] >= lo && c[2] < hi };
                         if (!(in[0] || in[1] || in[2]))
                         {
                           continue;
                         }
                         const TriangleFrame f = FrameOf(t, true);
                         const std::uint32_t tags[3] = { NeighborTag(c[0]), NeighborTag(c[1]),
                                                         NeighborTag(c[2]) };
                         const std::uint32_t sign = f.State != TriangleFrame::USED ? 0
                           : f.Sign > 0                                           ? SEEN_POSITIVE
                                                                                  : SEEN_NEGATIVE;
                         for (int k = 0; k < 3; ++k)
                         {
                           if (!in[k])
                           {
                             continue;
                           }
                           if (sumNormals)
                           {
                             N[c[k]] += f.FaceNormal;
                           }
                           Frame& fr = F[c[k]];
                           // Every triangle counts for the edges, used or not.
                           fr.Seen = (fr.Seen ^ tags[(k + 1) % 3] ^ tags[(k + 2) % 3]) | sign;
                           if (sign)
                           {
                             const double w = f.CornerWeight[k];
                             fr.T += w * f.T;
                             fr.TanLength += w * f.TanLength;
                             fr.SignSum += static_cast<float>(w * f.Sign);
                           }
                         }
                         // Each triangle is counted by the chunk that owns its corner 0.
                         if (in[0])
                         {
                           counts.Skipped += f.State != TriangleFrame::USED;
                           counts.NonFinite += f.State == TriangleFrame::NON_FINITE;
                         }
                       }
                       chunkCounts[chunk] = counts;
                     }
                   });
  C.Skipped = C.NonFinite = 0;
  for (const Counts& counts : chunkCounts)
  {
    C.Skipped += counts.Skipped;
    C.NonFinite += counts.NonFinite;
  }
}

/// Face-normal sums for every point (the rare case of unusable input normals).
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::SumFaceNormals()
{
  N = ZeroedArray<dvec3>(NumberOfOutputPoints());
  for (vtkIdType t = 0; t < Tris.Count; ++t)
  {
    const dvec3 faceNormal = FrameOf(t, false).FaceNormal;
    for (int k = 0; k < 3; ++k)
    {
      N[Corner(t, k)] += faceNormal;
    }
  }
}

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::ComputeNormals()
{
  const vtkIdType n = NumberOfOutputPoints();
  if (InN)
  {
    // Usually every input normal is usable and N stays empty.
    std::atomic<bool> anyUnusable(false);
    vtkSMPTools::For(0, n,
                     [&](vtkIdType begin, vtkIdType end)
                     {
                       for (vtkIdType v = begin; v < end; ++v)
                       {
                         if (!HasDirection(InputNormal(SourceOf(v))))
                         {
                           anyUnusable = true;
                           return;
                         }
                       }
                     });
    if (!anyUnusable)
    {
      return;
    }
    SumFaceNormals();
  }
  vtkSMPTools::For(0, n,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType v = begin; v < end; ++v)
                     {
                       dvec3 nv = InN ? SafeNormalize(InputNormal(SourceOf(v))) : dvec3(0.0);
                       if (nv == dvec3(0.0))
                       {
                         nv = SafeNormalize(N[v]); // from the faces
                         if (InN || nv == dvec3(0.0))
                         {
                           Flags[v] |= NORMAL_REPAIRED;
                         }
                       }
                       // No face to take a normal from (all its triangles collapsed).
                       N[v] = nv == dvec3(0.0) ? dvec3(0, 0, 1) : nv;
                     }
                   });
}

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::ComputeTangents(const Output& out)
{
  // One pass per point: the unit tangent, and the output of every point
  // that has one (the others are written by RepairTangents).
  vtkSMPTools::For(0, NumberOfOutputPoints(),
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType v = begin; v < end; ++v)
                     {
                       const dvec3 nv = NormalOf(v);
                       F[v].T = FinalTangent(F[v].T, F[v].TanLength, nv);
                       if (F[v].T == dvec3(0.0))
                       {
                         Flags[v] |= TANGENT_MISSING;
                       }
                       else
                       {
                         WritePoint(v, nv, out);
                       }
                     }
                   });
}

#define PLANET_INSTANTIATE(P, U, N) \
  template void TangentSpaceBuilder<P, U, N>::Accumulate(); \
  template void TangentSpaceBuilder<P, U, N>::SumFaceNormals(); \
  template void TangentSpaceBuilder<P, U, N>::ComputeNormals(); \
  template void TangentSpaceBuilder<P, U, N>::ComputeTangents(const Output&);
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
