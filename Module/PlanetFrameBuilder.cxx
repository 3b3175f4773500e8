// The frame builder's sums, normals and tangents (PlanetFrameBuilder.h).
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace planetshading
{
// One triangle's frame is a long chain of dependent operations (two square
// roots and three divisions among them) that the processor cannot overlap
// with the next triangle's: it runs out of room to look ahead first. Here
// each step is a loop over a block of independent triangles instead, so the
// chains of the block run side by side. Ordinary triangles take the same
// operations as FrameOf in the same order, so the frames are bit-identical;
// any triangle that FrameOf's checks might turn away, or whose magnitudes
// need its scaled normalisation, is left to FrameOf itself.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::FramesOf(vtkIdType first, int count,
                                               TriangleFrame* frames) const
{
  dvec3 e1[kFrameBlock], e2[kFrameBlock], n[kFrameBlock], tan[kFrameBlock];
  dvec2 d1[kFrameBlock], d2[kFrameBlock];
  double facing[kFrameBlock], det[kFrameBlock];
  bool plain[kFrameBlock];
  for (int i = 0; i < count; ++i)
  {
    const vtkIdType* c = Tris.Corners + 3 * (first + i);
    const dvec3 p0 = Position(c[0]);
    e1[i] = Position(c[1]) - p0;
    e2[i] = Position(c[2]) - p0;
    const dvec2 t0 = TCoord(c[0]);
    d1[i] = TCoord(c[1]) - t0;
    d2[i] = TCoord(c[2]) - t0;
    facing[i] = InN ? 0.0 : 1.0;
  }
  if (InN)
  {
    for (int i = 0; i < count; ++i)
    {
      const vtkIdType* c = Tris.Corners + 3 * (first + i);
      n[i] = InputNormal(c[0]) + InputNormal(c[1]) + InputNormal(c[2]); // the normals' sum, here
    }
  }
  for (int i = 0; i < count; ++i)
  {
    const dvec3 normalSum = n[i];
    n[i] = glm::cross(e1[i], e2[i]);
    if (InN)
    {
      facing[i] = glm::dot(normalSum, n[i]);
    }
    const double nn = glm::dot(n[i], n[i]);
    det[i] = d1[i].x * d2[i].y - d1[i].y * d2[i].x;
    const double detScale = std::abs(d1[i].x * d2[i].y) + std::abs(d1[i].y * d2[i].x);
    // Each test fails on NaN and on infinities in the inputs, which FrameOf
    // then reports; an infinite facing is NaN after the subtraction.
    plain[i] = nn > kDegenerateRelative * kDegenerateRelative *
          (glm::dot(e1[i], e1[i]) * glm::dot(e2[i], e2[i])) &&
      nn < 1e280 && std::abs(det[i]) > kDegenerateRelative * detScale &&
      facing[i] - facing[i] == 0.0;
  }
  for (int i = 0; i < count; ++i)
  {
    // The division only where it is FrameOf's: no division by zero elsewhere.
    const double inverse = 1.0 / (plain[i] ? det[i] : 1.0);
    tan[i] = (d2[i].y * e1[i] - d1[i].y * e2[i]) * inverse;
    const double tt = glm::dot(tan[i], tan[i]);
    plain[i] = plain[i] && tt > 1e-280 && tt < 1e280; // finite, SafeNormalize's fast range
  }
  for (int i = 0; i < count; ++i)
  {
    TriangleFrame& f = frames[i];
    if (!plain[i])
    {
      f = FrameOf(first + i, true);
      continue;
    }
    f.FaceNormal = n[i];
    f.Sign = (det[i] > 0) == (facing[i] >= 0) ? 1 : -1;
    f.State = TriangleFrame::USED;
    f.CornerWeight[0] = f.CornerWeight[1] = f.CornerWeight[2] = 1.0;
    const double nn = glm::dot(n[i], n[i]);
    switch (Weighting)
    {
      case vtkTangentSpaceFilter::UNIFORM:
        f.TanLength = std::sqrt(glm::dot(tan[i], tan[i]));
        f.T = tan[i];
        break;
      case vtkTangentSpaceFilter::AREA:
        f.TanLength = 0.5 * std::sqrt(nn);
        f.T = SafeNormalize(tan[i]) * f.TanLength;
        break;
      default:
      {
        f.TanLength = 1.0;
        f.T = SafeNormalize(tan[i]);
        const dvec3 e12 = e2[i] - e1[i];
        AnglesFromSinCos(std::sqrt(nn), glm::dot(e1[i], e2[i]), -glm::dot(e1[i], e12),
                         f.CornerWeight);
        f.CornerWeight[2] = std::max(0.0, M_PI - f.CornerWeight[0] - f.CornerWeight[1]);
        break;
      }
    }
  }
}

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
                       TriangleFrame frames[kFrameBlock];
                       for (vtkIdType first = 0; first < Tris.Count; first += kFrameBlock)
                       {
                         const int count =
                           static_cast<int>(std::min<vtkIdType>(kFrameBlock, Tris.Count - first));
                         bool any = false;
                         for (int i = 0; i < count && !any; ++i)
                         {
                           for (int k = 0; k < 3; ++k)
                           {
                             const vtkIdType v = Corner(first + i, k);
                             any = any || (v >= lo && v < hi);
                           }
                         }
                         if (!any)
                         {
                           continue; // another chunk's triangles
                         }
                         FramesOf(first, count, frames);
                         for (int i = 0; i < count; ++i)
                         {
                           const vtkIdType t = first + i;
                           const vtkIdType c[3] = { Corner(t, 0), Corner(t, 1), Corner(t, 2) };
                           const bool in[3] = { c[0] >= lo && c[0] < hi, c[1] >= lo && c[1] < hi,
                                                c[2] >= lo && c[2] < hi };
                           if (!(in[0] || in[1] || in[2]))
                           {
                             continue;
                           }
                           const TriangleFrame& f = frames[i];
                           const std::uint32_t tags[3] = { NeighborTag(c[0]), NeighborTag(c[1]),
                                                           NeighborTag(c[2]) };
                           const std::uint32_t sign = f.State != TriangleFrame::USED ? 0
                             : f.Sign > 0                                            ? SEEN_POSITIVE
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

#define PLANET_INSTANTIATE(P, U, N)                                                                \
  template void TangentSpaceBuilder<P, U, N>::FramesOf(vtkIdType, int, TriangleFrame*) const;      \
  template void TangentSpaceBuilder<P, U, N>::Accumulate();                                        \
  template void TangentSpaceBuilder<P, U, N>::SumFaceNormals();                                    \
  template void TangentSpaceBuilder<P, U, N>::ComputeNormals();                                    \
  template void TangentSpaceBuilder<P, U, N>::ComputeTangents(const Output&);
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
