#include "PlanetCoincidentPoints.h"

#include "PlanetTangentMath.h"
#include "PlanetZeroedMemory.h"

#include "vtkSMPTools.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

namespace planetshading
{
namespace
{
using glm::dvec3;

#if defined(__GNUC__) || defined(__clang__)
/// The bounding box of n points at xyz when every coordinate is finite
/// (then FiniteBounds' box, exactly: minima and maxima of the same values),
/// else false. The coordinates are read as they lie, x y z x y z ..., a
/// vector at a time: with L points per 3 vectors, lane j of vector k holds
/// coordinate (k L + j) mod 3, so each lane keeps the minimum and maximum of
/// one coordinate. Much faster than FiniteBounds, which visits each point
/// alone (the weld's bounds were most of its search).
template <typename T>
bool BoundsInVectors(const T* xyz, vtkIdType n, dvec3& lo, dvec3& hi)
{
  typedef T V __attribute__((vector_size(16)));
  constexpr int L = static_cast<int>(sizeof(V) / sizeof(T));
  V low[3], high[3];
  for (int k = 0; k < 3; ++k)
  {
    low[k] = V{} + std::numeric_limits<T>::max();
    high[k] = V{} - std::numeric_limits<T>::max();
  }
  auto finite = (V{} == V{}); // every lane true
  vtkIdType i = 0;
  for (; i + L <= n; i += L)
  {
    for (int k = 0; k < 3; ++k)
    {
      V v;
      std::memcpy(&v, xyz + 3 * i + k * L, sizeof v);
      finite &= v - v == V{}; // false for NaN and infinities
      low[k] = v < low[k] ? v : low[k];
      high[k] = high[k] < v ? v : high[k];
    }
  }
  lo = dvec3(std::numeric_limits<double>::max());
  hi = dvec3(-std::numeric_limits<double>::max());
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < L; ++j)
    {
      if (!finite[j])
      {
        return false;
      }
      const int axis = (k * L + j) % 3;
      lo[axis] = std::min(lo[axis], double(low[k][j]));
      hi[axis] = std::max(hi[axis], double(high[k][j]));
    }
  }
  for (; i < n; ++i) // the last points
  {
    const dvec3 p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    if (!IsFinite(p))
    {
      return false;
    }
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return true;
}
#else
template <typename T>
bool BoundsInVectors(const T*, vtkIdType, dvec3&, dvec3&)
{
  return false;
}
#endif

template <typename PT>
class Grid
{
public:
  Grid(const PT* xyz, vtkIdType numInput, const std::vector<vtkIdType>& copies)
    : XYZ(xyz)
    , NumInput(numInput)
    , Copies(copies)
  {
  }

  vtkIdType Size() const { return NumInput + static_cast<vtkIdType>(Copies.size()); }

  dvec3 Position(vtkIdType v) const
  {
    const vtkIdType s = v < NumInput ? v : Copies[v - NumInput];
    return dvec3(XYZ[3 * s], XYZ[3 * s + 1], XYZ[3 * s + 2]);
  }

  /// Sets the cell size and origin from the bounding box; false when there is no finite extent.
  bool Fit(double relativeCell)
  {
    dvec3 lo, hi;
    if (!BoundsInVectors(XYZ, NumInput, lo, hi))
    {
      FiniteBounds(lo, hi);
    }
    if (!(hi.x >= lo.x))
    {
      return false;
    }
    CellSize = relativeCell * glm::length(hi - lo);
    if (!std::isfinite(CellSize) || !(CellSize > 0))
    {
      return false;
    }
    Origin = lo - CellSize * dvec3(0.6180339887, 0.4142135624, 0.7320508076);
    return true;
  }

  /// The grid cell of point v (q); false when its position is not finite.
  bool Cell(vtkIdType v, std::int64_t q[3]) const
  {
    const dvec3 p = Position(v);
    if (!IsFinite(p))
    {
      return false;
    }
    const dvec3 c = glm::floor((p - Origin) / CellSize);
    q[0] = static_cast<std::int64_t>(c.x);
    q[1] = static_cast<std::int64_t>(c.y);
    q[2] = static_cast<std::int64_t>(c.z);
    return true;
  }

  /// The cell's hash, never 0; 0 for a point that is not finite.
  std::uint64_t Hash(vtkIdType v) const
  {
    std::int64_t q[3];
    if (!Cell(v, q))
    {
      return 0;
    }
    std::uint64_t h = static_cast<std::uint64_t>(q[0]) * 0x9E3779B97F4A7C15ull ^
      static_cast<std::uint64_t>(q[1]) * 0xC2B2AE3D27D4EB4Full ^
      static_cast<std::uint64_t>(q[2]) * 0x165667B19E3779F9ull;
    h ^= h >> 29;
    return h | 1;
  }

  bool SameCell(vtkIdType a, vtkIdType b) const
  {
    std::int64_t qa[3], qb[3];
    Cell(a, qa);
    Cell(b, qb);
    return qa[0] == qb[0] && qa[1] == qb[1] && qa[2] == qb[2];
  }

private:
  /// The bounding box of the input points whose coordinates are all finite.
  void FiniteBounds(dvec3& lo, dvec3& hi) const
  {
    lo = dvec3(std::numeric_limits<double>::max());
    hi = dvec3(-std::numeric_limits<double>::max());
    for (vtkIdType i = 0; i < NumInput; ++i)
    {
      const dvec3 p = Position(i);
      if (IsFinite(p))
      {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
  }

  const PT* XYZ;
  vtkIdType NumInput;
  const std::vector<vtkIdType>& Copies;
  double CellSize = 0;
  dvec3 Origin{ 0.0 };
};

/// (first point of the cell, later point) for every one of the points that
/// finds its cell taken; the points are those of `among`, or all.
template <typename PT>
std::vector<std::pair<vtkIdType, vtkIdType>> SameCellPairs(const Grid<PT>& grid,
                                                           const std::vector<vtkIdType>* among)
{
  const vtkIdType n = among ? static_cast<vtkIdType>(among->size()) : grid.Size();
  auto point = [among](vtkIdType i) { return among ? (*among)[i] : i; };
  std::size_t size = 1;
  while (size < static_cast<std::size_t>(2 * n))
  {
    size <<= 1;
  }
  // Slots hold a tag (high hash bits) and point + 1 (0 = empty): the tag
  // avoids reading the stored point's position on most collisions.
  struct Slot
  {
    std::uint32_t Tag;
    std::uint32_t Point1;
  };
  const bool small = grid.Size() < (vtkIdType(1) << 32) - 1;
  ZeroedArray<Slot> slots(small ? size : 0);
  std::vector<vtkIdType> wide(small ? 0 : size, -1); // more than 4G points
  std::vector<std::pair<vtkIdType, vtkIdType>> pairs;
  // The hashes in parallel; the insertion sequential, in point order.
  ZeroedArray<std::uint64_t> hashes(n);
  vtkSMPTools::For(0, n,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType i = begin; i < end; ++i)
                     {
                       hashes[i] = grid.Hash(point(i));
                     }
                   });
  // The table is larger than the caches: fetch the slot a few points ahead.
  constexpr vtkIdType kPrefetchDistance = 16;
  for (vtkIdType i = 0; i < n; ++i)
  {
#if defined(__GNUC__) || defined(__clang__)
    if (small && i + kPrefetchDistance < n)
    {
      __builtin_prefetch(&slots[(hashes[i + kPrefetchDistance] >> 1) & (size - 1)], 1);
    }
#endif
    const std::uint64_t h = hashes[i];
    if (h == 0)
    {
      continue;
    }
    const vtkIdType v = point(i);
    const std::uint32_t tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t s = (h >> 1) & (size - 1);; s = (s + 1) & (size - 1))
    {
      vtkIdType other;
      if (small)
      {
        if (slots[s].Point1 == 0)
        {
          slots[s] = { tag, static_cast<std::uint32_t>(v + 1) };
          break;
        }
        if (slots[s].Tag != tag)
        {
          continue;
        }
        other = static_cast<vtkIdType>(slots[s].Point1) - 1;
      }
      else
      {
        if (wide[s] < 0)
        {
          wide[s] = v;
          break;
        }
        other = wide[s];
      }
      if (grid.SameCell(v, other))
      {
        pairs.emplace_back(other, v);
        break;
      }
    }
  }
  return pairs;
}
} // namespace

//------------------------------------------------------------------------------
template <typename PT>
std::vector<std::vector<vtkIdType>> FindCoincidentPoints(const PT* xyz, vtkIdType numInput,
                                                         const std::vector<vtkIdType>& copies,
                                                         double relativeCell,
                                                         const std::vector<vtkIdType>* among)
{
  std::vector<std::vector<vtkIdType>> groups;
  Grid<PT> grid(xyz, numInput, copies);
  if (!grid.Fit(relativeCell))
  {
    return groups;
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> pairs = SameCellPairs(grid, among);
  std::sort(pairs.begin(), pairs.end());
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    if (i == 0 || pairs[i].first != pairs[i - 1].first)
    {
      groups.push_back({ pairs[i].first });
    }
    groups.back().push_back(pairs[i].second);
  }
  return groups;
}

template std::vector<std::vector<vtkIdType>> FindCoincidentPoints<float>(
  const float*, vtkIdType, const std::vector<vtkIdType>&, double, const std::vector<vtkIdType>*);
template std::vector<std::vector<vtkIdType>> FindCoincidentPoints<double>(
  const double*, vtkIdType, const std::vector<vtkIdType>&, double, const std::vector<vtkIdType>*);
} // namespace planetshading
