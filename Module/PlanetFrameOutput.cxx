// The frame builder's output: every point's tangent, handedness, binormal and
// normal as floats (PlanetFrameBuilder.h).
//
// The tangents are written over the per-point sums (Frame, 40 bytes a point),
// whose buffer then becomes the output array: a point's 12 or 16 bytes of
// tangent land on frames of lower index, which have been read by then, so no
// fresh pages are touched for the largest output array. (On this project's
// virtual machines a fresh page costs more than the maths that fills it.)
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstring>

namespace planetshading
{
namespace
{
// Points written together: their tangents are built in a buffer on the stack,
// then copied over the frames in one go.
constexpr vtkIdType kOutputPiece = 512;
// The first points are written by one thread, piece after piece; from there
// on, rounds of points [lo, 2 lo) on all threads (below).
constexpr vtkIdType kSerialPoints = 65536;
} // namespace

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::WritePoints(vtkIdType begin, vtkIdType end, const Output& out,
                                                  char* tangents) const
{
  const int nc = out.TangentComponents;
  float piece[kOutputPiece * 4];
  for (vtkIdType first = begin; first < end; first += kOutputPiece)
  {
    const vtkIdType count = std::min(kOutputPiece, end - first);
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType v = first + i;
      const dvec3 t = F[v].T;
      // Handedness: the weighted vote of the triangles' signs (one sign after
      // splitting mirrored points).
      const double w = F[v].SignSum < 0 ? -1.0 : 1.0;
      float* tangent = piece + nc * i;
      tangent[0] = static_cast<float>(t.x);
      tangent[1] = static_cast<float>(t.y);
      tangent[2] = static_cast<float>(t.z);
      if (nc == 4)
      {
        tangent[3] = static_cast<float>(w);
      }
      if (!out.Binormals && !out.Normals)
      {
        continue;
      }
      const dvec3 nv = NormalOf(v);
      if (out.Binormals)
      {
        const dvec3 b = w * glm::cross(nv, t);
        out.Binormals[3 * v] = static_cast<float>(b.x);
        out.Binormals[3 * v + 1] = static_cast<float>(b.y);
        out.Binormals[3 * v + 2] = static_cast<float>(b.z);
      }
      if (out.Normals)
      {
        out.Normals[3 * v] = static_cast<float>(nv.x);
        out.Normals[3 * v + 1] = static_cast<float>(nv.y);
        out.Normals[3 * v + 2] = static_cast<float>(nv.z);
      }
    }
    // Over frames first * nc / 10 onwards, all of lower index than `first`
    // (or in this piece, read above): memcpy, since the bytes change type.
    std::memcpy(tangents + first * nc * sizeof(float), piece, count * nc * sizeof(float));
  }
}

template <typename PT, typename UT, typename NT>
float* TangentSpaceBuilder<PT, UT, NT>::WriteFrames(const Output& out)
{
  const vtkIdType n = NumberOfOutputPoints();
  char* tangents = reinterpret_cast<char*>(&F[0]);
  // Point v's tangent ends before byte 16 (v + 1), and the frames of a round
  // [lo, 2 lo) start at byte 40 lo: the threads of a round overwrite only
  // frames that earlier rounds have read.
  const vtkIdType serial = std::min(n, kSerialPoints);
  WritePoints(0, serial, out, tangents);
  for (vtkIdType lo = serial; lo < n; lo *= 2)
  {
    vtkSMPTools::For(lo, std::min(n, 2 * lo),
                     [&](vtkIdType begin, vtkIdType end)
                     { WritePoints(begin, end, out, tangents); });
  }
  static_assert(sizeof(Frame) >= 2 * 4 * sizeof(float), "a round's tangents would overrun it");
  F.Release();
  const std::size_t bytes = std::max<std::size_t>(n, 1) * out.TangentComponents * sizeof(float);
  return static_cast<float*>(ShrinkZeroed(tangents, bytes));
}

#define PLANET_INSTANTIATE(P, U, N)                                                                \
  template void TangentSpaceBuilder<P, U, N>::WritePoints(vtkIdType, vtkIdType, const Output&,     \
                                                          char*) const;                            \
  template float* TangentSpaceBuilder<P, U, N>::WriteFrames(const Output&);
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
