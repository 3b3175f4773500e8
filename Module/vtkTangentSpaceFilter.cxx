#include "vtkTangentSpaceFilter.h"

#include "PlanetCoincidentPoints.h"
#include "PlanetSeamCutter.h"
#include "PlanetTangentMath.h"
#include "PlanetTriangleList.h"
#include "PlanetZeroedMemory.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTangentSpaceFilter);

namespace
{
using namespace planetshading; // the filter's private units
using glm::dvec2;
using glm::dvec3;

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
  TANGENT_MISSING = 32
};

// Signs of the used triangles a point has seen (Frame::Seen): both = mirrored
// uv there.
enum SeenSigns : std::uint32_t
{
  SEEN_POSITIVE = 1,
  SEEN_NEGATIVE = 2
};

/// Float or double AOS array, or a double copy of any other array.
vtkSmartPointer<vtkDataArray> AsReal(vtkDataArray* a)
{
  if (!a || vtkFloatArray::SafeDownCast(a) || vtkDoubleArray::SafeDownCast(a))
  {
    return a;
  }
  auto copy = vtkSmartPointer<vtkDoubleArray>::New();
  copy->DeepCopy(a);
  return copy;
}

/// Calls f with the typed pointer of a float or double array (float* null
/// for no array).
template <typename F>
void WithRealPointer(vtkDataArray* a, F&& f)
{
  if (auto* d = vtkDoubleArray::SafeDownCast(a))
  {
    f(static_cast<const double*>(d->GetPointer(0)));
  }
  else if (auto* fl = vtkFloatArray::SafeDownCast(a))
  {
    f(static_cast<const float*>(fl->GetPointer(0)));
  }
  else
  {
    f(static_cast<const float*>(nullptr));
  }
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

  void SplitMirroredPoints();
  void Accumulate();
  bool HasMirroredPoints() const
  {
    for (std::size_t v = 0; v < F.size(); ++v)
    {
      if (F[v].Seen == (SEEN_POSITIVE | SEEN_NEGATIVE))
      {
        return true;
      }
    }
    return false;
  }
  void FindCoincidentPoints();
  void WeldNormals();
  void ComputeNormals();
  void WeldTangents();
  /// Where the frames go: Binormals and Normals may be null (not wanted).
  struct Output
  {
    float* Tangents;
    int TangentComponents;
    float* Binormals;
    float* Normals;
  };
  void ComputeTangents(const Output& out);
  void RepairTangents(const Output& out);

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
  TriangleFrame FrameOf(vtkIdType t, bool withTangents) const;
  void WeightedTangent(TriangleFrame& f, const dvec3& e1, const dvec3& e2, const dvec2& d1,
                       const dvec2& d2, double det, double nn) const;

  const PT* P;
  const UT* UV;
  int UVStride;
  const NT* InN; // null without input normals
  vtkIdType NumInputPoints;
  const TriangleList& Tris;
  int Weighting;

  std::vector<std::int8_t> FaceSide;  // per face: -1 mirrored, +1 (only when splitting)
  std::vector<vtkIdType> SplitCopy;   // per input point: its mirrored copy, or -1
  std::vector<vtkIdType> SplitSource; // per copy: the input point it copies
  /// The unit normal of output point v (the input's, or the repaired one).
  dvec3 NormalOf(vtkIdType v) const
  {
    return N.size() ? N[v] : SafeNormalize(InputNormal(SourceOf(v)));
  }
  void SumFaceNormals();
  void WritePoint(vtkIdType v, const dvec3& nv, const Output& out) const;

  // Per output point: the weighted tangent sum, later the unit tangent. 40
  // bytes: these arrays are larger than the caches, and on a virtual machine
  // zeroing fresh pages costs as much as the maths.
  struct Frame
  {
    dvec3 T;
    double TanLength;   // sum of |contribution|: detects cancellation
    float SignSum;      // handedness of the triangles, weighted
    std::uint32_t Seen; // SeenSigns, next to the sums: the triangle loop
                        // writes one cache line per corner
  };
  ZeroedArray<Frame> F;
  // Per output point: face-normal sums, then unit normals. Empty while the
  // input's normals are all usable (NormalOf reads them directly).
  ZeroedArray<dvec3> N;
  ZeroedArray<std::uint8_t> Flags;
  std::vector<std::vector<vtkIdType>> Coincident; // groups of >= 2 points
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
      f.CornerWeight[0] = AngleFromSinCos(area2, glm::dot(e1, e2));
      f.CornerWeight[1] = AngleFromSinCos(area2, -glm::dot(e1, e12));
      f.CornerWeight[2] = std::max(0.0, M_PI - f.CornerWeight[0] - f.CornerWeight[1]);
      break;
    }
  }
  f.T = tan;
}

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
                       Counts& counts = chunkCounts[chunk];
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
                           if (f.State == TriangleFrame::USED)
                           {
                             Frame& fr = F[c[k]];
                             const double w = f.CornerWeight[k];
                             fr.T += w * f.T;
                             fr.TanLength += w * f.TanLength;
                             fr.SignSum += static_cast<float>(w * f.Sign);
                             fr.Seen |= f.Sign > 0 ? SEEN_POSITIVE : SEEN_NEGATIVE;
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
void TangentSpaceBuilder<PT, UT, NT>::FindCoincidentPoints()
{
  Coincident = planetshading::FindCoincidentPoints(P, NumInputPoints, SplitSource,
                                                   kWeldPositionRelative);
}

// A seam point sees the faces of one side only: share the face normals of
// coincident points whose one-sided normals agree (not across creases).
// Greedy clustering in point order; unit vectors are computed once per member
// because a pole can gather thousands of coincident points.
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::WeldNormals()
{
  std::vector<dvec3> unit;
  std::vector<int> cluster;
  for (const auto& group : Coincident)
  {
    const std::size_t m = group.size();
    unit.resize(m);
    cluster.assign(m, -1);
    for (std::size_t i = 0; i < m; ++i)
    {
      unit[i] = SafeNormalize(N[group[i]]);
    }
    std::vector<dvec3> sums;
    for (std::size_t a = 0; a < m; ++a)
    {
      if (cluster[a] >= 0)
      {
        continue;
      }
      cluster[a] = static_cast<int>(sums.size());
      sums.push_back(N[group[a]]);
      for (std::size_t b = a + 1; b < m; ++b)
      {
        if (cluster[b] < 0 && glm::dot(unit[a], unit[b]) >= kWeldNormalCos)
        {
          cluster[b] = cluster[a];
          sums.back() += N[group[b]];
        }
      }
    }
    for (std::size_t i = 0; i < m; ++i)
    {
      N[group[i]] = sums[cluster[i]];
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
                         if (SafeNormalize(InputNormal(SourceOf(v))) == dvec3(0.0))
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
void TangentSpaceBuilder<PT, UT, NT>::WeldTangents()
{
  std::vector<dvec3> unit, normal;
  std::vector<bool> taken;
  std::vector<vtkIdType> members;
  for (const auto& group : Coincident)
  {
    const std::size_t m = group.size();
    unit.resize(m);
    normal.resize(m);
    taken.assign(m, false);
    for (std::size_t i = 0; i < m; ++i)
    {
      normal[i] = NormalOf(group[i]);
      unit[i] = OrthogonalTangent(F[group[i]].T, normal[i]);
    }
    for (std::size_t a = 0; a < m; ++a)
    {
      const Frame& fa = F[group[a]];
      if (taken[a] || unit[a] == dvec3(0.0))
      {
        continue; // nothing to compare with: repaired from its neighbours later
      }
      const bool sideA = fa.SignSum >= 0;
      members.assign(1, group[a]);
      for (std::size_t b = a + 1; b < m; ++b)
      {
        const Frame& fb = F[group[b]];
        if (!taken[b] && (fb.SignSum >= 0) == sideA &&
            glm::dot(normal[a], normal[b]) >= kWeldNormalCos &&
            glm::dot(unit[a], unit[b]) >= kWeldTangentCos)
        {
          taken[b] = true;
          members.push_back(group[b]);
        }
      }
      if (members.size() < 2)
      {
        continue;
      }
      Frame sum{ dvec3(0.0), 0.0, 0.0f, 0 };
      for (vtkIdType v : members)
      {
        sum.T += F[v].T;
        sum.SignSum += F[v].SignSum;
        sum.TanLength += F[v].TanLength;
        sum.Seen |= F[v].Seen;
      }
      for (vtkIdType v : members)
      {
        F[v] = sum;
      }
      C.Welded += static_cast<vtkIdType>(members.size());
    }
  }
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

template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::RepairTangents(const Output& out)
{
  const vtkIdType n = NumberOfOutputPoints();
  std::vector<vtkIdType> missing; // in point order: binary search finds a slot
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (Flags[v] & TANGENT_MISSING)
    {
      missing.push_back(v);
    }
  }
  if (missing.empty())
  {
    return;
  }
  auto slotOf = [&](vtkIdType v)
  { return std::lower_bound(missing.begin(), missing.end(), v) - missing.begin(); };
  // Every triangle, skipped ones included, links its corners as neighbours.
  std::vector<dvec3> fromNeighbors(missing.size(), dvec3(0.0));
  for (vtkIdType t = 0; t < Tris.Count; ++t)
  {
    const vtkIdType c[3] = { Corner(t, 0), Corner(t, 1), Corner(t, 2) };
    if (!((Flags[c[0]] | Flags[c[1]] | Flags[c[2]]) & TANGENT_MISSING))
    {
      continue;
    }
    const dvec3 sum = F[c[0]].T + F[c[1]].T + F[c[2]].T; // missing ones are 0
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
    F[v].T = OrthogonalTangent(fromNeighbors[i], nv);
    if (F[v].T != dvec3(0.0))
    {
      Flags[v] |= TANGENT_FROM_NEIGHBORS;
      ++C.FromNeighbors;
    }
    else
    {
      F[v].T = PerpendicularTo(nv);
      Flags[v] |= TANGENT_DEFAULT;
      ++C.Default;
    }
    WritePoint(v, nv, out);
  }
}

template <typename PT, typename UT, typename NT>
PLANET_INLINE void TangentSpaceBuilder<PT, UT, NT>::WritePoint(vtkIdType v, const dvec3& nv,
                                                               const Output& out) const
{
  const dvec3& t = F[v].T;
  // Handedness: the weighted vote of the triangles' signs (one sign after
  // splitting mirrored points).
  const double w = F[v].SignSum < 0 ? -1.0 : 1.0;
  float* tangent = out.Tangents + v * out.TangentComponents;
  tangent[0] = static_cast<float>(t.x);
  tangent[1] = static_cast<float>(t.y);
  tangent[2] = static_cast<float>(t.z);
  if (out.TangentComponents == 4)
  {
    tangent[3] = static_cast<float>(w);
  }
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

/// VTK's arrays report a failed allocation with an error and stay short.
void ThrowIfShort(vtkPointData* pd, vtkIdType tuples)
{
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = pd->GetAbstractArray(i);
    if (a->GetSize() < tuples * a->GetNumberOfComponents())
    {
      throw AllocationError(std::size_t(tuples) * a->GetNumberOfComponents() *
                            a->GetDataTypeSize());
    }
  }
}

/// Copies each cell, replacing the points of mirrored faces by their copies.
template <typename Builder>
vtkSmartPointer<vtkCellArray> RemapCells(vtkCellArray* cells, vtkIdType firstFace, const Builder& b)
{
  auto out = vtkSmartPointer<vtkCellArray>::New();
  out->AllocateExact(cells->GetNumberOfCells(), cells->GetNumberOfConnectivityIds());
  std::vector<vtkIdType> ids;
  vtkIdType npts;
  const vtkIdType* pts;
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType face = firstFace;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++face)
  {
    it->GetCurrentCell(npts, pts);
    ids.assign(pts, pts + npts);
    if (b.IsMirroredFace(face))
    {
      for (vtkIdType& id : ids)
      {
        id = b.CopyOf(id) >= 0 ? b.CopyOf(id) : id;
      }
    }
    out->InsertNextCell(npts, ids.data());
  }
  return out;
}

vtkSmartPointer<vtkFloatArray> MakeFloatArray(const char* name, int nc, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(nc);
  const vtkIdType values = nc * n;
  a->SetArray(static_cast<float*>(AllocateZeroed(std::max<vtkIdType>(values, 1) * sizeof(float))),
              values, /*save=*/0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  a->SetArrayFreeFunction(FreeZeroed);
  return a;
}

struct Options
{
  int Weighting;
  bool Split, Weld, Handedness, Binormals;
  std::function<void(double)> Progress; // the filter's UpdateProgress
};

/// Runs the builder and fills the output; returns the error message, empty on
/// success, and the counts.
template <typename PT, typename UT, typename NT>
std::string ComputeFrames(const Options& opt, vtkPolyData* input, vtkPolyData* output,
                          const TriangleList& tris, const PT* points, const UT* uv, int uvStride,
                          const NT* normals, Counts& counts)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();

  TangentSpaceBuilder<PT, UT, NT> b(points, uv, uvStride, normals, numPoints, tris, opt.Weighting);
  b.Accumulate();
  if (opt.Split && b.HasMirroredPoints())
  {
    // Rare: mirrored uv. Split those points, then sum again with the copies.
    b.SplitMirroredPoints();
    b.Accumulate();
  }
  opt.Progress(0.6); // the triangle pass is most of the work
  counts = b.GetCounts();
  if (b.UsedTriangles() == 0)
  {
    std::ostringstream msg;
    msg << "None of the " << tris.Count << " triangles has usable texture coordinates ("
        << counts.NonFinite << " with NaN/Inf values, the others with "
        << "zero area or a zero uv determinant): no tangent is defined.";
    return msg.str();
  }
  if (opt.Weld)
  {
    b.FindCoincidentPoints();
    if (!normals)
    {
      b.WeldNormals();
    }
  }
  b.ComputeNormals();
  opt.Progress(0.75);
  if (opt.Weld)
  {
    b.WeldTangents();
  }
  const vtkIdType numOut = b.NumberOfOutputPoints();
  const int tangentComponents = opt.Handedness ? 4 : 3;
  auto tangents = MakeFloatArray("Tangents", tangentComponents, numOut);
  auto binormals = MakeFloatArray("Binormals", 3, opt.Binormals ? numOut : 0);
  auto outNormals = MakeFloatArray("Normals", 3, normals ? 0 : numOut);
  const typename TangentSpaceBuilder<PT, UT, NT>::Output out{
    tangents->GetPointer(0), tangentComponents, opt.Binormals ? binormals->GetPointer(0) : nullptr,
    normals ? nullptr : outNormals->GetPointer(0)
  };
  b.ComputeTangents(out);
  b.RepairTangents(out);
  opt.Progress(0.95);

  // Output: the input as it is, plus split copies, plus the frame arrays.
  if (numOut == numPoints)
  {
    output->ShallowCopy(input);
  }
  else
  {
    vtkPoints* inPoints = input->GetPoints();
    vtkNew<vtkPoints> outPoints;
    outPoints->SetDataType(inPoints->GetDataType());
    if (!outPoints->GetData()->Allocate(3 * numOut))
    {
      throw AllocationError(std::size_t(numOut) * 3 * outPoints->GetData()->GetDataTypeSize());
    }
    outPoints->SetNumberOfPoints(numOut);
    vtkPointData* outPD = output->GetPointData();
    outPD->CopyAllocate(input->GetPointData(), numOut);
    ThrowIfShort(outPD, numOut);
    for (vtkIdType v = 0; v < numOut; ++v)
    {
      outPoints->SetPoint(v, inPoints->GetPoint(b.SourceOf(v)));
      outPD->CopyData(input->GetPointData(), b.SourceOf(v), v);
    }
    output->SetPoints(outPoints);
    output->SetVerts(input->GetVerts());
    output->SetLines(input->GetLines());
    output->SetPolys(RemapCells(input->GetPolys(), 0, b));
    output->SetStrips(RemapCells(input->GetStrips(), input->GetNumberOfPolys(), b));
    output->GetCellData()->PassData(input->GetCellData());
    output->GetFieldData()->PassData(input->GetFieldData());
  }

  if (tangentComponents == 3)
  {
    output->GetPointData()->SetTangents(tangents);
  }
  else
  {
    // vtkDataSetAttributes accepts only 3-component TANGENTS.
    output->GetPointData()->AddArray(tangents);
  }
  if (opt.Binormals)
  {
    output->GetPointData()->AddArray(binormals);
  }
  if (!normals)
  {
    output->GetPointData()->SetNormals(outNormals);
  }
  counts = b.GetCounts();
  counts.RepairedNormals = b.CountRepairedNormals();
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkTangentSpaceFilter::vtkTangentSpaceFilter() = default;

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector* outputVector)
{
  // One ring of ghost cells more than downstream asks for: a point on a piece
  // boundary then sums all its triangles, as in a single-process run.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()));
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()));
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(),
              outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()) + 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (pieces > 1 && input->GetNumberOfPoints() == 0)
  {
    output->Initialize(); // an empty piece of distributed data: nothing to do, no error
    return 1;
  }
  if (!this->ComputePiece(input, output))
  {
    return 0;
  }
  this->FinishPiece(input, output, pieces,
                    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()));
  if (this->RepairCountsInFieldData)
  {
    this->AddRepairCounts(output);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::FinishPiece(vtkPolyData* input, vtkPolyData* output, int pieces,
                                        int ghostLevels)
{
  if (input->GetCellGhostArray())
  {
    if (ghostLevels == 0)
    {
      output->RemoveGhostCells(); // and the points only they used; ghost points stay marked
    }
    return;
  }
  if (pieces > 1 && !this->ReportedMissingGhostCells)
  {
    this->ReportedMissingGhostCells = true;
    vtkWarningMacro("Piece " << input->GetInformation()->Get(vtkDataObject::DATA_PIECE_NUMBER())
                             << " of " << pieces
                             << " has no ghost cells: points on the boundary between pieces sum "
                                "only their own piece's triangles, so their frames may differ "
                                "from a single-process run. Generate one level of ghost cells "
                                "upstream (vtkGhostCellsGenerator, ParaView's Ghost Cells filter).");
  }
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::AddRepairCounts(vtkPolyData* output) const
{
  const std::pair<const char*, vtkIdType> counts[] = {
    { "SkippedTriangles", this->NumberOfSkippedTriangles },
    { "NonFiniteTriangles", this->NumberOfNonFiniteTriangles },
    { "PointsRepairedFromNeighbors", this->NumberOfPointsRepairedFromNeighbors },
    { "PointsWithDefaultTangent", this->NumberOfPointsWithDefaultTangent },
    { "RepairedNormals", this->NumberOfRepairedNormals },
    { "SplitPoints", this->NumberOfSplitPoints },
    { "WeldedPoints", this->NumberOfWeldedPoints },
    { "SeamCells", this->NumberOfSeamCells },
    { "SeamPoints", this->NumberOfSeamPoints },
    { "PolePoints", this->NumberOfPolePoints },
  };
  for (const auto& count : counts)
  {
    vtkNew<vtkIdTypeArray> array;
    array->SetName((std::string("TangentSpace") + count.first).c_str());
    array->InsertNextValue(count.second);
    output->GetFieldData()->AddArray(array);
  }
}

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::ComputePiece(vtkPolyData* input, vtkPolyData* output)
{
  this->NumberOfSkippedTriangles = this->NumberOfNonFiniteTriangles = 0;
  this->NumberOfPointsRepairedFromNeighbors = this->NumberOfPointsWithDefaultTangent = 0;
  this->NumberOfRepairedNormals = this->NumberOfSplitPoints = this->NumberOfWeldedPoints = 0;
  this->NumberOfSeamCells = this->NumberOfSeamPoints = this->NumberOfPolePoints = 0;
  output->Initialize();

  vtkPoints* inPoints = input->GetPoints();
  const vtkIdType numPoints = input->GetNumberOfPoints();
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  if (numPoints == 0 || !inPoints)
  {
    vtkErrorMacro("Input has no points: no tangents to compute.");
    return 0;
  }
  if (!tcoords || tcoords->GetNumberOfComponents() < 2)
  {
    vtkErrorMacro("Input has no point texture coordinates with 2 or 3 components ("
                  << (tcoords ? tcoords->GetNumberOfComponents() : 0)
                  << " found): tangents follow the uv mapping, so there is nothing to compute.");
    return 0;
  }
  vtkDataArray* inNormals = input->GetPointData()->GetNormals();
  if (inNormals && inNormals->GetNumberOfComponents() != 3)
  {
    vtkWarningMacro("Ignoring point normals with " << inNormals->GetNumberOfComponents()
                                                   << " components; computing them from faces.");
    inNormals = nullptr;
  }

  try
  {
    // Periodic seams and shared poles first: the frames then see a
    // continuous parametrisation (PlanetSeamCutter.h).
    planetshading::SeamCounts seams;
    vtkSmartPointer<vtkPolyData> mesh = this->CutPeriodicSeams
      ? planetshading::CutPeriodicSeams(input, this->CutPeriodicSeamsInV, seams)
      : vtkSmartPointer<vtkPolyData>(input);
    this->NumberOfSeamCells = seams.SeamCells;
    this->NumberOfSeamPoints = seams.SeamPoints;
    this->NumberOfPolePoints = seams.PolePoints;
    if (seams.SeamStrips > 0)
    {
      vtkWarningMacro(<< seams.SeamStrips
                      << " triangle strips cross a periodic seam of the texture coordinates and "
                         "are not cut: their frames point the wrong way. Triangulate them first "
                         "(vtkTriangleFilter).");
    }
    this->UpdateProgress(0.05);
    return this->ComputeOutput(mesh, output, mesh->GetPointData()->GetTCoords(),
                               inNormals ? mesh->GetPointData()->GetNormals() : nullptr);
  }
  catch (const std::bad_alloc& e)
  {
    // Nothing partial: an empty output and a failed request.
    output->Initialize();
    const auto* sized = dynamic_cast<const AllocationError*>(&e);
    vtkErrorMacro("Out of memory: could not allocate "
                  << (sized ? std::to_string(sized->Bytes) + " bytes" : std::string("a buffer"))
                  << " for the tangent frames of " << numPoints << " points and "
                  << input->GetNumberOfCells() << " cells. The output is empty.");
    return 0;
  }
}

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::ComputeOutput(vtkPolyData* input, vtkPolyData* output,
                                         vtkDataArray* tcoords, vtkDataArray* inNormals)
{
  TriangleList tris;
  tris.Build(input);
  if (tris.Count == 0)
  {
    vtkErrorMacro("Input has no polygons or triangle strips ("
                  << input->GetNumberOfVerts() << " verts, " << input->GetNumberOfLines()
                  << " lines): no surface to compute tangents on.");
    return 0;
  }
  this->UpdateProgress(0.1);

  const auto points = AsReal(input->GetPoints()->GetData());
  const auto uv = AsReal(tcoords);
  const auto normals = AsReal(inNormals);
  const Options opt{
    this->Weighting,        this->SplitMirroredVertices,
    this->WeldSeams,        this->TangentsWithHandedness,
    this->ComputeBinormals, [this](double progress) { this->UpdateProgress(progress); }
  };
  Counts counts;
  std::string error;
  WithRealPointer(points,
                  [&](auto* p)
                  {
                    WithRealPointer(uv,
                                    [&](auto* t)
                                    {
                                      WithRealPointer(normals,
                                                      [&](auto* n) {
                                                        error = ComputeFrames(
                                                          opt, input, output, tris, p, t,
                                                          uv->GetNumberOfComponents(), n, counts);
                                                      });
                                    });
                  });
  this->NumberOfSkippedTriangles = counts.Skipped;
  this->NumberOfNonFiniteTriangles = counts.NonFinite;
  if (!error.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< error);
    return 0;
  }
  this->NumberOfPointsRepairedFromNeighbors = counts.FromNeighbors;
  this->NumberOfPointsWithDefaultTangent = counts.Default;
  this->NumberOfRepairedNormals = counts.RepairedNormals;
  this->NumberOfSplitPoints = counts.Split;
  this->NumberOfWeldedPoints = counts.Welded;
  this->ReportRepairs(output->GetNumberOfPoints(), tris.Count);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::ReportRepairs(vtkIdType numPoints, vtkIdType numTriangles)
{
  const vtkIdType repaired =
    this->NumberOfPointsRepairedFromNeighbors + this->NumberOfPointsWithDefaultTangent;
  std::ostringstream msg;
  msg << "Repaired the tangent frames of " << repaired << " of " << numPoints
      << " points: " << this->NumberOfPointsRepairedFromNeighbors
      << " took their neighbours' tangent and " << this->NumberOfPointsWithDefaultTangent
      << " (no usable neighbour) a default perpendicular to the normal; "
      << this->NumberOfRepairedNormals << " normals were unusable or missing and were replaced; "
      << this->NumberOfSkippedTriangles << " of " << numTriangles << " triangles were skipped ("
      << this->NumberOfNonFiniteTriangles
      << " with NaN/Inf positions, normals or texture coordinates, the others with zero area"
      << " or zero uv determinant).";
  // Repairs from neighbours are the expected handling of ordinary meshes (the
  // pole triangles of every uv sphere have no uv area): debug output only.
  const bool actionable = this->NumberOfNonFiniteTriangles > 0 ||
    this->NumberOfRepairedNormals > 0 || this->NumberOfPointsWithDefaultTangent > 0 ||
    4 * this->NumberOfSkippedTriangles > numTriangles;
  if (actionable)
  {
    vtkWarningMacro(<< msg.str());
  }
  else
  {
    vtkDebugMacro(<< msg.str());
  }
}
//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* weightings[] = { "Uniform", "Area", "Angle" };
  os << indent << "Weighting: " << weightings[this->Weighting] << "\n";
  os << indent << "SplitMirroredVertices: " << (this->SplitMirroredVertices ? "On" : "Off") << "\n";
  os << indent << "WeldSeams: " << (this->WeldSeams ? "On" : "Off") << "\n";
  os << indent << "TangentsWithHandedness: " << (this->TangentsWithHandedness ? "On" : "Off")
     << "\n";
  os << indent << "ComputeBinormals: " << (this->ComputeBinormals ? "On" : "Off") << "\n";
  os << indent << "CutPeriodicSeams: " << (this->CutPeriodicSeams ? "On" : "Off") << "\n";
  os << indent << "CutPeriodicSeamsInV: " << (this->CutPeriodicSeamsInV ? "On" : "Off") << "\n";
  os << indent << "RepairCountsInFieldData: " << (this->RepairCountsInFieldData ? "On" : "Off")
     << "\n";
  os << indent << "NumberOfSeamCells: " << this->NumberOfSeamCells << "\n";
  os << indent << "NumberOfSeamPoints: " << this->NumberOfSeamPoints << "\n";
  os << indent << "NumberOfPolePoints: " << this->NumberOfPolePoints << "\n";
  os << indent << "NumberOfSkippedTriangles: " << this->NumberOfSkippedTriangles << "\n";
  os << indent << "NumberOfNonFiniteTriangles: " << this->NumberOfNonFiniteTriangles << "\n";
  os << indent
     << "NumberOfPointsRepairedFromNeighbors: " << this->NumberOfPointsRepairedFromNeighbors
     << "\n";
  os << indent << "NumberOfPointsWithDefaultTangent: " << this->NumberOfPointsWithDefaultTangent
     << "\n";
  os << indent << "NumberOfRepairedNormals: " << this->NumberOfRepairedNormals << "\n";
  os << indent << "NumberOfSplitPoints: " << this->NumberOfSplitPoints << "\n";
  os << indent << "NumberOfWeldedPoints: " << this->NumberOfWeldedPoints << "\n";
}
