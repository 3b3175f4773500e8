// vtkTangentSpaceFilter's frame builder: one execution's per-point sums,
// normals, tangents and repairs, for points, texture coordinates and normals
// of value type float or double (a private unit of the module).
//
// The class is declared here with the per-triangle maths and the per-point
// output, which the hot loops inline; its steps are defined by concern in
// PlanetFrameBuilder.cxx (the sums, normals and tangents),
// PlanetMirrorSplit.cxx (points whose triangles disagree on handedness),
// PlanetSeamWeld.cxx (one frame across a seam) and PlanetTangentRepair.cxx
// (points left without a tangent), each instantiated for the eight type
// combinations of PLANET_FOR_EACH_FRAME_BUILDER.
#ifndef PlanetFrameBuilder_h
#define PlanetFrameBuilder_h

#include "PlanetSeamCutter.h"
#include "PlanetTangentMath.h"
#include "PlanetTriangleList.h"
#include "PlanetZeroedMemory.h"

#include "vtkSMPTools.h"
#include "vtkTangentSpaceFilter.h" // for the weighting modes
#include "vtkType.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace planetshading
{
// Relative tolerances: every test compares a quantity with the magnitudes it
// was computed from, so the result does not depend on the mesh's scale.
constexpr double kDegenerateRelative = 1e-10;
// Seam welding: normals within 30 degrees, tangents within 45 degrees.
const double kWeldNormalCos = std::cos(30.0 * M_PI / 180.0);
const double kWeldTangentCos = std::cos(45.0 * M_PI / 180.0);
// Positions closer than this fraction of the bounding-box diagonal coincide.
constexpr double kWeldPositionRelative = 1e-7;

// Per output point flags (Flags): what had to be repaired.
enum RepairFlags : std::uint8_t
{
  NORMAL_REPAIRED = 1,
  TANGENT_FROM_NEIGHBORS = 2,
  TANGENT_DEFAULT = 4,
  // No usable tangent after the sums: to be repaired.
  TANGENT_MISSING = 32,
  // From ComputeTangents on, when the frames are gone: the handedness is
  // negative (Frame::SignSum < 0), a used triangle reached the point
  // (Frame::Seen has a sign).
  NEGATIVE_HANDEDNESS = 64,
  REACHED_BY_USED_TRIANGLE = 128
};

// Signs of the used triangles a point has seen (bits 0-1 of Frame::Seen):
// both = mirrored uv there.
enum SeenSigns : std::uint32_t
{
  SEEN_POSITIVE = 1,
  SEEN_NEGATIVE = 2,
  SEEN_SIGNS = 3
};

/// Bits 2-31 of Frame::Seen are the XOR, over the point's triangles, of the
/// tags of their other two corners. A neighbour joined by an edge of two
/// triangles cancels out, so the parity is nonzero at a point on an edge of
/// one triangle (a boundary, such as either side of a seam). The tag is a
/// bijection of the id's low 30 bits, so two distinct boundary neighbours
/// never cancel (below 2^30 points).
PLANET_INLINE std::uint32_t NeighborTag(vtkIdType id)
{
  return (static_cast<std::uint32_t>(id) * 0x9E3779B1u) << 2;
}

/// What one triangle contributes to its corners.
struct TriangleFrame
{
  enum Status : std::uint8_t
  {
    USED,
    DEGENERATE,
    NON_FINITE
  };
  dvec3 T, FaceNormal; // FaceNormal = E1 x E2 (twice the area)
  double CornerWeight[3];
  double TanLength; // |T| before the corner weights
  int Sign;         // handedness relative to the vertex normals, 0 when not USED
  Status State;
};

/// Triangles whose frames are computed together (FramesOf).
constexpr int kFrameBlock = 8;

/// The frames of a block of kFrameBlock triangles, field by field: FramesOf
/// writes a field of a vector of triangles with one store, where their
/// TriangleFrames took a value out of the vector at a time.
struct FrameBlock
{
  alignas(32) double Tx[kFrameBlock];
  alignas(32) double Ty[kFrameBlock];
  alignas(32) double Tz[kFrameBlock];
  alignas(32) double TanLength[kFrameBlock];
  alignas(32) double Nx[kFrameBlock]; // FaceNormal
  alignas(32) double Ny[kFrameBlock];
  alignas(32) double Nz[kFrameBlock];
  alignas(32) double Weight[3][kFrameBlock]; // CornerWeight
  alignas(32) double Sign[kFrameBlock];      // TriangleFrame::Sign
  TriangleFrame::Status State[kFrameBlock];

  void Set(int i, const TriangleFrame& f)
  {
    Tx[i] = f.T.x;
    Ty[i] = f.T.y;
    Tz[i] = f.T.z;
    TanLength[i] = f.TanLength;
    Nx[i] = f.FaceNormal.x;
    Ny[i] = f.FaceNormal.y;
    Nz[i] = f.FaceNormal.z;
    for (int k = 0; k < 3; ++k)
    {
      Weight[k][i] = f.CornerWeight[k];
    }
    Sign[i] = f.Sign;
    State[i] = f.State;
  }
  /// Frame i as FrameOf gives it (TestTangentFrameBlocks compares the two).
  TriangleFrame Get(int i) const
  {
    return { dvec3(Tx[i], Ty[i], Tz[i]),
             dvec3(Nx[i], Ny[i], Nz[i]),
             { Weight[0][i], Weight[1][i], Weight[2][i] },
             TanLength[i],
             static_cast<int>(Sign[i]),
             State[i] };
  }
};

/// Whether the sums check the seams (when the filter has not cut them: see
/// vtkTangentSpaceFilter::ComputePiece), and in v too.
struct SeamCheck
{
  bool On = false;
  bool InV = false;
};

/// What the seam check finds in one block of FramesOf: bit i of Wrapping,
/// triangle first + i spans more than kWrapExtent in u (or v); bit 3 i + k of
/// PoleCorners, its corner k is at a pole (IsPoleCoordinate).
struct SeamMarks
{
  unsigned Wrapping = 0;
  unsigned PoleCorners = 0;
};

#if defined(PLANET_HAS_PAIRS) && (defined(__x86_64__) || defined(__i386__))
#define PLANET_HAS_QUADS 1 // FramesOf's four-lane AVX2 path, chosen at run time
#endif

/// How many triangles FramesOf puts in one vector: 4 where the processor has
/// AVX2, else 2 (1 without vector extensions). SetFrameBlockLanes(1), (2) or
/// (4) asks for one width (1: FrameOf alone; 4 only where it runs), 0 for the
/// processor's choice: TestTangentFrameBlocks checks the vector paths against
/// FrameOf, block by block and in the whole filter's output.
void SetFrameBlockLanes(int lanes);
int FrameBlockLanes();

/// The rounds of RewriteInPlace for n points whose records of `from` bytes
/// each become records of `to` bytes (to < from): the first, [0, 65536) or
/// less, for one thread, then rounds [lo, hi) with to * hi <= from * lo, so
/// that a round writes only over records that earlier rounds have read.
/// Contiguous, from 0 to n (TestTangentOutputInPlace checks this).
std::vector<std::pair<vtkIdType, vtkIdType>> InPlaceRounds(vtkIdType n, std::size_t from,
                                                           std::size_t to);

/// fn(begin, end) for points 0 .. n - 1 that rewrite, in place, their
/// records of `from` bytes each (point v's at byte from * v) as records of
/// `to` bytes (at to * v, to < from): v's new record lands only on records of
/// points up to v. fn must take its points in order, reading each piece of
/// them before writing it. The first round runs on one thread, each further
/// one on all threads (InPlaceRounds).
template <typename Fn>
void RewriteInPlace(vtkIdType n, std::size_t from, std::size_t to, Fn&& fn)
{
  const auto rounds = InPlaceRounds(n, from, to);
  for (std::size_t r = 0; r < rounds.size(); ++r)
  {
    if (r == 0)
    {
      fn(rounds[r].first, rounds[r].second);
    }
    else
    {
      vtkSMPTools::For(rounds[r].first, rounds[r].second, fn);
    }
  }
}

/// Counts of one execution.
struct Counts
{
  vtkIdType Skipped = 0, NonFinite = 0, FromNeighbors = 0, Default = 0, RepairedNormals = 0,
            Split = 0, Welded = 0;
};

/// One execution, for points, texture coordinates and normals of value types
/// PT, UT and NT (float or double).
template <typename PT, typename UT, typename NT>
class TangentSpaceBuilder
{
public:
  TangentSpaceBuilder(const PT* p, const UT* uv, int uvStride, const NT* normals,
                      vtkIdType numPoints, const TriangleList& tris, int weighting)
    : P(p)
    , UV(uv)
    , UVStride(uvStride)
    , InN(normals)
    , NumInputPoints(numPoints)
    , Tris(tris)
    , Weighting(weighting)
  {
  }

  /// What triangle t contributes to its corners (the tangent and its
  /// weights only `withTangents`).
  TriangleFrame FrameOf(vtkIdType t, bool withTangents) const;
  /// FrameOf(t, true) for triangles first .. first + count - 1 (count at most
  /// kFrameBlock), the same to the bit, a whole block at a time in vectors
  /// (PlanetFrameBuilder.cxx; TestTangentFrameBlocks compares the two).
  void FramesOf(vtkIdType first, int count, FrameBlock& frames, SeamMarks* marks = nullptr) const;

  void SplitMirroredPoints();
  /// Whether the sums find the seam weld's candidates (by default): without
  /// the weld they keep no edge parity (Frame::Seen's bits 2-31 stay 0) and
  /// list no candidate.
  void SetFindWeldCandidates(bool find) { FindWeldCandidates = find; }
  /// The per-point sums. With check.On they stop as soon as a triangle
  /// wraps (StoppedForSeams: the mesh's seams may need cutting, and the sums
  /// are to be made again on the cut mesh), and list the triangles with a
  /// corner at a pole (PoleTrianglesFound, for HasPoleToCut).
  void Accumulate(const SeamCheck& check = SeamCheck());
  bool StoppedForSeams() const { return SeamStop; }
  const std::vector<PoleTriangle>& PoleTrianglesFound() const { return PoleTriangles; }
  /// Whether a point saw triangles of both handednesses (mirrored uv), as of
  /// the last Accumulate.
  bool HasMirroredPoints() const { return Mirrored; }
  void FindCoincidentPoints();
  void WeldNormals();
  void ComputeNormals();
  void WeldTangents();
  /// What the output holds besides the tangents: binormals or not, and
  /// where the normals go (null: not wanted).
  struct Output
  {
    int TangentComponents; // 3, or 4 with the handedness
    bool Binormals;
    float* Normals;
  };
  /// The output of every point that has a tangent (WritePoint's floats);
  /// the others are flagged TANGENT_MISSING for RepairTangents. Where the
  /// sums' block was mapped, the tangents are written over it (the sums are
  /// gone afterwards); else, and for the binormals, into arrays of their own.
  void ComputeTangents(const Output& out);
  void RepairTangents();
  /// The tangents, TangentComponents floats per point, and the binormals (3
  /// per point, null when not wanted), each to be freed with FreeZeroed.
  struct Written
  {
    float* Tangents;
    float* Binormals;
  };
  /// The output as ComputeTangents and RepairTangents wrote it, the sums'
  /// block cut to the tangents where they are over it. The builder's last
  /// step.
  Written WriteFrames();

  vtkIdType NumberOfOutputPoints() const
  {
    return NumInputPoints + static_cast<vtkIdType>(SplitSource.size());
  }
  vtkIdType SourceOf(vtkIdType v) const
  {
    return v < NumInputPoints ? v : SplitSource[v - NumInputPoints];
  }
  bool IsMirroredFace(vtkIdType face) const { return !FaceSide.empty() && FaceSide[face] < 0; }
  vtkIdType CopyOf(vtkIdType v) const { return SplitCopy.empty() ? -1 : SplitCopy[v]; }
  vtkIdType UsedTriangles() const { return Tris.Count - C.Skipped; }
  const Counts& GetCounts() const { return C; }
  vtkIdType CountRepairedNormals() const
  {
    vtkIdType n = 0;
    for (std::size_t v = 0; v < Flags.size(); ++v)
    {
      n += (Flags[v] & NORMAL_REPAIRED) != 0;
    }
    return n;
  }

private:
  dvec3 Position(vtkIdType i) const { return dvec3(P[3 * i], P[3 * i + 1], P[3 * i + 2]); }
  dvec2 TCoord(vtkIdType i) const { return dvec2(UV[UVStride * i], UV[UVStride * i + 1]); }
  dvec3 InputNormal(vtkIdType i) const { return dvec3(InN[3 * i], InN[3 * i + 1], InN[3 * i + 2]); }
  vtkIdType Corner(vtkIdType t, int k) const
  {
    const vtkIdType v = Tris.Corners[3 * t + k];
    if (!SplitCopy.empty() && SplitCopy[v] >= 0 && FaceSide[Tris.FaceOf(t)] < 0)
    {
      return SplitCopy[v];
    }
    return v;
  }
  // A whole block in vectors, two or four triangles per vector.
  template <typename V>
  void FramesOfLanes(vtkIdType first, FrameBlock& frames, SeamMarks* marks) const;
  /// The seam check's marks for triangle first + i.
  void MarkSeams(vtkIdType first, int i, SeamMarks& marks) const;
  template <typename V>
  MaskOf<V> MayMarkSeams(const V* u, const V* v) const;
  /// NormalOf(v) and the FinalTangent of F[v] for points first .. first +
  /// count - 1 (count at most kFrameBlock), the same to the bit, a whole
  /// block at a time in vectors like FramesOf.
  void TangentsOf(vtkIdType first, int count, dvec3* normals, dvec3* tangents) const;
  template <typename V>
  void TangentsOfLanes(vtkIdType first, dvec3* normals, dvec3* tangents) const;
  /// The unit normals n and FinalTangent's unit tangents u of points v0 ..
  /// v0 + L - 1 in lanes: u where `kept` (else the tangent is zero), and
  /// `fast` false where NormalOf and FinalTangent must take a point over.
  template <typename V>
  void TangentLanes(vtkIdType v0, V n[3], V u[3], MaskOf<V>& fast, MaskOf<V>& kept) const;
  /// NormalOf for points first .. first + count - 1 in the same way.
  void NormalsOf(vtkIdType first, int count, dvec3* normals) const;
  template <typename V>
  void NormalsOfLanes(vtkIdType first, dvec3* normals) const;
  template <typename V>
  void NormalLanes(vtkIdType v0, V n[3], MaskOf<V>& fast) const;
  /// What SumRange finds for its points.
  struct RangeResult
  {
    Counts C;
    bool Mirrored = false;
    std::vector<vtkIdType> WeldCandidates; // in point order
    std::vector<vtkIdType> Unused;         // unused triangles, in order (see Unused below)
    bool TooManyUnused = false;
    std::vector<PoleTriangle> PoleTriangles; // the seam check's
    bool UnusableNormal = false;             // an input normal without direction
  };
  bool ListPoleTriangles(vtkIdType first, const SeamMarks& marks, const unsigned* inside, int count,
                         RangeResult& result) const;
  RangeResult SumRange(vtkIdType lo, vtkIdType hi);
  /// SumRange's loop, compiled for AVX2 where the processor has it
  /// (SumTrianglesIn<Plain, true>: the frames' vectors go straight into the
  /// sums).
  template <bool Plain>
  RangeResult SumTriangles(vtkIdType lo, vtkIdType hi);
  template <bool Plain, bool Quads>
  RangeResult SumTrianglesIn(vtkIdType lo, vtkIdType hi);
#if defined(PLANET_HAS_QUADS)
  void AddPlainBlock(vtkIdType first, int count, const FrameBlock& frames,
                     const Quad* contributions, RangeResult& result);
#endif
  void CountUnused(vtkIdType t, TriangleFrame::Status state, RangeResult& result) const;
  template <bool Quads>
  void FramesOfBlock(vtkIdType first, int count, FrameBlock& frames, SeamMarks* marks) const;
  /// ComputeTangents' pass for points begin .. end - 1 in vectors from the
  /// frames to the output's floats, where the processor has AVX2 and no
  /// normals are written (WriteTangentsLanes); false where it does not apply.
  bool WriteTangentsInVectors(vtkIdType begin, vtkIdType end);
  void WriteTangentsLanes(vtkIdType begin, vtkIdType end);
  void ScanPoints(vtkIdType from, vtkIdType to, RangeResult& result) const;
  template <bool Quads>
  void ScanPointsIn(vtkIdType from, vtkIdType to, RangeResult& result) const;
#if defined(PLANET_HAS_QUADS)
  vtkIdType ScanPointsInVectors(vtkIdType from, vtkIdType to, RangeResult& result) const;
#endif
  /// How far behind the first corner of its triangles SumRange takes the
  /// points' sums as complete, and how many it scans at a time.
  static constexpr vtkIdType kScanLag = 8192, kScanStep = 1024;
  void WeightedTangent(TriangleFrame& f, const dvec3& e1, const dvec3& e2, const dvec2& d1,
                       const dvec2& d2, double det, double nn) const;

  const PT* P;
  const UT* UV;
  int UVStride;
  const NT* InN; // null without input normals
  vtkIdType NumInputPoints;
  const TriangleList& Tris;
  int Weighting;
  const int BlockLanes = FrameBlockLanes(); // FramesOf's vector width, chosen once
  SeamCheck Check;
  bool FindWeldCandidates = true;
  std::atomic<bool> SeamStop{ false };
  std::vector<PoleTriangle> PoleTriangles;

  std::vector<std::int8_t> FaceSide;  // per face: -1 mirrored, +1 (only when splitting)
  std::vector<vtkIdType> SplitCopy;   // per input point: its mirrored copy, or -1
  std::vector<vtkIdType> SplitSource; // per copy: the input point it copies
  /// The unit normal of output point v (the input's, or the repaired one).
  dvec3 NormalOf(vtkIdType v) const
  {
    return N.size() ? N[v] : SafeNormalize(InputNormal(SourceOf(v)));
  }
  void SumFaceNormals();
  /// Point v's tangent as the output has it (in floats), zero while it is
  /// missing: what RepairTangents takes from the neighbours.
  dvec3 OutputTangent(vtkIdType v) const
  {
    if (Flags[v] & TANGENT_MISSING)
    {
      return dvec3(0.0);
    }
    const float* t = Tangents + Out.TangentComponents * v;
    return dvec3(t[0], t[1], t[2]);
  }
  double Handedness(vtkIdType v) const
  {
    return Flags[v] & NEGATIVE_HANDEDNESS ? -1.0 : 1.0;
  }
  /// Point v's output tangent t, Out.TangentComponents floats, at `to`.
  void WriteTangent(vtkIdType v, const dvec3& t, float* to) const
  {
    to[0] = static_cast<float>(t.x);
    to[1] = static_cast<float>(t.y);
    to[2] = static_cast<float>(t.z);
    if (Out.TangentComponents == 4)
    {
      to[3] = static_cast<float>(Handedness(v));
    }
  }
  /// Point v's frame into those arrays (any may be null: not written).
  void WritePoint(vtkIdType v, const dvec3& t, const dvec3& nv, float* tangents, float* binormals,
                  float* normals) const
  {
    if (tangents)
    {
      WriteTangent(v, t, tangents + Out.TangentComponents * v);
    }
    if (binormals)
    {
      // From the tangent as the output has it, as WriteBinormals does.
      const dvec3 tf(RoundedToFloat(t.x), RoundedToFloat(t.y), RoundedToFloat(t.z));
      const dvec3 b = Handedness(v) * glm::cross(nv, tf);
      binormals[3 * v] = static_cast<float>(b.x);
      binormals[3 * v + 1] = static_cast<float>(b.y);
      binormals[3 * v + 2] = static_cast<float>(b.z);
    }
    if (normals)
    {
      normals[3 * v] = static_cast<float>(nv.x);
      normals[3 * v + 1] = static_cast<float>(nv.y);
      normals[3 * v + 2] = static_cast<float>(nv.z);
    }
  }
  /// WritePoint into the output, as ComputeTangents and RepairTangents
  /// compute the points.
  void WriteOutput(vtkIdType v, const dvec3& t, const dvec3& nv)
  {
    WritePoint(v, t, nv, Tangents, Binormals, Out.Normals);
  }
  /// Every point's binormal from its output tangent, when they come last.
  void WriteBinormals(float* binormals) const;

  // Per output point: the weighted tangent sum (where the block was mapped,
  // the output tangents are written over it later). 40 bytes: these arrays
  // are larger than the caches, and on a virtual machine zeroing fresh pages
  // costs as much as the maths.
  struct Frame
  {
    dvec3 T;
    double TanLength;   // sum of |contribution|: detects cancellation
    float SignSum;      // handedness of the triangles, weighted
    std::uint32_t Seen; // SeenSigns and the edge parity (NeighborTag), next
                        // to the sums: the triangle loop writes one cache
                        // line per corner
  };
  ZeroedArray<Frame> F;
  /// What a point's frame says for Flags once the sums are complete (and
  /// before the tangents go over it): its handedness, whether a used
  /// triangle reached it.
  static std::uint8_t FrameFlags(const Frame& f)
  {
    return static_cast<std::uint8_t>((f.SignSum < 0 ? NEGATIVE_HANDEDNESS : 0) |
                                     ((f.Seen & SEEN_SIGNS) != 0 ? REACHED_BY_USED_TRIANGLE : 0));
  }
  // The output, from ComputeTangents on: the tangents over F's block
  // (InPlace, a mapped block: no fresh pages for them) or in an array of
  // their own, the binormals in theirs.
  Output Out{ 3, false, nullptr };
  bool InPlace = false;
  bool BinormalsLast = false; // written by WriteFrames over F's end
  ZeroedArray<float> OwnTangents, OwnBinormals;
  float* Tangents = nullptr;
  float* Binormals = nullptr; // null without binormals
  // Per output point: face-normal sums, then unit normals. Empty while the
  // input's normals are all usable (NormalOf reads them directly).
  ZeroedArray<dvec3> N;
  ZeroedArray<std::uint8_t> Flags;
  std::vector<std::vector<vtkIdType>> Coincident; // groups of >= 2 points
  bool Mirrored = false;
  bool UnusableNormal = false; // an input normal without direction (last Accumulate)
  // The points the seam weld searches (FindCoincidentPoints), found by the sums.
  std::vector<vtkIdType> WeldCandidates;
  // The triangles that are not USED, in triangle order, unless there are more
  // than a sixteenth of all (UnusedComplete false): RepairTangents visits only
  // these when no point it repairs has a used triangle.
  std::vector<vtkIdType> Unused;
  bool UnusedComplete = false;
  Counts C;
};

template <typename PT, typename UT, typename NT>
PLANET_INLINE TriangleFrame TangentSpaceBuilder<PT, UT, NT>::FrameOf(vtkIdType t,
                                                                     bool withTangents) const
{
  TriangleFrame f{ dvec3(0.0), dvec3(0.0), { 1.0, 1.0, 1.0 }, 0.0, 0, TriangleFrame::NON_FINITE };
  const vtkIdType* c = Tris.Corners + 3 * t;
  const dvec3 p0 = Position(c[0]), p1 = Position(c[1]), p2 = Position(c[2]);
  const dvec2 t0 = TCoord(c[0]), t1 = TCoord(c[1]), t2 = TCoord(c[2]);
  // x - x is 0 for finite x and NaN for NaN or Inf: one test for all inputs.
  const dvec3 pz = (p0 - p0) + (p1 - p1) + (p2 - p2);
  const dvec2 tz = (t0 - t0) + (t1 - t1) + (t2 - t2);
  if (!std::isfinite(pz.x + pz.y + pz.z + tz.x + tz.y))
  {
    return f;
  }
  const dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const dvec3 n = glm::cross(e1, e2);
  if (!IsFinite(n))
  {
    return f; // finite coordinates near DBL_MAX can still overflow
  }
  double facing = 1.0;
  if (InN)
  {
    const dvec3 normalSum = InputNormal(c[0]) + InputNormal(c[1]) + InputNormal(c[2]);
    if (!IsFinite(normalSum))
    {
      return f;
    }
    facing = glm::dot(normalSum, n);
  }
  f.State = TriangleFrame::DEGENERATE;
  // |n| > r |e1| |e2|, squared: no square root for the Uniform weights.
  const double nn = glm::dot(n, n);
  if (!(nn > kDegenerateRelative * kDegenerateRelative * (glm::dot(e1, e1) * glm::dot(e2, e2))))
  {
    return f; // zero area: collinear or repeated points
  }
  f.FaceNormal = n;
  const dvec2 d1 = t1 - t0, d2 = t2 - t0;
  const double det = d1.x * d2.y - d1.y * d2.x;
  const double detScale = std::abs(d1.x * d2.y) + std::abs(d1.y * d2.x);
  if (!(std::abs(det) > kDegenerateRelative * detScale))
  {
    return f; // collinear or repeated uv
  }
  // T x B = (E1 x E2) / det: the frame is mirrored relative to the winding when
  // det < 0, and relative to the vertex normals when they point the other way.
  f.Sign = (det > 0) == (facing >= 0) ? 1 : -1;
  f.State = TriangleFrame::USED;
  if (!withTangents)
  {
    return f;
  }
  WeightedTangent(f, e1, e2, d1, d2, det, nn);
  return f;
}

/// The triangle's tangent with its weights (f is USED), or NON_FINITE when
/// the tangent overflows.
template <typename PT, typename UT, typename NT>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::WeightedTangent(
  TriangleFrame& f, const dvec3& e1, const dvec3& e2, const dvec2& d1, const dvec2& d2, double det,
  double nn) const
{
  // Only T is summed: the binormal's direction follows from N, T and the
  // handedness (Sign), so B = (d1.x E2 - d2.x E1) / det is never formed.
  dvec3 tan = (d2.y * e1 - d1.y * e2) * (1.0 / det);
  if (!IsFinite(tan))
  {
    f.State = TriangleFrame::NON_FINITE;
    f.Sign = 0;
    return;
  }
  switch (Weighting)
  {
    case vtkTangentSpaceFilter::UNIFORM:
      f.TanLength = std::sqrt(glm::dot(tan, tan));
      break;
    case vtkTangentSpaceFilter::AREA:
      f.TanLength = 0.5 * std::sqrt(nn);
      tan = SafeNormalize(tan) * f.TanLength;
      break;
    default:
    {
      const double area2 = std::sqrt(nn);
      tan = SafeNormalize(tan);
      f.TanLength = 1.0;
      // The angle between edges a and b is atan2(|a x b|, a.b), and |a x b| is
      // twice the area for every pair of the triangle's edges.
      // The third angle is what the other two leave of pi.
      const dvec3 e12 = e2 - e1;
      AnglesFromSinCos(area2, glm::dot(e1, e2), -glm::dot(e1, e12), f.CornerWeight);
      f.CornerWeight[2] = std::max(0.0, M_PI - f.CornerWeight[0] - f.CornerWeight[1]);
      break;
    }
  }
  f.T = tan;
}

/// The builders the filter uses: X(points, texture coordinates, normals).
#define PLANET_FOR_EACH_FRAME_BUILDER(X)                                                           \
  X(float, float, float)                                                                           \
  X(float, float, double)                                                                          \
  X(float, double, float)                                                                          \
  X(float, double, double)                                                                         \
  X(double, float, float)                                                                          \
  X(double, float, double)                                                                         \
  X(double, double, float)                                                                         \
  X(double, double, double)
} // namespace planetshading

#endif
