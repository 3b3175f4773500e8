#include "vtkTangentSpaceFilter.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPTools.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTangentSpaceFilter);

namespace
{
using glm::dvec2;
using glm::dvec3;

// Relative tolerances: every test compares a quantity with the magnitudes it
// was computed from, so the result does not depend on the mesh's scale.
constexpr double kDegenerateRelative = 1e-10;
// A tangent that keeps less than this fraction of its length after removing
// its normal component is taken as parallel to N.
constexpr double kParallelRelative = 1e-6;
// Seam welding: normals within 30 degrees, tangents within 45 degrees.
const double kWeldNormalCos = std::cos(30.0 * M_PI / 180.0);
const double kWeldTangentCos = std::cos(45.0 * M_PI / 180.0);
// Positions closer than this fraction of the bounding-box diagonal coincide.
constexpr double kWeldPositionRelative = 1e-7;

enum TriangleStatus : std::uint8_t
{
  USED = 0,
  DEGENERATE_UV = 1,
  ZERO_AREA = 2,
  NON_FINITE = 3
};

struct Triangle
{
  vtkIdType V[3];
  vtkIdType Face; // index among the polys (then strips) it came from
};

/// What one triangle contributes to its three corners.
struct TriangleFrame
{
  dvec3 T{ 0.0 };       // weighted tangent (unit for angle weighting)
  dvec3 B{ 0.0 };       // weighted binormal
  dvec3 FaceNormal{ 0.0 }; // E1 x E2: twice the area, along the winding normal
  double CornerWeight[3] = { 1.0, 1.0, 1.0 };
  std::int8_t Sign = 0; // handedness relative to the vertex normals
  std::uint8_t Status = USED;
};

bool IsFinite(const dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool IsFinite(const dvec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}

/// Unit vector, or zero when the input has no usable direction. Scaling by
/// the largest component first keeps 1e-30 and 1e+30 vectors exact.
dvec3 SafeNormalize(const dvec3& v)
{
  if (!IsFinite(v))
  {
    return dvec3(0.0);
  }
  const double m = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return dvec3(0.0);
  }
  const dvec3 s = v / m;
  return s / std::sqrt(glm::dot(s, s));
}

double AngleBetween(const dvec3& a, const dvec3& b)
{
  const dvec3 ua = SafeNormalize(a);
  const dvec3 ub = SafeNormalize(b);
  // atan2 of |a x b| and a.b is accurate for small and large angles alike.
  return std::atan2(glm::length(glm::cross(ua, ub)), glm::dot(ua, ub));
}

/// Deterministic unit vector perpendicular to a unit n.
dvec3 PerpendicularTo(const dvec3& n)
{
  const dvec3 a = std::abs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  return SafeNormalize(a - glm::dot(n, a) * n);
}

/// Gram-Schmidt: the part of t perpendicular to the unit normal n, normalised;
/// zero when t is zero or (nearly) parallel to n.
dvec3 OrthogonalTangent(const dvec3& t, const dvec3& n)
{
  const dvec3 ut = SafeNormalize(t);
  const dvec3 p = ut - glm::dot(n, ut) * n;
  if (!(glm::length(p) > kParallelRelative))
  {
    return dvec3(0.0);
  }
  return SafeNormalize(p);
}

/// Copies the first `nc` components of every tuple into doubles.
struct CopyToDouble
{
  template <typename ArrayT>
  void operator()(ArrayT* array, double* out, int nc) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    vtkSMPTools::For(0, tuples.size(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto tuple = tuples[i];
        for (int c = 0; c < nc; ++c)
        {
          out[i * nc + c] = static_cast<double>(tuple[c]);
        }
      }
    });
  }
};

void CopyComponents(vtkDataArray* array, int nc, double* out)
{
  using Dispatcher = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>;
  if (!Dispatcher::Execute(array, CopyToDouble{}, out, nc))
  {
    CopyToDouble{}(array, out, nc); // other value types through the generic API
  }
}

/// Appends the triangles of one cell. Polygons are ear-cut (concave ones
/// too); when ear cutting fails on a degenerate polygon a fan is used, whose
/// degenerate triangles are then skipped by the maths.
void AppendTriangles(vtkIdType npts, const vtkIdType* pts, vtkIdType face, bool isStrip,
  vtkPoints* points, vtkPolygon* polygon, vtkIdList* localTris, std::vector<Triangle>& out)
{
  if (npts < 3)
  {
    return;
  }
  if (isStrip)
  {
    for (vtkIdType i = 0; i + 2 < npts; ++i)
    {
      if (i % 2 == 0)
      {
        out.push_back({ { pts[i], pts[i + 1], pts[i + 2] }, face });
      }
      else
      {
        out.push_back({ { pts[i + 1], pts[i], pts[i + 2] }, face });
      }
    }
    return;
  }
  if (npts == 3)
  {
    out.push_back({ { pts[0], pts[1], pts[2] }, face });
    return;
  }
  polygon->PointIds->SetNumberOfIds(npts);
  polygon->Points->SetNumberOfPoints(npts);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    polygon->PointIds->SetId(i, i);
    polygon->Points->SetPoint(i, points->GetPoint(pts[i]));
  }
  localTris->Reset();
  if (polygon->Triangulate(localTris) && localTris->GetNumberOfIds() == 3 * (npts - 2))
  {
    for (vtkIdType i = 0; i < localTris->GetNumberOfIds(); i += 3)
    {
      out.push_back({ { pts[localTris->GetId(i)], pts[localTris->GetId(i + 1)],
                        pts[localTris->GetId(i + 2)] },
        face });
    }
    return;
  }
  for (vtkIdType i = 1; i + 1 < npts; ++i)
  {
    out.push_back({ { pts[0], pts[i], pts[i + 1] }, face });
  }
}

/// All the state of one execution.
class TangentSpaceBuilder
{
public:
  // inputs (as doubles)
  std::vector<dvec3> P;
  std::vector<dvec2> UV;
  std::vector<dvec3> InputNormals; // empty when the input has none
  std::vector<Triangle> Triangles;
  vtkIdType NumberOfFaces = 0;
  int Weighting = vtkTangentSpaceFilter::ANGLE;

  // per triangle
  std::vector<TriangleFrame> Frames;
  // per face (only with splitting): +1 or -1
  std::vector<std::int8_t> FaceSide;
  // per output point
  std::vector<vtkIdType> SourcePoint; // output point -> input point
  std::vector<vtkIdType> SplitCopy;   // input point -> its mirrored copy, or -1
  std::vector<dvec3> AccT, AccB, AccN;
  std::vector<double> AccSign;
  std::vector<double> AccTLength; // sum of |contribution|: detects cancellation
  std::vector<dvec3> N, T;
  std::vector<double> W;

  // counts
  vtkIdType Skipped = 0, NonFinite = 0, FromNeighbors = 0, Default = 0, RepairedNormals = 0,
            Split = 0, Welded = 0, Used = 0;

  vtkIdType NumberOfOutputPoints() const { return static_cast<vtkIdType>(SourcePoint.size()); }

  vtkIdType CornerPoint(const Triangle& tri, int k) const
  {
    const vtkIdType v = tri.V[k];
    if (!FaceSide.empty() && FaceSide[tri.Face] < 0 && SplitCopy[v] >= 0)
    {
      return SplitCopy[v];
    }
    return v;
  }

  void ComputeTriangleFrames();
  void AssignFaceSides();
  void SplitMirroredPoints();
  void Accumulate();
  void ComputeNormals(bool weld);
  void WeldSeams();
  void OrthonormaliseTangents();
  void RepairTangents();
  void ComputeHandedness();

private:
  TriangleFrame FrameOf(const Triangle& tri) const;
  std::vector<std::vector<vtkIdType>> CoincidentPointGroups() const;
};

TriangleFrame TangentSpaceBuilder::FrameOf(const Triangle& tri) const
{
  TriangleFrame f;
  const dvec3 &p0 = P[tri.V[0]], &p1 = P[tri.V[1]], &p2 = P[tri.V[2]];
  const dvec2 &t0 = UV[tri.V[0]], &t1 = UV[tri.V[1]], &t2 = UV[tri.V[2]];
  if (!IsFinite(p0) || !IsFinite(p1) || !IsFinite(p2) || !IsFinite(t0) || !IsFinite(t1) ||
    !IsFinite(t2))
  {
    f.Status = NON_FINITE;
    return f;
  }
  dvec3 normalSum(0.0);
  if (!InputNormals.empty())
  {
    for (int k = 0; k < 3; ++k)
    {
      const dvec3& n = InputNormals[tri.V[k]];
      if (!IsFinite(n))
      {
        f.Status = NON_FINITE;
        return f;
      }
      normalSum += SafeNormalize(n);
    }
  }
  const dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const dvec2 d1 = t1 - t0, d2 = t2 - t0;
  f.FaceNormal = glm::cross(e1, e2);
  if (!IsFinite(f.FaceNormal))
  {
    // Finite coordinates near DBL_MAX can still overflow.
    f.FaceNormal = dvec3(0.0);
    f.Status = NON_FINITE;
    return f;
  }
  const double area2 = glm::length(f.FaceNormal);
  if (!(area2 > kDegenerateRelative * glm::length(e1) * glm::length(e2)))
  {
    f.FaceNormal = dvec3(0.0);
    f.Status = ZERO_AREA;
    return f;
  }
  const double det = d1.x * d2.y - d1.y * d2.x;
  const double detScale = std::abs(d1.x * d2.y) + std::abs(d1.y * d2.x);
  if (!(std::abs(det) > kDegenerateRelative * detScale) || !std::isfinite(det))
  {
    f.Status = DEGENERATE_UV;
    return f;
  }
  dvec3 t = (d2.y * e1 - d1.y * e2) / det;
  dvec3 b = (d1.x * e2 - d2.x * e1) / det;
  if (!IsFinite(t) || !IsFinite(b))
  {
    f.Status = NON_FINITE;
    return f;
  }
  // T x B = (E1 x E2) / det: the frame is mirrored relative to the winding when
  // det < 0, and relative to the vertex normals when they point the other way.
  const double facing = InputNormals.empty() ? 1.0 : glm::dot(normalSum, f.FaceNormal);
  f.Sign = static_cast<std::int8_t>((det > 0) == (facing >= 0) ? 1 : -1);

  switch (Weighting)
  {
    case vtkTangentSpaceFilter::UNIFORM:
      break;
    case vtkTangentSpaceFilter::AREA:
    {
      const double area = 0.5 * area2;
      t = SafeNormalize(t) * area;
      b = SafeNormalize(b) * area;
      break;
    }
    default:
    {
      t = SafeNormalize(t);
      b = SafeNormalize(b);
      const dvec3 e12 = p2 - p1;
      f.CornerWeight[0] = AngleBetween(e1, e2);
      f.CornerWeight[1] = AngleBetween(-e1, e12);
      f.CornerWeight[2] = AngleBetween(-e2, -e12);
      break;
    }
  }
  f.T = t;
  f.B = b;
  return f;
}

void TangentSpaceBuilder::ComputeTriangleFrames()
{
  const vtkIdType n = static_cast<vtkIdType>(Triangles.size());
  Frames.resize(Triangles.size());
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      Frames[i] = FrameOf(Triangles[i]);
    }
  });
  for (const TriangleFrame& f : Frames)
  {
    Skipped += f.Status != USED;
    NonFinite += f.Status == NON_FINITE;
  }
  Used = n - Skipped;
}

void TangentSpaceBuilder::AssignFaceSides()
{
  std::vector<vtkIdType> balance(NumberOfFaces, 0);
  for (std::size_t i = 0; i < Triangles.size(); ++i)
  {
    balance[Triangles[i].Face] += Frames[i].Sign;
  }
  FaceSide.resize(NumberOfFaces);
  for (vtkIdType f = 0; f < NumberOfFaces; ++f)
  {
    FaceSide[f] = balance[f] < 0 ? -1 : 1;
  }
}

void TangentSpaceBuilder::SplitMirroredPoints()
{
  const vtkIdType nIn = static_cast<vtkIdType>(P.size());
  std::vector<std::uint8_t> sides(nIn, 0); // bit 0: used by a + face, bit 1: by a - face
  for (std::size_t i = 0; i < Triangles.size(); ++i)
  {
    const std::uint8_t bit = FaceSide[Triangles[i].Face] < 0 ? 2 : 1;
    for (vtkIdType v : Triangles[i].V)
    {
      sides[v] |= bit;
    }
  }
  SplitCopy.assign(nIn, -1);
  for (vtkIdType v = 0; v < nIn; ++v)
  {
    if (sides[v] == 3)
    {
      SplitCopy[v] = static_cast<vtkIdType>(SourcePoint.size());
      SourcePoint.push_back(v);
    }
  }
  Split = static_cast<vtkIdType>(SourcePoint.size()) - nIn;
}

// Sequential on purpose: every point sums its triangles in triangle order, so
// the result does not depend on the number of threads.
void TangentSpaceBuilder::Accumulate()
{
  const vtkIdType n = NumberOfOutputPoints();
  AccT.assign(n, dvec3(0.0));
  AccB.assign(n, dvec3(0.0));
  AccN.assign(n, dvec3(0.0));
  AccSign.assign(n, 0.0);
  AccTLength.assign(n, 0.0);
  for (std::size_t i = 0; i < Triangles.size(); ++i)
  {
    const TriangleFrame& f = Frames[i];
    if (f.Status == NON_FINITE)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType v = CornerPoint(Triangles[i], k);
      AccN[v] += f.FaceNormal;
      if (f.Status == USED)
      {
        const double w = f.CornerWeight[k];
        AccT[v] += w * f.T;
        AccTLength[v] += w * glm::length(f.T);
        AccB[v] += w * f.B;
        AccSign[v] += w * f.Sign;
      }
    }
  }
}

std::vector<std::vector<vtkIdType>> TangentSpaceBuilder::CoincidentPointGroups() const
{
  // Quantise positions on a grid of kWeldPositionRelative * diagonal, whose
  // origin is offset by an irrational fraction of a cell so that symmetric
  // coordinates such as 0 do not sit on cell boundaries.
  dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const dvec3& p : P)
  {
    if (IsFinite(p))
    {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  std::vector<std::vector<vtkIdType>> groups;
  if (!(hi.x >= lo.x))
  {
    return groups;
  }
  const double cell = kWeldPositionRelative * std::max(glm::length(hi - lo), 1e-300);
  if (!std::isfinite(cell) || !(cell > 0))
  {
    return groups;
  }
  const dvec3 origin = lo - cell * dvec3(0.6180339887, 0.4142135624, 0.7320508076);
  struct Key
  {
    std::int64_t Q[3];
    vtkIdType Point;
    bool operator<(const Key& o) const
    {
      return std::tie(Q[0], Q[1], Q[2], Point) < std::tie(o.Q[0], o.Q[1], o.Q[2], o.Point);
    }
    bool SamePlace(const Key& o) const
    {
      return Q[0] == o.Q[0] && Q[1] == o.Q[1] && Q[2] == o.Q[2];
    }
  };
  const vtkIdType n = NumberOfOutputPoints();
  std::vector<Key> keys;
  keys.reserve(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const dvec3& p = P[SourcePoint[v]];
    if (IsFinite(p))
    {
      const dvec3 q = glm::floor((p - origin) / cell);
      keys.push_back({ { static_cast<std::int64_t>(q.x), static_cast<std::int64_t>(q.y),
                         static_cast<std::int64_t>(q.z) },
        v });
    }
  }
  vtkSMPTools::Sort(keys.begin(), keys.end());
  for (std::size_t i = 0; i < keys.size();)
  {
    std::size_t j = i + 1;
    while (j < keys.size() && keys[j].SamePlace(keys[i]))
    {
      ++j;
    }
    if (j - i > 1)
    {
      groups.emplace_back();
      for (std::size_t k = i; k < j; ++k)
      {
        groups.back().push_back(keys[k].Point);
      }
    }
    i = j;
  }
  return groups;
}

void TangentSpaceBuilder::ComputeNormals(bool weld)
{
  const vtkIdType n = NumberOfOutputPoints();
  N.assign(n, dvec3(0.0));
  std::vector<dvec3> computed = AccN;
  if (weld && InputNormals.empty())
  {
    // A seam point sees the faces of one side only: share the face normals of
    // coincident points whose one-sided normals agree (not across creases).
    for (const auto& group : CoincidentPointGroups())
    {
      std::vector<bool> taken(group.size(), false);
      for (std::size_t a = 0; a < group.size(); ++a)
      {
        if (taken[a])
        {
          continue;
        }
        std::vector<std::size_t> members{ a };
        dvec3 sum = AccN[group[a]];
        for (std::size_t b = a + 1; b < group.size(); ++b)
        {
          if (!taken[b] &&
            glm::dot(SafeNormalize(AccN[group[a]]), SafeNormalize(AccN[group[b]])) >=
              kWeldNormalCos)
          {
            taken[b] = true;
            members.push_back(b);
            sum += AccN[group[b]];
          }
        }
        for (std::size_t m : members)
        {
          computed[group[m]] = sum;
        }
      }
    }
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    dvec3 nv(0.0);
    if (!InputNormals.empty())
    {
      nv = SafeNormalize(InputNormals[SourcePoint[v]]);
    }
    if (nv == dvec3(0.0))
    {
      nv = SafeNormalize(computed[v]);
      if (nv == dvec3(0.0))
      {
        // No face to take a normal from: one from the tangent frame if any.
        nv = SafeNormalize(glm::cross(AccT[v], AccB[v]) * (AccSign[v] < 0 ? -1.0 : 1.0));
      }
      if (nv == dvec3(0.0))
      {
        nv = dvec3(0, 0, 1);
      }
      if (!InputNormals.empty() || AccN[v] == dvec3(0.0))
      {
        ++RepairedNormals;
      }
    }
    N[v] = nv;
  }
}

void TangentSpaceBuilder::WeldSeams()
{
  for (const auto& group : CoincidentPointGroups())
  {
    std::vector<bool> taken(group.size(), false);
    for (std::size_t a = 0; a < group.size(); ++a)
    {
      if (taken[a])
      {
        continue;
      }
      const vtkIdType va = group[a];
      const dvec3 ta = OrthogonalTangent(AccT[va], N[va]);
      if (ta == dvec3(0.0))
      {
        continue; // no direction to compare with: repaired from its neighbours later
      }
      const bool sideA = AccSign[va] >= 0;
      std::vector<vtkIdType> members{ va };
      for (std::size_t b = a + 1; b < group.size(); ++b)
      {
        const vtkIdType vb = group[b];
        if (taken[b] || (AccSign[vb] >= 0) != sideA || glm::dot(N[va], N[vb]) < kWeldNormalCos)
        {
          continue;
        }
        const dvec3 tb = OrthogonalTangent(AccT[vb], N[vb]);
        if (glm::dot(ta, tb) >= kWeldTangentCos)
        {
          taken[b] = true;
          members.push_back(vb);
        }
      }
      if (members.size() < 2)
      {
        continue;
      }
      dvec3 sumT(0.0), sumB(0.0);
      double sumSign = 0.0, sumLength = 0.0;
      for (vtkIdType m : members)
      {
        sumT += AccT[m];
        sumB += AccB[m];
        sumSign += AccSign[m];
        sumLength += AccTLength[m];
      }
      for (vtkIdType m : members)
      {
        AccT[m] = sumT;
        AccB[m] = sumB;
        AccSign[m] = sumSign;
        AccTLength[m] = sumLength;
      }
      Welded += static_cast<vtkIdType>(members.size());
    }
  }
}

void TangentSpaceBuilder::OrthonormaliseTangents()
{
  const vtkIdType n = NumberOfOutputPoints();
  T.assign(n, dvec3(0.0));
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      // Contributions that (nearly) cancel, as on a mirror line, leave no
      // direction: such points are repaired below.
      if (glm::length(AccT[v]) > kParallelRelative * AccTLength[v])
      {
        T[v] = OrthogonalTangent(AccT[v], N[v]);
      }
    }
  });
}

void TangentSpaceBuilder::RepairTangents()
{
  const vtkIdType n = NumberOfOutputPoints();
  std::vector<dvec3> fromNeighbors(n, dvec3(0.0));
  bool anyMissing = false;
  for (vtkIdType v = 0; v < n && !anyMissing; ++v)
  {
    anyMissing = T[v] == dvec3(0.0);
  }
  if (!anyMissing)
  {
    return;
  }
  // Every triangle, skipped ones included, links its corners as neighbours.
  for (const Triangle& tri : Triangles)
  {
    const vtkIdType c[3] = { CornerPoint(tri, 0), CornerPoint(tri, 1), CornerPoint(tri, 2) };
    for (int k = 0; k < 3; ++k)
    {
      if (T[c[k]] != dvec3(0.0))
      {
        continue;
      }
      for (int j = 0; j < 3; ++j)
      {
        fromNeighbors[c[k]] += T[c[j]]; // zero for the other missing corners
      }
    }
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (T[v] != dvec3(0.0))
    {
      continue;
    }
    T[v] = OrthogonalTangent(fromNeighbors[v], N[v]);
    if (T[v] != dvec3(0.0))
    {
      ++FromNeighbors;
    }
    else
    {
      T[v] = PerpendicularTo(N[v]);
      ++Default;
    }
  }
}

void TangentSpaceBuilder::ComputeHandedness()
{
  const vtkIdType n = NumberOfOutputPoints();
  W.assign(n, 1.0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      const double side = glm::dot(glm::cross(N[v], T[v]), SafeNormalize(AccB[v]));
      if (std::abs(side) > kParallelRelative)
      {
        W[v] = side < 0 ? -1.0 : 1.0;
      }
      else
      {
        W[v] = AccSign[v] < 0 ? -1.0 : 1.0;
      }
    }
  });
}

vtkSmartPointer<vtkFloatArray> MakeFloatArray(const char* name, int nc, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(nc);
  a->SetNumberOfTuples(n);
  return a;
}

/// Copies each cell, replacing the points of mirrored faces by their copies.
vtkSmartPointer<vtkCellArray> RemapCells(
  vtkCellArray* cells, vtkIdType firstFace, const TangentSpaceBuilder& b)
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
    if (b.FaceSide[face] < 0)
    {
      for (vtkIdType& id : ids)
      {
        if (b.SplitCopy[id] >= 0)
        {
          id = b.SplitCopy[id];
        }
      }
    }
    out->InsertNextCell(npts, ids.data());
  }
  return out;
}
} // namespace

//------------------------------------------------------------------------------
vtkTangentSpaceFilter::vtkTangentSpaceFilter() = default;

//------------------------------------------------------------------------------
int vtkTangentSpaceFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfSkippedTriangles = this->NumberOfNonFiniteTriangles = 0;
  this->NumberOfPointsRepairedFromNeighbors = this->NumberOfPointsWithDefaultTangent = 0;
  this->NumberOfRepairedNormals = this->NumberOfSplitPoints = this->NumberOfWeldedPoints = 0;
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

  TangentSpaceBuilder b;
  b.Weighting = this->Weighting;
  b.P.resize(numPoints);
  b.UV.resize(numPoints);
  CopyComponents(inPoints->GetData(), 3, &b.P[0].x);
  CopyComponents(tcoords, 2, &b.UV[0].x);
  if (inNormals)
  {
    b.InputNormals.resize(numPoints);
    CopyComponents(inNormals, 3, &b.InputNormals[0].x);
  }

  // Triangles of polys, then strips.
  {
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> localTris;
    b.Triangles.reserve(input->GetPolys()->GetNumberOfConnectivityIds() +
      input->GetStrips()->GetNumberOfConnectivityIds());
    vtkIdType face = 0;
    vtkIdType npts;
    const vtkIdType* pts;
    for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
    {
      const bool isStrip = cells == input->GetStrips();
      auto it = vtk::TakeSmartPointer(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++face)
      {
        it->GetCurrentCell(npts, pts);
        AppendTriangles(npts, pts, face, isStrip, inPoints, polygon, localTris, b.Triangles);
      }
    }
    b.NumberOfFaces = face;
  }
  if (b.Triangles.empty())
  {
    vtkErrorMacro("Input has no polygons or triangle strips ("
      << input->GetNumberOfVerts() << " verts, " << input->GetNumberOfLines()
      << " lines): no surface to compute tangents on.");
    return 0;
  }
  this->UpdateProgress(0.1);

  b.ComputeTriangleFrames();
  this->NumberOfSkippedTriangles = b.Skipped;
  this->NumberOfNonFiniteTriangles = b.NonFinite;
  if (b.Used == 0)
  {
    vtkErrorMacro("None of the " << b.Triangles.size()
                                 << " triangles has usable texture coordinates ("
                                 << b.NonFinite << " with NaN/Inf values, the others with "
                                 << "zero area or a zero uv determinant): no tangent is defined.");
    return 0;
  }
  this->UpdateProgress(0.4);

  b.SourcePoint.resize(numPoints);
  for (vtkIdType v = 0; v < numPoints; ++v)
  {
    b.SourcePoint[v] = v;
  }
  if (this->SplitMirroredVertices)
  {
    b.AssignFaceSides();
    b.SplitMirroredPoints();
  }
  b.Accumulate();
  this->UpdateProgress(0.6);
  b.ComputeNormals(this->WeldSeams);
  if (this->WeldSeams)
  {
    b.WeldSeams();
  }
  b.OrthonormaliseTangents();
  b.RepairTangents();
  b.ComputeHandedness();
  this->UpdateProgress(0.8);

  // Output: the input as it is, plus split copies, plus the frame arrays.
  const vtkIdType numOut = b.NumberOfOutputPoints();
  if (b.Split == 0)
  {
    output->ShallowCopy(input);
  }
  else
  {
    vtkNew<vtkPoints> outPoints;
    outPoints->SetDataType(inPoints->GetDataType());
    outPoints->SetNumberOfPoints(numOut);
    vtkPointData* outPD = output->GetPointData();
    outPD->CopyAllocate(input->GetPointData(), numOut);
    for (vtkIdType v = 0; v < numOut; ++v)
    {
      outPoints->SetPoint(v, inPoints->GetPoint(b.SourcePoint[v]));
      outPD->CopyData(input->GetPointData(), b.SourcePoint[v], v);
    }
    output->SetPoints(outPoints);
    output->SetVerts(input->GetVerts());
    output->SetLines(input->GetLines());
    output->SetPolys(RemapCells(input->GetPolys(), 0, b));
    output->SetStrips(RemapCells(input->GetStrips(), input->GetNumberOfPolys(), b));
    output->GetCellData()->PassData(input->GetCellData());
    output->GetFieldData()->PassData(input->GetFieldData());
  }

  const int tangentComponents = this->TangentsWithHandedness ? 4 : 3;
  auto tangents = MakeFloatArray("Tangents", tangentComponents, numOut);
  auto binormals = MakeFloatArray("Binormals", 3, this->ComputeBinormals ? numOut : 0);
  float* tp = tangents->GetPointer(0);
  float* bp = binormals->GetPointer(0);
  const bool withBinormals = this->ComputeBinormals;
  vtkSMPTools::For(0, numOut, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      const dvec3& t = b.T[v];
      float* out = tp + v * tangentComponents;
      out[0] = static_cast<float>(t.x);
      out[1] = static_cast<float>(t.y);
      out[2] = static_cast<float>(t.z);
      if (tangentComponents == 4)
      {
        out[3] = static_cast<float>(b.W[v]);
      }
      if (withBinormals)
      {
        const dvec3 bv = b.W[v] * glm::cross(b.N[v], t);
        bp[3 * v] = static_cast<float>(bv.x);
        bp[3 * v + 1] = static_cast<float>(bv.y);
        bp[3 * v + 2] = static_cast<float>(bv.z);
      }
    }
  });
  if (tangentComponents == 3)
  {
    output->GetPointData()->SetTangents(tangents);
  }
  else
  {
    // vtkDataSetAttributes accepts only 3-component TANGENTS.
    output->GetPointData()->AddArray(tangents);
  }
  if (withBinormals)
  {
    output->GetPointData()->AddArray(binormals);
  }
  if (!inNormals)
  {
    auto normals = MakeFloatArray("Normals", 3, numOut);
    float* np = normals->GetPointer(0);
    for (vtkIdType v = 0; v < numOut; ++v)
    {
      np[3 * v] = static_cast<float>(b.N[v].x);
      np[3 * v + 1] = static_cast<float>(b.N[v].y);
      np[3 * v + 2] = static_cast<float>(b.N[v].z);
    }
    output->GetPointData()->SetNormals(normals);
  }

  this->NumberOfPointsRepairedFromNeighbors = b.FromNeighbors;
  this->NumberOfPointsWithDefaultTangent = b.Default;
  this->NumberOfRepairedNormals = b.RepairedNormals;
  this->NumberOfSplitPoints = b.Split;
  this->NumberOfWeldedPoints = b.Welded;

  if (b.FromNeighbors + b.Default + b.RepairedNormals + b.NonFinite > 0)
  {
    std::ostringstream msg;
    msg << "Repaired the tangent frames of " << (b.FromNeighbors + b.Default) << " of "
        << numOut << " points: " << b.FromNeighbors
        << " took their neighbours' tangent and " << b.Default
        << " (no usable neighbour) a default perpendicular to the normal; " << b.RepairedNormals
        << " normals were unusable or missing and were replaced; " << b.Skipped << " of "
        << b.Triangles.size() << " triangles were skipped (" << b.NonFinite
        << " with NaN/Inf positions, normals or texture coordinates, the others with zero area"
        << " or zero uv determinant).";
    vtkWarningMacro(<< msg.str());
  }
  else if (b.Skipped > 0)
  {
    vtkDebugMacro(<< b.Skipped << " degenerate triangles contributed nothing.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkTangentSpaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* weightings[] = { "Uniform", "Area", "Angle" };
  os << indent << "Weighting: " << weightings[this->Weighting] << "\n";
  os << indent << "SplitMirroredVertices: " << (this->SplitMirroredVertices ? "On" : "Off")
     << "\n";
  os << indent << "WeldSeams: " << (this->WeldSeams ? "On" : "Off") << "\n";
  os << indent << "TangentsWithHandedness: " << (this->TangentsWithHandedness ? "On" : "Off")
     << "\n";
  os << indent << "ComputeBinormals: " << (this->ComputeBinormals ? "On" : "Off") << "\n";
  os << indent << "NumberOfSkippedTriangles: " << this->NumberOfSkippedTriangles << "\n";
  os << indent << "NumberOfNonFiniteTriangles: " << this->NumberOfNonFiniteTriangles << "\n";
  os << indent << "NumberOfPointsRepairedFromNeighbors: "
     << this->NumberOfPointsRepairedFromNeighbors << "\n";
  os << indent << "NumberOfPointsWithDefaultTangent: " << this->NumberOfPointsWithDefaultTangent
     << "\n";
  os << indent << "NumberOfRepairedNormals: " << this->NumberOfRepairedNormals << "\n";
  os << indent << "NumberOfSplitPoints: " << this->NumberOfSplitPoints << "\n";
  os << indent << "NumberOfWeldedPoints: " << this->NumberOfWeldedPoints << "\n";
}
