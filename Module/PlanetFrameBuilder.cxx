// The frame builder's sums, normals and tangents (PlanetFrameBuilder.h).
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace planetshading
{
namespace
{
/// One value per triangle of a block (FramesOf).
using Lanes = double[kFrameBlock];

} // namespace

// One triangle's frame is a long chain of dependent operations (two square
// roots and three divisions among them); done one triangle at a time it took
// about 400 instructions. FramesOfBlock computes kFrameBlock triangles
// together: their coordinates gathered one component per array, then two
// triangles per vector (Pair), the chains of the block side by side.
// Ordinary triangles take FrameOf's operations in FrameOf's order (GLM's
// cross and dot written out), so the frames are bit-identical; a triangle
// that FrameOf's checks might turn away, or whose magnitudes need its scaled
// normalisation, is left to FrameOf.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::FramesOf(vtkIdType first, int count,
                                               TriangleFrame* frames) const
{
#if defined(PLANET_HAS_PAIRS)
  if (count == kFrameBlock)
  {
    FramesOfBlock(first, frames);
    return;
  }
#endif
  for (int i = 0; i < count; ++i)
  {
    frames[i] = FrameOf(first + i, true); // the last, partial block
  }
}

#if defined(PLANET_HAS_PAIRS)
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::FramesOfBlock(vtkIdType first, TriangleFrame* frames) const
{
  Lanes e1x, e1y, e1z, e2x, e2y, e2z, d1x, d1y, d2x, d2y, sx, sy, sz;
  for (int i = 0; i < kFrameBlock; ++i)
  {
    const vtkIdType* c = Tris.Corners + 3 * (first + i);
    const PT* p0 = P + 3 * c[0];
    const PT* p1 = P + 3 * c[1];
    const PT* p2 = P + 3 * c[2];
    e1x[i] = double(p1[0]) - double(p0[0]);
    e1y[i] = double(p1[1]) - double(p0[1]);
    e1z[i] = double(p1[2]) - double(p0[2]);
    e2x[i] = double(p2[0]) - double(p0[0]);
    e2y[i] = double(p2[1]) - double(p0[1]);
    e2z[i] = double(p2[2]) - double(p0[2]);
    const UT* t0 = UV + UVStride * c[0];
    const UT* t1 = UV + UVStride * c[1];
    const UT* t2 = UV + UVStride * c[2];
    d1x[i] = double(t1[0]) - double(t0[0]);
    d1y[i] = double(t1[1]) - double(t0[1]);
    d2x[i] = double(t2[0]) - double(t0[0]);
    d2y[i] = double(t2[1]) - double(t0[1]);
  }
  if (InN)
  {
    for (int i = 0; i < kFrameBlock; ++i)
    {
      const vtkIdType* c = Tris.Corners + 3 * (first + i);
      const dvec3 sum = InputNormal(c[0]) + InputNormal(c[1]) + InputNormal(c[2]);
      sx[i] = sum.x;
      sy[i] = sum.y;
      sz[i] = sum.z;
    }
  }
  Lanes nx, ny, nz, facing, det, tx, ty, tz, length, inverseLength, area2, w0, w1;
  bool plain[kFrameBlock];
  const bool angles =
    Weighting != vtkTangentSpaceFilter::UNIFORM && Weighting != vtkTangentSpaceFilter::AREA;
  constexpr double r2 = kDegenerateRelative * kDegenerateRelative;
  for (int i = 0; i < kFrameBlock; i += 2)
  {
    // Two triangles per vector (PlanetTangentMath.h), each lane IEEE
    // arithmetic like the scalar code's.
    const Pair ax = Load(e1x + i), ay = Load(e1y + i), az = Load(e1z + i);
    const Pair bx = Load(e2x + i), by = Load(e2y + i), bz = Load(e2z + i);
    const Pair ux = Load(d1x + i), uy = Load(d1y + i), vx = Load(d2x + i), vy = Load(d2y + i);
    const Pair cx = ay * bz - by * az, cy = az * bx - bz * ax, cz = ax * by - bx * ay;
    const Pair face =
      InN ? Load(sx + i) * cx + Load(sy + i) * cy + Load(sz + i) * cz : Pair{ 1, 1 };
    const Pair nn = cx * cx + cy * cy + cz * cz;
    const Pair aa = ax * ax + ay * ay + az * az, bb = bx * bx + by * by + bz * bz;
    const Pair d = ux * vy - uy * vx;
    const Pair detScale = Abs(ux * vy) + Abs(uy * vx);
    // Each test fails on NaN and on infinities in the inputs, which FrameOf
    // then reports; an infinite facing is NaN after the subtraction.
    const PairMask solvable = (nn > r2 * (aa * bb)) & (nn < 1e280) &
      (Abs(d) > kDegenerateRelative * detScale) & (face - face == 0.0);
    // The division only where it is FrameOf's: no division by zero elsewhere.
    const Pair inverse = 1.0 / (solvable ? d : Pair{ 1, 1 });
    const Pair rx = (vy * ax - uy * bx) * inverse, ry = (vy * ay - uy * by) * inverse,
               rz = (vy * az - uy * bz) * inverse;
    const Pair tt = rx * rx + ry * ry + rz * rz;
    // Finite, and in SafeNormalize's fast range.
    const PairMask ok = solvable & (tt > 1e-280) & (tt < 1e280);
    const Pair len = Sqrt(ok ? tt : Pair{ 1, 1 });
    const Pair root = Sqrt(ok ? nn : Pair{ 1, 1 });
    Store(nx + i, cx);
    Store(ny + i, cy);
    Store(nz + i, cz);
    Store(facing + i, face);
    Store(det + i, d);
    Store(tx + i, rx);
    Store(ty + i, ry);
    Store(tz + i, rz);
    Store(length + i, len);
    Store(inverseLength + i, 1.0 / len); // SafeNormalize's
    Store(area2 + i, root);
    plain[i] = ok[0] != 0;
    plain[i + 1] = ok[1] != 0;
    if (angles)
    {
      // AnglesFromSinCos's operations, for one corner of two triangles.
      const Pair dot12 = ax * bx + ay * by + az * bz;
      const Pair minusDot1 = -(ax * (bx - ax) + ay * (by - ay) + az * (bz - az));
      Store(w0 + i, CornerAngles(root, dot12, ok));
      Store(w1 + i, CornerAngles(root, minusDot1, ok));
    }
  }
  for (int i = 0; i < kFrameBlock; ++i)
  {
    TriangleFrame& f = frames[i];
    if (!plain[i])
    {
      f = FrameOf(first + i, true);
      continue;
    }
    f.FaceNormal = dvec3(nx[i], ny[i], nz[i]);
    f.Sign = (det[i] > 0) == (facing[i] >= 0) ? 1 : -1;
    f.State = TriangleFrame::USED;
    const dvec3 t(tx[i], ty[i], tz[i]);
    if (angles)
    {
      f.T = t * inverseLength[i];
      f.TanLength = 1.0;
      f.CornerWeight[0] = w0[i];
      f.CornerWeight[1] = w1[i];
      f.CornerWeight[2] = std::max(0.0, M_PI - w0[i] - w1[i]);
    }
    else
    {
      const bool uniform = Weighting == vtkTangentSpaceFilter::UNIFORM;
      f.TanLength = uniform ? length[i] : 0.5 * area2[i];
      f.T = uniform ? t : t * inverseLength[i] * f.TanLength;
      f.CornerWeight[0] = f.CornerWeight[1] = f.CornerWeight[2] = 1.0;
    }
  }
}

#endif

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
  // Blocks of points, step by step, as in FramesOf: independent square roots
  // and divisions side by side.
  vtkSMPTools::For(0, NumberOfOutputPoints(),
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     dvec3 nv[kFrameBlock];
                     for (vtkIdType first = begin; first < end; first += kFrameBlock)
                     {
                       const int count =
                         static_cast<int>(std::min<vtkIdType>(kFrameBlock, end - first));
                       for (int i = 0; i < count; ++i)
                       {
                         nv[i] = NormalOf(first + i);
                       }
                       for (int i = 0; i < count; ++i)
                       {
                         Frame& f = F[first + i];
                         f.T = FinalTangent(f.T, f.TanLength, nv[i]);
                       }
                       for (int i = 0; i < count; ++i)
                       {
                         const vtkIdType v = first + i;
                         if (F[v].T == dvec3(0.0))
                         {
                           Flags[v] |= TANGENT_MISSING;
                         }
                         else
                         {
                           WritePoint(v, nv[i], out);
                         }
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
