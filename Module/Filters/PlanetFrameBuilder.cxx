// The frame builder's sums, normals and tangents (PlanetFrameBuilder.h).
//
// Why one file of about 1,300 lines: the scalar path and the four-lane AVX2
// path of each step sit side by side, and the vector path's helpers must be
// inlined into the functions compiled for AVX2 (PLANET_INLINE), which needs
// them in the same translation unit; the file's alignment flags
// (CMakeLists.txt) apply to both paths, and TestTangentFrameBlocks compares
// them to the bit. Split by step, the pairs would be apart and the inlining
// impossible.
#include "PlanetFrameBuilder.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace planetshading
{
namespace
{
std::atomic<int> RequestedLanes(0);

bool HasQuads()
{
#if defined(PLANET_HAS_QUADS)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}
} // namespace

void SetFrameBlockLanes(int lanes)
{
  RequestedLanes = lanes;
}

int FrameBlockLanes()
{
#if defined(PLANET_HAS_PAIRS)
  if (RequestedLanes == 1)
  {
    return 1; // the scalar FrameOf, for the tests
  }
  return RequestedLanes != 2 && HasQuads() ? 4 : 2; // 4 asked for, or the processor's choice
#else
  return 1;
#endif
}

#if defined(PLANET_HAS_PAIRS)
namespace
{
/// A vector type as a value (a vector itself, passed to code compiled for
/// another width, would change the calling convention).
template <typename V>
struct LanesOfType
{
  using Type = V;
};

#if defined(PLANET_HAS_QUADS)
/// fn(LanesOfType<Quad>()) compiled for AVX2 (without FMA, whose fused roundings would
/// change the bits): fn and what it inlines become AVX2 code here. Called
/// only where the processor has AVX2.
template <typename Fn>
__attribute__((target("avx2"))) void OnQuads(const Fn& fn)
{
  fn(LanesOfType<Quad>());
}

/// LaneBits of four lanes in one instruction (vmovmskpd), where the loop
/// over the lanes extracts and tests each one; in code that OnQuads
/// compiles for AVX2 only.
PLANET_INLINE unsigned LaneBits(const MaskOf<Quad>& m)
{
  unsigned bits;
  __asm__("vmovmskpd %1, %0" : "=r"(bits) : "x"(m));
  return bits;
}
#endif
} // namespace
#endif

namespace
{
/// For a whole block (count == kFrameBlock) where the builder computes in
/// vectors (lanes, FrameBlockLanes, above 1): fn(LanesOfType<V>()) for the
/// vector type of that many lanes, and true. Else false, and nothing is
/// done: the caller computes one element at a time. fn must be
/// PLANET_INLINE_LAMBDA: code compiled for AVX2 and the baseline pass vectors
/// in different registers, so nothing that takes or returns them may stay a
/// call.
template <typename Fn>
bool InVectors(int lanes, int count, const Fn& fn)
{
#if defined(PLANET_HAS_PAIRS)
  if (count != kFrameBlock || lanes < 2)
  {
    return false;
  }
#if defined(PLANET_HAS_QUADS)
  if (lanes == 4)
  {
    OnQuads(fn);
    return true;
  }
#endif
  fn(LanesOfType<Pair>());
  return true;
#else
  (void)lanes;
  (void)count;
  (void)fn;
  return false;
#endif
}
} // namespace

// One triangle's frame is a long chain of dependent operations (two square
// roots and three divisions among them), too long for the processor to
// overlap with the next triangle's. FramesOfLanes computes kFrameBlock
// triangles together, two per vector (Pair) or, where the processor has AVX2,
// four (Quad), so the chains of the block run side by side in fewer
// instructions. Ordinary triangles take FrameOf's operations in FrameOf's
// order (GLM's cross and dot written out), so the frames are bit-identical
// (TestTangentFrameBlocks); a triangle that FrameOf's checks might turn away,
// or whose magnitudes need its scaled normalisation, is left to FrameOf.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::FramesOf(vtkIdType first, int count, FrameBlock& frames,
                                               SeamMarks* marks) const
{
  if (InVectors(BlockLanes, count,
                [&](auto lanes) PLANET_INLINE_LAMBDA
                { FramesOfLanes<typename decltype(lanes)::Type>(first, frames, marks); }))
  {
    return;
  }
  for (int i = 0; i < count; ++i)
  {
    frames.Set(i, FrameOf(first + i, true)); // the last, partial block
    if (marks)
    {
      MarkSeams(first, i, *marks);
    }
  }
}

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::MarkSeams(vtkIdType first, int i, SeamMarks& marks) const
{
  const vtkIdType* c = Tris.Corners + 3 * (first + i);
  for (int axis = 0; axis < (Check.InV ? 2 : 1); ++axis)
  {
    const bool wraps = SpansWrapExtent(UV[UVStride * c[0] + axis], UV[UVStride * c[1] + axis],
                                       UV[UVStride * c[2] + axis]);
    marks.Wrapping |= unsigned(wraps) << i;
  }
  for (int k = 0; k < 3; ++k)
  {
    marks.PoleCorners |= unsigned(IsPoleCoordinate(UV[UVStride * c[k] + 1])) << (3 * i + k);
  }
}

#if defined(PLANET_HAS_PAIRS)
namespace
{
/// Coordinate `axis` of corner k of the triangles whose corners start at ca,
/// one triangle per lane.
template <typename V, typename T>
PLANET_INLINE V GatherLanes(const T* base, int stride, const vtkIdType* ca, int k, int axis)
{
  V v;
  for (int j = 0; j < LanesOf<V>(); ++j)
  {
    v[j] = double(base[stride * ca[3 * j + k] + axis]);
  }
  return v;
}

/// The edge from corner 0 to corner k, coordinate `axis`, per lane.
template <typename V, typename T>
PLANET_INLINE V EdgeLanes(const T* base, int stride, const vtkIdType* ca, int k, int axis)
{
  return GatherLanes<V>(base, stride, ca, k, axis) - GatherLanes<V>(base, stride, ca, 0, axis);
}
} // namespace

/// Whether MarkSeams may mark one of the triangles of a vector, whose
/// texture coordinates are u[k] and v[k] at corner k (its wrap test and a
/// wider pole test, in any lane: MarkSeams then marks the block exactly).
template <typename PT, typename UT, typename NT>
template <typename V>
PLANET_INLINE MaskOf<V> TangentSpaceBuilder<PT, UT, NT>::MayMarkSeams(const V* u, const V* v) const
{
  auto wraps = [](const V* x) PLANET_INLINE_LAMBDA
  { return Max(x[0], Max(x[1], x[2])) - Min(x[0], Min(x[1], x[2])) > kWrapExtent; };
  MaskOf<V> any = wraps(u);
  if (Check.InV)
  {
    any |= wraps(v);
  }
  // A corner within kPoleTolerance of v = 0 or 1 is this far from 0.5 at
  // least (a wider test, for fewer operations: MarkSeams tests exactly).
  const V far = Max(Abs(v[0] - 0.5), Max(Abs(v[1] - 0.5), Abs(v[2] - 0.5)));
  return any | (far > 0.5 - 2 * kPoleTolerance);
}

template <typename PT, typename UT, typename NT>
template <typename V>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::FramesOfLanes(vtkIdType first,
                                                                  FrameBlock& frames,
                                                                  SeamMarks* marks) const
{
  using Mask = MaskOf<V>;
  constexpr int L = LanesOf<V>();
  const bool angles =
    Weighting != vtkTangentSpaceFilter::UNIFORM && Weighting != vtkTangentSpaceFilter::AREA;
  constexpr double r2 = kDegenerateRelative * kDegenerateRelative;
  Mask seams = Splat<V>(0.0) != 0.0; // lanes MarkSeams may mark
  for (int i = 0; i < kFrameBlock; i += L)
  {
    // L triangles per vector (PlanetTangentMath.h), triangle i + j in lane
    // j, each lane IEEE arithmetic like the scalar code's.
    const vtkIdType* ca = Tris.Corners + 3 * (first + i);
    auto edge = [&](int k, int axis) PLANET_INLINE_LAMBDA
    { return EdgeLanes<V>(P, 3, ca, k, axis); };
    V tu[3], tv[3];
    for (int k = 0; k < 3; ++k)
    {
      tu[k] = GatherLanes<V>(UV, UVStride, ca, k, 0);
      tv[k] = GatherLanes<V>(UV, UVStride, ca, k, 1);
    }
    if (marks)
    {
      seams |= MayMarkSeams(tu, tv);
    }
    const V ax = edge(1, 0), ay = edge(1, 1), az = edge(1, 2);
    const V bx = edge(2, 0), by = edge(2, 1), bz = edge(2, 2);
    const V ux = tu[1] - tu[0], uy = tv[1] - tv[0], vx = tu[2] - tu[0], vy = tv[2] - tv[0];
    const V cx = ay * bz - by * az, cy = az * bx - bz * ax, cz = ax * by - bx * ay;
    V face = Splat<V>(1.0);
    if (InN)
    {
      // FrameOf's normal sum (n0 + n1) + n2, for each triangle.
      auto normalSum = [&](int axis) PLANET_INLINE_LAMBDA
      {
        return GatherLanes<V>(InN, 3, ca, 0, axis) + GatherLanes<V>(InN, 3, ca, 1, axis) +
          GatherLanes<V>(InN, 3, ca, 2, axis);
      };
      face = normalSum(0) * cx + normalSum(1) * cy + normalSum(2) * cz;
    }
    const V nn = cx * cx + cy * cy + cz * cz;
    const V aa = ax * ax + ay * ay + az * az, bb = bx * bx + by * by + bz * bz;
    const V d = ux * vy - uy * vx;
    const V detScale = Abs(ux * vy) + Abs(uy * vx);
    // Each test fails on NaN and on infinities in the inputs, which FrameOf
    // then reports; an infinite facing is NaN after the subtraction.
    const Mask areaOk = (nn > r2 * (aa * bb)) & (nn < 1e280);
    const Mask detOk = Abs(d) > kDegenerateRelative * detScale;
    const Mask solvable = areaOk & detOk & (face - face == 0.0);
    // The block's time is the latency of three chains (the tangent, the
    // area's square root, the angles), so each starts as soon as its own
    // inputs are there: a division waits only for the test that keeps its
    // divisor nonzero, a square root (of a sum of squares: no exception) for
    // none. Lanes that fail a later test compute what they may; FrameOf
    // takes them over, and the others get FrameOf's values to the bit.
    const V inverse = 1.0 / (detOk ? d : Splat<V>(1.0));
    const V rx = (vy * ax - uy * bx) * inverse, ry = (vy * ay - uy * by) * inverse,
            rz = (vy * az - uy * bz) * inverse;
    const V tt = rx * rx + ry * ry + rz * rz;
    // Finite, and in SafeNormalize's fast range.
    const Mask ok = solvable & (tt > 1e-280) & (tt < 1e280);
    const V len = Sqrt(tt);
    const Mask positive = (d > 0.0) == (face >= 0.0);
    V w0 = Splat<V>(1.0), w1 = w0, w2 = w0;
    V outX = rx, outY = ry, outZ = rz, tanLength = len; // UNIFORM
    if (Weighting != vtkTangentSpaceFilter::UNIFORM)
    {
      // The unit tangent and the area's square root only where they are
      // used: the Uniform weights' chain would wait behind their division
      // and square root.
      const V root = Sqrt(nn);
      const V inverseLength = 1.0 / (ok ? len : Splat<V>(1.0));
      const V unitX = rx * inverseLength, unitY = ry * inverseLength, unitZ = rz * inverseLength;
      if (angles)
      {
        // AnglesFromSinCos's operations, for one corner of each triangle.
        const V dot12 = ax * bx + ay * by + az * bz;
        const V minusDot1 = -(ax * (bx - ax) + ay * (by - ay) + az * (bz - az));
        w0 = CornerAngles(root, dot12, areaOk);
        w1 = CornerAngles(root, minusDot1, areaOk);
        w2 = M_PI - w0 - w1;
        w2 = 0.0 < w2 ? w2 : Splat<V>(0.0); // std::max(0.0, w2)
        outX = unitX;
        outY = unitY;
        outZ = unitZ;
        tanLength = Splat<V>(1.0);
      }
      else // AREA
      {
        tanLength = 0.5 * root;
        outX = unitX * tanLength;
        outY = unitY * tanLength;
        outZ = unitZ * tanLength;
      }
    }
    auto store = [&](double* field, const V& v) PLANET_INLINE_LAMBDA
    { std::memcpy(field + i, &v, sizeof v); };
    store(frames.Tx, outX);
    store(frames.Ty, outY);
    store(frames.Tz, outZ);
    store(frames.TanLength, tanLength);
    store(frames.Nx, cx);
    store(frames.Ny, cy);
    store(frames.Nz, cz);
    store(frames.Weight[0], w0);
    store(frames.Weight[1], w1);
    store(frames.Weight[2], w2);
    store(frames.Sign, positive ? Splat<V>(1.0) : Splat<V>(-1.0));
    for (int j = 0; j < L; ++j)
    {
      frames.State[i + j] = TriangleFrame::USED;
    }
    const unsigned okBits = LaneBits(ok);
    if (okBits != (1u << L) - 1) // FrameOf takes over a lane
    {
      for (int j = 0; j < L; ++j)
      {
        if (!(okBits & (1u << j)))
        {
          frames.Set(i + j, FrameOf(first + i + j, true));
        }
      }
    }
  }
  if (marks && AnyLane(seams))
  {
    for (int i = 0; i < kFrameBlock; ++i) // rare: pole rows, seam columns
    {
      MarkSeams(first, i, *marks);
    }
  }
}

#endif

// A point's normal and final tangent are two chains of a square root and a
// division each, one after the other: TangentsOf runs a block's points side
// by side, like FramesOf, in SafeNormalize's and FinalTangent's operations
// and order; a point outside their fast ranges is left to them.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::TangentsOf(vtkIdType first, int count, dvec3* normals,
                                                 dvec3* tangents) const
{
  if (InVectors(BlockLanes, count,
                [&](auto lanes) PLANET_INLINE_LAMBDA
                { TangentsOfLanes<typename decltype(lanes)::Type>(first, normals, tangents); }))
  {
    return;
  }
  for (int i = 0; i < count; ++i)
  {
    const Frame& f = F[first + i];
    normals[i] = NormalOf(first + i);
    tangents[i] = FinalTangent(f.T, f.TanLength, normals[i]);
  }
}

#if defined(PLANET_HAS_PAIRS)
/// The unit normals of points v0 .. v0 + L - 1 in lanes; `fast` false where
/// SafeNormalize would take its scaled path (NormalOf has it).
template <typename PT, typename UT, typename NT>
template <typename V>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::NormalLanes(vtkIdType v0, V n[3],
                                                                MaskOf<V>& fast) const
{
  fast = Splat<V>(0.0) == 0.0; // every lane
  if (N.size())                // unit normals already
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      n[axis] = MakeLanes<V>([&](int j) PLANET_INLINE_LAMBDA { return N[v0 + j][axis]; });
    }
    return;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    n[axis] = MakeLanes<V>([&](int j) PLANET_INLINE_LAMBDA
                           { return double(InN[3 * SourceOf(v0 + j) + axis]); });
  }
  // SafeNormalize's fast path.
  const V l2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  fast = (l2 > 1e-280) & (l2 < 1e280);
  const V inverse = 1.0 / (fast ? Sqrt(l2) : Splat<V>(1.0));
  for (int axis = 0; axis < 3; ++axis)
  {
    n[axis] = n[axis] * inverse;
  }
}

template <typename PT, typename UT, typename NT>
template <typename V>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::TangentLanes(vtkIdType v0, V n[3], V u[3],
                                                                 MaskOf<V>& fast,
                                                                 MaskOf<V>& kept) const
{
  constexpr double r2 = kParallelRelative * kParallelRelative;
  const Frame* f = &F[v0];
  auto frameLanes = [&](int axis) PLANET_INLINE_LAMBDA
  { return MakeLanes<V>([&](int j) PLANET_INLINE_LAMBDA { return f[j].T[axis]; }); };
  const V tx = frameLanes(0), ty = frameLanes(1), tz = frameLanes(2);
  const V tanLength = MakeLanes<V>([&](int j) PLANET_INLINE_LAMBDA { return f[j].TanLength; });
  NormalLanes(v0, n, fast);
  // FinalTangent: zero where the contributions cancel, or t is parallel to n.
  const V tt = tx * tx + ty * ty + tz * tz;
  fast = fast & (tanLength < 1e140) & (tt > 1e-280);
  const V dn = n[0] * tx + n[1] * ty + n[2] * tz;
  const V px = tx - dn * n[0], py = ty - dn * n[1], pz = tz - dn * n[2];
  const V pp = px * px + py * py + pz * pz;
  kept = (tt > r2 * (tanLength * tanLength)) & (pp > r2 * tt);
  const V inverse = 1.0 / (kept ? Sqrt(pp) : Splat<V>(1.0));
  u[0] = px * inverse;
  u[1] = py * inverse;
  u[2] = pz * inverse;
}

template <typename PT, typename UT, typename NT>
template <typename V>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::TangentsOfLanes(vtkIdType first, dvec3* normals,
                                                                    dvec3* tangents) const
{
  constexpr int L = LanesOf<V>();
  for (int i = 0; i < kFrameBlock; i += L)
  {
    const vtkIdType v0 = first + i;
    V n[3], u[3];
    MaskOf<V> fast, kept;
    TangentLanes(v0, n, u, fast, kept);
    for (int j = 0; j < L; ++j)
    {
      if (!fast[j])
      {
        const Frame& f = F[v0 + j];
        normals[i + j] = NormalOf(v0 + j);
        tangents[i + j] = FinalTangent(f.T, f.TanLength, normals[i + j]);
        continue;
      }
      normals[i + j] = dvec3(n[0][j], n[1][j], n[2][j]);
      tangents[i + j] = kept[j] ? dvec3(u[0][j], u[1][j], u[2][j]) : dvec3(0.0);
    }
  }
}

template <typename PT, typename UT, typename NT>
template <typename V>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::NormalsOfLanes(vtkIdType first,
                                                                   dvec3* normals) const
{
  constexpr int L = LanesOf<V>();
  for (int i = 0; i < kFrameBlock; i += L)
  {
    V n[3];
    MaskOf<V> fast;
    NormalLanes(first + i, n, fast);
    for (int j = 0; j < L; ++j)
    {
      normals[i + j] = fast[j] ? dvec3(n[0][j], n[1][j], n[2][j]) : NormalOf(first + i + j);
    }
  }
}
#endif

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::NormalsOf(vtkIdType first, int count, dvec3* normals) const
{
  if (InVectors(BlockLanes, count,
                [&](auto lanes) PLANET_INLINE_LAMBDA
                { NormalsOfLanes<typename decltype(lanes)::Type>(first, normals); }))
  {
    return;
  }
  for (int i = 0; i < count; ++i)
  {
    normals[i] = NormalOf(first + i);
  }
}

/// FramesOf for one block of SumTrianglesIn: with Quads (code compiled for
/// AVX2), a whole block's FramesOfLanes inlined.
template <typename PT, typename UT, typename NT>
template <bool Quads>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::FramesOfBlock(vtkIdType first, int count,
                                                                  FrameBlock& frames,
                                                                  SeamMarks* marks) const
{
#if defined(PLANET_HAS_QUADS)
  if (Quads && count == kFrameBlock)
  {
    FramesOfLanes<Quad>(first, frames, marks);
    return;
  }
#endif
  FramesOf(first, count, frames, marks);
}

#if defined(PLANET_HAS_QUADS)
namespace
{
/// Each triangle's (T.x, T.y, T.z, TanLength) of a block, four at a time
/// from its fields (4 x 4 transposes): what SumTrianglesIn adds to a corner's
/// record in one vector.
PLANET_INLINE void TransposeContributions(const FrameBlock& frames, Quad* out)
{
  for (int i = 0; i < kFrameBlock; i += 4)
  {
    Quad x, y, z, l;
    std::memcpy(&x, frames.Tx + i, sizeof x);
    std::memcpy(&y, frames.Ty + i, sizeof y);
    std::memcpy(&z, frames.Tz + i, sizeof z);
    std::memcpy(&l, frames.TanLength + i, sizeof l);
    const Quad xy02 = __builtin_shufflevector(x, y, 0, 4, 2, 6); // x0 y0 x2 y2
    const Quad xy13 = __builtin_shufflevector(x, y, 1, 5, 3, 7);
    const Quad zl02 = __builtin_shufflevector(z, l, 0, 4, 2, 6);
    const Quad zl13 = __builtin_shufflevector(z, l, 1, 5, 3, 7);
    out[i] = __builtin_shufflevector(xy02, zl02, 0, 1, 4, 5);
    out[i + 1] = __builtin_shufflevector(xy13, zl13, 0, 1, 4, 5);
    out[i + 2] = __builtin_shufflevector(xy02, zl02, 2, 3, 6, 7);
    out[i + 3] = __builtin_shufflevector(xy13, zl13, 2, 3, 6, 7);
  }
}

/// Adds a triangle's (T.x, T.y, T.z, TanLength) to a point's record of sums
/// in one vector: lane by lane, the additions of the fields one by one.
template <typename Record>
PLANET_INLINE void AddToSums(Record& r, const Quad& add)
{
  Quad sum;
  std::memcpy(&sum, &r.T.x, sizeof sum);
  sum += add;
  std::memcpy(&r.T.x, &sum, sizeof sum);
}

/// Whether one of the n corners from c is a point below `bound` (n a
/// constant: a few vector comparisons).
template <int N>
PLANET_INLINE bool AnyCornerBelow(const vtkIdType* c, vtkIdType bound)
{
  vtkIdType below = 0;
  for (int j = 0; j < N; ++j)
  {
    below |= static_cast<vtkIdType>(c[j] < bound);
  }
  return below != 0;
}

/// The same for the corners of `count` triangles from c.
PLANET_INLINE bool AnyCornerBelow(const vtkIdType* c, int count, vtkIdType bound)
{
  if (count == kFrameBlock)
  {
    return AnyCornerBelow<3 * kFrameBlock>(c, bound);
  }
  for (int j = 0; j < 3 * count; ++j)
  {
    if (c[j] < bound)
    {
      return true;
    }
  }
  return false;
}
} // namespace

/// SumTrianglesIn's additions for a block of the fastest mode (Plain, every
/// corner in the range, no normals summed), with Quads: each used
/// triangle's contribution and handedness go to its three corners, in
/// SumTrianglesIn's order and operations.
template <typename PT, typename UT, typename NT>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::AddPlainBlock(vtkIdType first, int count,
                                                                  const FrameBlock& frames,
                                                                  const Quad* contributions,
                                                                  RangeResult& result)
{
  // The block's signs as floats, all at once: SignSum's addends, and from
  // their sign bits SEEN_POSITIVE or SEEN_NEGATIVE (a used triangle's Sign
  // is 1 or -1).
  static_assert(SEEN_NEGATIVE == SEEN_POSITIVE + 1, "the sign bit selects the SeenSigns bit");
  float signs[kFrameBlock];
  for (int i = 0; i < kFrameBlock; ++i)
  {
    signs[i] = static_cast<float>(frames.Sign[i]);
  }
  Frame* const f = &F[0];
  const vtkIdType* c = Tris.Corners + 3 * first;
  for (int i = 0; i < count; ++i, c += 3)
  {
    if (frames.State[i] != TriangleFrame::USED)
    {
      CountUnused(first + i, frames.State[i], result);
      continue;
    }
    const float handedness = signs[i];
    std::uint32_t signBits;
    std::memcpy(&signBits, &handedness, sizeof signBits);
    const std::uint32_t sign = SEEN_POSITIVE + (signBits >> 31);
    for (int k = 0; k < 3; ++k)
    {
      Frame& fr = f[c[k]];
      fr.Seen |= sign;
      AddToSums(fr, contributions[i]);
      fr.SignSum += handedness;
    }
  }
}
#endif

/// Counts unused triangle t, and lists it (up to a limit) for the repair.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::CountUnused(vtkIdType t, TriangleFrame::Status state,
                                                  RangeResult& result) const
{
  ++result.C.Skipped;
  result.C.NonFinite += state == TriangleFrame::NON_FINITE;
  if (result.Unused.size() < static_cast<std::size_t>(Tris.Count / 16))
  {
    result.Unused.push_back(t);
  }
  else
  {
    result.TooManyUnused = true;
  }
}

/// Adds every triangle's contribution to those of its corners that are
/// points lo .. hi - 1, in triangle order; counts the skipped triangles whose
/// corner 0 is one of them; then, in one pass over those points, whether one
/// is mirrored and which ones the seam weld searches.
template <typename PT, typename UT, typename NT>
typename TangentSpaceBuilder<PT, UT, NT>::RangeResult TangentSpaceBuilder<PT, UT, NT>::SumRange(
  vtkIdType lo, vtkIdType hi)
{
  // The Uniform and Area weights are 1 at every corner, and without the seam
  // weld no edge parity is kept: the fastest mode's loop, compiled apart so
  // that the others' stays as it was.
  const bool unweighted =
    Weighting == vtkTangentSpaceFilter::UNIFORM || Weighting == vtkTangentSpaceFilter::AREA;
  return unweighted && !FindWeldCandidates ? SumTriangles<true>(lo, hi)
                                           : SumTriangles<false>(lo, hi);
}

/// SumTrianglesIn compiled for AVX2 where the processor has it (and the
/// frames are computed four triangles to a vector): the frames' vectors
/// then go straight into the sums, without a call between them.
template <typename PT, typename UT, typename NT>
template <bool Plain>
typename TangentSpaceBuilder<PT, UT, NT>::RangeResult TangentSpaceBuilder<PT, UT, NT>::SumTriangles(
  vtkIdType lo, vtkIdType hi)
{
#if defined(PLANET_HAS_QUADS)
  if (BlockLanes == 4)
  {
    RangeResult result;
    OnQuads([&](auto) PLANET_INLINE_LAMBDA { result = SumTrianglesIn<Plain, true>(lo, hi); });
    return result;
  }
#endif
  return SumTrianglesIn<Plain, false>(lo, hi);
}

/// SumRange's loop. Plain: every weight is 1 (x * 1 is x, to the bit: no
/// product is taken) and no edge parity is kept. Quads: compiled for AVX2,
/// the frames four triangles to a vector (FramesOfLanes inlined), and each
/// triangle's T and TanLength added to a corner's record in one vector.
template <typename PT, typename UT, typename NT>
template <bool Plain, bool Quads>
PLANET_INLINE typename TangentSpaceBuilder<PT, UT, NT>::RangeResult
TangentSpaceBuilder<PT, UT, NT>::SumTrianglesIn(vtkIdType lo, vtkIdType hi)
{
  RangeResult result;
  const bool whole = lo == 0 && hi == NumberOfOutputPoints(); // one thread
  const bool split = !SplitCopy.empty();
  const bool sumNormals = N.size() > 0;
  // One thread without copies adds to every corner of the input's
  // triangles: no corner to look up or test.
  const bool allInside = whole && !split;
  // The fastest mode's blocks (every weight 1, every corner this thread's,
  // no normals summed) go to AddPlainBlock: the same additions without the
  // tests per corner.
  const bool plainBlocks = Quads && Plain && allInside && !sumNormals;
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo);
  FrameBlock frames = {};           // all lanes defined: TransposeContributions reads a whole block
  vtkIdType copies[kFrameBlock][3]; // with copies: the corners' output points
  unsigned inside[kFrameBlock];     // bit k: corner k is in the range
  std::fill(inside, inside + kFrameBlock, 7u);
  vtkIdType scanned = lo; // ScanPoints has seen lo .. scanned - 1
  bool late = false;      // and a triangle has reached one of them since
  for (vtkIdType first = 0; first < Tris.Count; first += kFrameBlock)
  {
    const int count = static_cast<int>(std::min<vtkIdType>(kFrameBlock, Tris.Count - first));
    const vtkIdType(*corners)[3] =
      split ? copies : reinterpret_cast<const vtkIdType(*)[3]>(Tris.Corners + 3 * first);
    unsigned any = allInside;
    for (int i = 0; i < count && !allInside; ++i)
    {
      if (split)
      {
        for (int k = 0; k < 3; ++k)
        {
          copies[i][k] = Corner(first + i, k);
        }
      }
      const vtkIdType* c = corners[i];
      auto in = [&](int k) { return unsigned(static_cast<std::uint64_t>(c[k] - lo) < span) << k; };
      inside[i] = whole ? 7u : in(0) | in(1) | in(2);
      any |= inside[i];
    }
    if (!any)
    {
      continue; // another chunk's triangles
    }
    if (!Check.On)
    {
      FramesOfBlock<Quads>(first, count, frames, nullptr);
    }
    else
    {
      SeamMarks marks;
      FramesOfBlock<Quads>(first, count, frames, &marks);
      if ((marks.Wrapping || marks.PoleCorners) &&
          !ListPoleTriangles(first, marks, inside, count, result))
      {
        SeamStop = true;
      }
      if (SeamStop.load(std::memory_order_relaxed)) // here, or another chunk
      {
        return result;
      }
    }
#if defined(PLANET_HAS_QUADS)
    Quad contributions[kFrameBlock]; // with Quads: each triangle's T and TanLength
    if (Quads)
    {
      TransposeContributions(frames, contributions);
    }
    if (plainBlocks)
    {
      late = late || AnyCornerBelow(Tris.Corners + 3 * first, count, scanned);
      AddPlainBlock(first, count, frames, contributions, result);
    }
#endif
    for (int i = 0; i < count && !plainBlocks; ++i)
    {
      if (!inside[i])
      {
        continue;
      }
      const vtkIdType* c = corners[i];
      const TriangleFrame::Status state = frames.State[i];
      // The corners' tags for the edge parity, which Plain does not keep.
      std::uint32_t tags[3] = { 0u, 0u, 0u };
      for (int k = 0; k < 3 && !Plain; ++k)
      {
        tags[k] = NeighborTag(c[k]);
      }
      const std::uint32_t sign = state != TriangleFrame::USED ? 0
        : frames.Sign[i] > 0                                  ? SEEN_POSITIVE
                                                              : SEEN_NEGATIVE;
      for (int k = 0; k < 3; ++k)
      {
        if (!(inside[i] & (1u << k)))
        {
          continue;
        }
        late = late || c[k] < scanned;
        if (sumNormals)
        {
          N[c[k]] += dvec3(frames.Nx[i], frames.Ny[i], frames.Nz[i]);
        }
        Frame& fr = F[c[k]];
        if (Plain)
        {
          fr.Seen |= sign;
        }
        else // every triangle counts for the edges, used or not
        {
          fr.Seen = (fr.Seen ^ tags[(k + 1) % 3] ^ tags[(k + 2) % 3]) | sign;
        }
#if defined(PLANET_HAS_QUADS)
        if (Quads && sign)
        {
          // The same additions and products, lane by lane.
          AddToSums(fr, Plain ? contributions[i] : frames.Weight[k][i] * contributions[i]);
          fr.SignSum +=
            static_cast<float>(Plain ? frames.Sign[i] : frames.Weight[k][i] * frames.Sign[i]);
          continue;
        }
#endif
        if (Plain && sign)
        {
          fr.T.x += frames.Tx[i];
          fr.T.y += frames.Ty[i];
          fr.T.z += frames.Tz[i];
          fr.TanLength += frames.TanLength[i];
          fr.SignSum += static_cast<float>(frames.Sign[i]);
        }
        else if (sign)
        {
          // dvec3's operations, one coordinate at a time.
          const double w = frames.Weight[k][i];
          fr.T.x += w * frames.Tx[i];
          fr.T.y += w * frames.Ty[i];
          fr.T.z += w * frames.Tz[i];
          fr.TanLength += w * frames.TanLength[i];
          fr.SignSum += static_cast<float>(w * frames.Sign[i]);
        }
      }
      // Each triangle is counted by the chunk that owns its corner 0.
      if ((inside[i] & 1u) && state != TriangleFrame::USED)
      {
        CountUnused(first + i, state, result);
      }
    }
    // The points the triangles have passed by, scanned while their sums are
    // in the cache (on meshes whose triangles come in the order of their
    // points, as most do), kScanStep at a time.
    const vtkIdType behind = std::min(hi, corners[0][0] - kScanLag);
    if (!late && behind > scanned && (behind - scanned >= kScanStep || behind == hi))
    {
      ScanPointsIn<Quads>(scanned, behind, result);
      scanned = behind;
    }
  }
  if (late) // a triangle reached points already scanned: all again
  {
    result.Mirrored = result.UnusableNormal = false;
    result.WeldCandidates.clear();
    scanned = lo;
  }
  ScanPointsIn<Quads>(scanned, hi, result);
  return result;
}

/// ScanPoints for SumTrianglesIn: with Quads and no weld candidates to
/// find, ScanPointsInVectors first, then ScanPoints for the points it left.
template <typename PT, typename UT, typename NT>
template <bool Quads>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::ScanPointsIn(vtkIdType from, vtkIdType to,
                                                                 RangeResult& result) const
{
#if defined(PLANET_HAS_QUADS)
  if (Quads && !FindWeldCandidates && to <= NumInputPoints)
  {
    from = ScanPointsInVectors(from, to, result);
  }
#endif
  ScanPoints(from, to, result);
}

#if defined(PLANET_HAS_QUADS)
/// ScanPoints without weld candidates, for input points, four at a time:
/// whether one is mirrored, and HasDirection's first test of their input
/// normals in lanes (four with a normal outside its range go to ScanPoints).
/// Returns where it stopped: the last few points are ScanPoints' too.
template <typename PT, typename UT, typename NT>
PLANET_INLINE vtkIdType TangentSpaceBuilder<PT, UT, NT>::ScanPointsInVectors(
  vtkIdType from, vtkIdType to, RangeResult& result) const
{
  const Frame* const f = &F[0];
  const NT* const normals = InN;
  std::uint32_t both = 0; // bit 0: both SEEN_SIGNS bits of a point
  vtkIdType v = from;
  for (; v + 4 <= to; v += 4)
  {
    for (int j = 0; j < 4; ++j)
    {
      both |= f[v + j].Seen & (f[v + j].Seen >> 1);
    }
    if (normals)
    {
      auto lanes = [&](int axis) PLANET_INLINE_LAMBDA
      {
        return MakeLanes<Quad>([&](int j) PLANET_INLINE_LAMBDA
                               { return double(normals[3 * (v + j) + axis]); });
      };
      const Quad x = lanes(0), y = lanes(1), z = lanes(2);
      const Quad l2 = x * x + y * y + z * z; // glm::dot's order
      if (LaneBits((l2 > 1e-280) & (l2 < 1e280)) != 15u)
      {
        ScanPoints(v, v + 4, result); // HasDirection's other tests
      }
    }
  }
  static_assert(SEEN_SIGNS == 3, "the mirrored test takes bits 0 and 1");
  result.Mirrored = result.Mirrored || (both & 1u) != 0;
  return v;
}
#endif

/// What SumRange finds for points from .. to - 1 once their sums are
/// complete: whether one is mirrored, which ones the seam weld searches,
/// whether an input normal has no direction.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::ScanPoints(vtkIdType from, vtkIdType to,
                                                 RangeResult& result) const
{
  // The members in locals: the candidates' list is written in the loop, and
  // the compiler would read every member again after each write.
  const Frame* const f = &F[0];
  const NT* const normals = InN;
  const vtkIdType inputPoints = NumInputPoints;
  const vtkIdType* const sources = SplitSource.data(); // SourceOf's
  const bool findCandidates = FindWeldCandidates;
  unsigned mirrored = 0;
  bool unusable = false;
  for (vtkIdType v = from; v < to; ++v)
  {
    const std::uint32_t seen = f[v].Seen;
    mirrored |= (seen & SEEN_SIGNS) == SEEN_SIGNS;
    // A seam's points lie on edges of one triangle (either side of the cut):
    // only points with a nonzero edge parity, and those no used triangle
    // reached (unused, or all their triangles degenerate: welding can give
    // them a tangent), are searched.
    if (findCandidates && ((seen & ~SEEN_SIGNS) != 0 || (seen & SEEN_SIGNS) == 0))
    {
      result.WeldCandidates.push_back(v);
    }
    if (normals)
    {
      // HasDirection, its first test inline: the others only outside its
      // fast range.
      const NT* in = normals + 3 * (v < inputPoints ? v : sources[v - inputPoints]);
      const dvec3 n(in[0], in[1], in[2]);
      const double l2 = glm::dot(n, n);
      if (!(l2 > 1e-280 && l2 < 1e280))
      {
        unusable = unusable || !HasDirection(n);
      }
    }
  }
  result.Mirrored = result.Mirrored || mirrored != 0;
  result.UnusableNormal = result.UnusableNormal || unusable;
}

/// The seam check of one block: false when a triangle wraps (the seams may
/// need cutting); else the triangles with a corner at a pole that the range
/// owns (by corner 0, like the unused ones) are listed, up to a limit.
template <typename PT, typename UT, typename NT>
bool TangentSpaceBuilder<PT, UT, NT>::ListPoleTriangles(vtkIdType first, const SeamMarks& marks,
                                                        const unsigned* inside, int count,
                                                        RangeResult& result) const
{
  if (marks.Wrapping)
  {
    return false;
  }
  for (int i = 0; i < count; ++i)
  {
    const unsigned atPole = (marks.PoleCorners >> (3 * i)) & 7u;
    if (atPole && (inside[i] & 1u))
    {
      const vtkIdType* c = Tris.Corners + 3 * (first + i);
      result.PoleTriangles.push_back(
        { { c[0], c[1], c[2] },
          { double(UV[UVStride * c[0]]), double(UV[UVStride * c[1]]), double(UV[UVStride * c[2]]) },
          atPole });
    }
  }
  // Many points at v = 0 or 1 (a mesh in the texture's edge): cut first.
  return result.PoleTriangles.size() <= static_cast<std::size_t>(Tris.Count / 16);
}

// Each thread owns a contiguous range of points and visits all triangles in
// order, adding only to its own points: every point sums its triangles in
// triangle order whatever the number of threads, so results are bit-identical.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::Accumulate(const SeamCheck& check)
{
  Check = check;
  SeamStop = false;
  const vtkIdType n = NumberOfOutputPoints();
  F = ZeroedArray<Frame>(n);
  Flags = ZeroedArray<std::uint8_t>(n);
  N = InN ? ZeroedArray<dvec3>() : ZeroedArray<dvec3>(n);
  const int chunks = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  std::vector<RangeResult> results(chunks);
  vtkSMPTools::For(0, chunks, 1,
                   [&](vtkIdType chunkBegin, vtkIdType chunkEnd)
                   {
                     for (vtkIdType chunk = chunkBegin; chunk < chunkEnd; ++chunk)
                     {
                       // Each chunk fills its own result: no cache line
                       // that both threads write per triangle.
                       results[chunk] = SumRange(n * chunk / chunks, n * (chunk + 1) / chunks);
                     }
                   });
  if (SeamStop)
  {
    return; // the seams may need cutting: the sums are made again on the cut mesh
  }
  PoleTriangles.clear();
  for (const RangeResult& r : results)
  {
    PoleTriangles.insert(PoleTriangles.end(), r.PoleTriangles.begin(), r.PoleTriangles.end());
  }
  Mirrored = UnusableNormal = false;
  WeldCandidates.clear();
  Unused.clear();
  UnusedComplete = true;
  for (const RangeResult& r : results) // the chunks are in point order
  {
    Mirrored = Mirrored || r.Mirrored;
    UnusableNormal = UnusableNormal || r.UnusableNormal;
    WeldCandidates.insert(WeldCandidates.end(), r.WeldCandidates.begin(), r.WeldCandidates.end());
    Unused.insert(Unused.end(), r.Unused.begin(), r.Unused.end());
    UnusedComplete = UnusedComplete && !r.TooManyUnused;
  }
  UnusedComplete = UnusedComplete && Unused.size() <= static_cast<std::size_t>(Tris.Count / 16);
  // Chunks own triangles by their corner 0, not by position in the list.
  std::sort(Unused.begin(), Unused.end());
  C.Skipped = C.NonFinite = 0;
  for (const RangeResult& r : results)
  {
    C.Skipped += r.C.Skipped;
    C.NonFinite += r.C.NonFinite;
  }
}

/// ComputeTangents' pass for points begin .. end - 1 where the processor has
/// AVX2 and no normals are written: four points at a time, each step in
/// vectors from the frames to the output's floats (TangentLanes' and
/// WritePoint's operations: the same bits). False where it does not apply.
template <typename PT, typename UT, typename NT>
bool TangentSpaceBuilder<PT, UT, NT>::WriteTangentsInVectors(vtkIdType begin, vtkIdType end)
{
#if defined(PLANET_HAS_QUADS)
  if (BlockLanes != 4 || Out.Normals)
  {
    return false;
  }
  OnQuads([&](auto) PLANET_INLINE_LAMBDA { WriteTangentsLanes(begin, end); });
  return true;
#else
  (void)begin;
  (void)end;
  return false;
#endif
}

template <typename PT, typename UT, typename NT>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::WriteTangentsLanes(vtkIdType begin,
                                                                       vtkIdType end)
{
#if defined(PLANET_HAS_QUADS)
  using Mask = MaskOf<Quad>;
  typedef float Floats4v __attribute__((vector_size(16)));
  const int nc = Out.TangentComponents;
  // Points v0 .. v0 + 3 from their lanes to the output.
  auto write = [&](vtkIdType v0, const Quad* n, const Quad* u, const Mask& fast, const Mask& kept)
                 PLANET_INLINE_LAMBDA
  {
    const Frame* f = &F[v0];
    const bool all = LaneBits(fast & kept) == 15u;
    std::uint8_t flags[4];
    for (int j = 0; j < 4; ++j)
    {
      flags[j] = FrameFlags(f[j]);
    }
    if (!all) // a point outside the fast ranges, or without a tangent: one by one
    {
      dvec3 nv[4], t[4];
      for (int j = 0; j < 4; ++j)
      {
        if (fast[j])
        {
          nv[j] = dvec3(n[0][j], n[1][j], n[2][j]);
          t[j] = kept[j] ? dvec3(u[0][j], u[1][j], u[2][j]) : dvec3(0.0);
        }
        else
        {
          nv[j] = NormalOf(v0 + j);
          t[j] = FinalTangent(f[j].T, f[j].TanLength, nv[j]);
        }
      }
      for (int j = 0; j < 4; ++j) // the four frames are read: now their output
      {
        Flags[v0 + j] |= flags[j] | (t[j] == dvec3(0.0) ? TANGENT_MISSING : 0);
        if (!(Flags[v0 + j] & TANGENT_MISSING))
        {
          WriteOutput(v0 + j, t[j], nv[j]);
        }
      }
      return;
    }
    // The output's floats of the four points, lane by lane, then per point.
    const Floats4v fx = __builtin_convertvector(u[0], Floats4v),
                   fy = __builtin_convertvector(u[1], Floats4v),
                   fz = __builtin_convertvector(u[2], Floats4v);
    Floats4v fw;
    for (int j = 0; j < 4; ++j)
    {
      // Handedness(v0 + j), from the flags as they are stored.
      const std::uint8_t pointFlags = Flags[v0 + j] | flags[j];
      Flags[v0 + j] = pointFlags;
      fw[j] = pointFlags & NEGATIVE_HANDEDNESS ? -1.0f : 1.0f;
    }
    auto transpose = [](const Floats4v& a, const Floats4v& b, const Floats4v& c, const Floats4v& d,
                        Floats4v out[4]) PLANET_INLINE_LAMBDA
    {
      const Floats4v ab01 = __builtin_shufflevector(a, b, 0, 4, 1, 5);
      const Floats4v ab23 = __builtin_shufflevector(a, b, 2, 6, 3, 7);
      const Floats4v cd01 = __builtin_shufflevector(c, d, 0, 4, 1, 5);
      const Floats4v cd23 = __builtin_shufflevector(c, d, 2, 6, 3, 7);
      out[0] = __builtin_shufflevector(ab01, cd01, 0, 1, 4, 5);
      out[1] = __builtin_shufflevector(ab01, cd01, 2, 3, 6, 7);
      out[2] = __builtin_shufflevector(ab23, cd23, 0, 1, 4, 5);
      out[3] = __builtin_shufflevector(ab23, cd23, 2, 3, 6, 7);
    };
    Floats4v points[4];
    transpose(fx, fy, fz, fw, points);
    // Copies of constant size: stores, where a size known only at run
    // time is a call to memcpy per point.
    float* to = Tangents + nc * v0;
    for (int j = 0; j < 4; ++j)
    {
      if (nc == 4)
      {
        std::memcpy(to + 4 * j, &points[j], 4 * sizeof(float));
      }
      else
      {
        std::memcpy(to + 3 * j, &points[j], 3 * sizeof(float));
      }
    }
    if (Binormals)
    {
      // From the tangent as the output has it (RoundedToFloat): kept from
      // the optimiser, which would fold the conversion and its inverse.
      Floats4v rx = fx, ry = fy, rz = fz;
      __asm__("" : "+x"(rx), "+x"(ry), "+x"(rz));
      const Quad gx = __builtin_convertvector(rx, Quad), gy = __builtin_convertvector(ry, Quad),
                 gz = __builtin_convertvector(rz, Quad);
      const Quad h = __builtin_convertvector(fw, Quad);
      // glm::cross(n, g), times the handedness.
      const Quad bx = h * (n[1] * gz - gy * n[2]), by = h * (n[2] * gx - gz * n[0]),
                 bz = h * (n[0] * gy - gx * n[1]);
      Floats4v b[4];
      transpose(__builtin_convertvector(bx, Floats4v), __builtin_convertvector(by, Floats4v),
                __builtin_convertvector(bz, Floats4v), Floats4v{}, b);
      float* bto = Binormals + 3 * v0;
      for (int j = 0; j < 4; ++j)
      {
        std::memcpy(bto + 3 * j, &b[j], 3 * sizeof(float));
      }
    }
  };
  // Two groups of four points at a time: the chains of one group's square
  // roots and divisions run beside the other's, not after them.
  vtkIdType v0 = begin;
  for (; v0 + 8 <= end; v0 += 8)
  {
    Quad n[2][3], u[2][3];
    Mask fast[2], kept[2];
    TangentLanes(v0, n[0], u[0], fast[0], kept[0]);
    TangentLanes(v0 + 4, n[1], u[1], fast[1], kept[1]);
    write(v0, n[0], u[0], fast[0], kept[0]);
    write(v0 + 4, n[1], u[1], fast[1], kept[1]);
  }
  for (; v0 < end; ++v0) // the last few
  {
    const Frame& f = F[v0];
    const dvec3 nv = NormalOf(v0);
    const dvec3 t = FinalTangent(f.T, f.TanLength, nv);
    Flags[v0] |= FrameFlags(f) | (t == dvec3(0.0) ? TANGENT_MISSING : 0);
    if (!(Flags[v0] & TANGENT_MISSING))
    {
      WriteOutput(v0, t, nv);
    }
  }
#else
  (void)begin;
  (void)end;
#endif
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
    if (!UnusableNormal) // as the sums found: usually, and N stays empty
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
  // Where F's block was mapped, the tangents (12 or 16 bytes a point) are
  // written over the frames (40), each point's landing only on frames of
  // lower index (RewriteInPlace): no fresh pages are touched for them. So
  // are the binormals where their own block would be fresh pages too: they
  // go over F's end last (WriteFrames). The frames' handedness and whether a
  // used triangle reached them go to Flags.
  Out = out;
  const std::size_t n = static_cast<std::size_t>(NumberOfOutputPoints());
  const int nc = out.TangentComponents;
  InPlace = IsMappedZeroed(&F[0]);
  BinormalsLast = InPlace && out.Binormals && WouldMap(3 * n * sizeof(float));
  if (!InPlace)
  {
    OwnTangents = ZeroedArray<float>(n * nc, true); // every point is written
  }
  Tangents = InPlace ? reinterpret_cast<float*>(&F[0]) : &OwnTangents[0];
  OwnBinormals = ZeroedArray<float>(out.Binormals && !BinormalsLast ? 3 * n : 0, true);
  Binormals = out.Binormals && !BinormalsLast ? &OwnBinormals[0] : nullptr;
  auto pass = [&](vtkIdType begin, vtkIdType end)
  {
    if (WriteTangentsInVectors(begin, end))
    {
      return;
    }
    // By blocks of points, step by step: the square roots and divisions of
    // neighbouring points run side by side, those of four TangentsOf blocks
    // too (one's chains are too short to hide their latency).
    constexpr int kPointBlock = 4 * kFrameBlock;
    dvec3 nv[kPointBlock], t[kPointBlock];
    for (vtkIdType first = begin; first < end; first += kPointBlock)
    {
      const int count = static_cast<int>(std::min<vtkIdType>(kPointBlock, end - first));
      for (int b = 0; b < count; b += kFrameBlock)
      {
        TangentsOf(first + b, std::min(kFrameBlock, count - b), nv + b, t + b);
      }
      for (int i = 0; i < count; ++i)
      {
        Flags[first + i] |= FrameFlags(F[first + i]) | (t[i] == dvec3(0.0) ? TANGENT_MISSING : 0);
      }
      for (int i = 0; i < count; ++i) // the whole block is read: now its output
      {
        if (!(Flags[first + i] & TANGENT_MISSING))
        {
          WriteOutput(first + i, t[i], nv[i]);
        }
      }
    }
  };
  if (InPlace)
  {
    RewriteInPlace(NumberOfOutputPoints(), sizeof(Frame), nc * sizeof(float), pass);
  }
  else
  {
    vtkSMPTools::For(0, NumberOfOutputPoints(), pass);
  }
}

#define PLANET_INSTANTIATE(P, U, N)                                                                \
  template void TangentSpaceBuilder<P, U, N>::FramesOf(vtkIdType, int, FrameBlock&, SeamMarks*)    \
    const;                                                                                         \
  template void TangentSpaceBuilder<P, U, N>::MarkSeams(vtkIdType, int, SeamMarks&) const;         \
  template void TangentSpaceBuilder<P, U, N>::TangentsOf(vtkIdType, int, dvec3*, dvec3*) const;    \
  template void TangentSpaceBuilder<P, U, N>::NormalsOf(vtkIdType, int, dvec3*) const;             \
  template TangentSpaceBuilder<P, U, N>::RangeResult TangentSpaceBuilder<P, U, N>::SumRange(       \
    vtkIdType, vtkIdType);                                                                         \
  template void TangentSpaceBuilder<P, U, N>::Accumulate(const SeamCheck&);                        \
  template void TangentSpaceBuilder<P, U, N>::SumFaceNormals();                                    \
  template void TangentSpaceBuilder<P, U, N>::ComputeNormals();                                    \
  template void TangentSpaceBuilder<P, U, N>::ComputeTangents(const Output&);
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
