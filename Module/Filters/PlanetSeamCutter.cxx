#include "PlanetSeamCutter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace planetshading
{
namespace
{
/// Calls f(cellId, npts, pts) for every cell; `triangles64`: the cells are
/// all triangles with 64-bit ids, read straight from the connectivity.
template <typename F>
void ForEachCell(vtkCellArray* cells, bool triangles64, F&& f)
{
  if (triangles64 && sizeof(vtkIdType) == sizeof(vtkTypeInt64))
  {
    const auto* ids =
      reinterpret_cast<const vtkIdType*>(cells->GetConnectivityArray64()->GetPointer(0));
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
    {
      f(c, 3, ids + 3 * c);
    }
    return;
  }
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType c = 0, npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    it->GetCurrentCell(npts, pts);
    f(c, npts, pts);
  }
}

/// Texture coordinates, read in place from float and double arrays (the
/// usual ones) and copied to double from any other type.
struct UV
{
  const float* Floats = nullptr;
  const double* Doubles = nullptr;
  int Stride;
  vtkSmartPointer<vtkDoubleArray> Converted;
  explicit UV(vtkDataArray* tc)
    : Stride(tc->GetNumberOfComponents())
  {
    if (auto* f = vtkFloatArray::FastDownCast(tc))
    {
      Floats = f->GetPointer(0);
    }
    else if (auto* d = vtkDoubleArray::FastDownCast(tc))
    {
      Doubles = d->GetPointer(0);
    }
    else
    {
      Converted = vtkSmartPointer<vtkDoubleArray>::New();
      Converted->DeepCopy(tc);
      Doubles = Converted->GetPointer(0);
    }
  }
  double At(vtkIdType p, int axis) const
  {
    return Floats ? Floats[Stride * p + axis] : Doubles[Stride * p + axis];
  }
};

/// A polygon's signed uv area (shoelace) with corner k moved by shift[k].
double SignedArea(const UV& uv, vtkIdType npts, const vtkIdType* pts, const int* shiftU,
                  const int* shiftV)
{
  double area = 0.0;
  for (vtkIdType k = 0; k < npts; ++k)
  {
    const vtkIdType l = (k + 1) % npts;
    const double u0 = uv.At(pts[k], 0) + shiftU[k], v0 = uv.At(pts[k], 1) + shiftV[k];
    const double u1 = uv.At(pts[l], 0) + shiftU[l], v1 = uv.At(pts[l], 1) + shiftV[l];
    area += u0 * v1 - u1 * v0;
  }
  return 0.5 * area;
}

/// The extent of a cell's coordinate `axis`, its corner k moved by shift[k].
double Extent(const UV& uv, vtkIdType npts, const vtkIdType* pts, int axis, const int* shift)
{
  double lo = uv.At(pts[0], axis) + shift[0], hi = lo;
  for (vtkIdType k = 1; k < npts; ++k)
  {
    lo = std::min(lo, uv.At(pts[k], axis) + shift[k]);
    hi = std::max(hi, uv.At(pts[k], axis) + shift[k]);
  }
  return hi - lo;
}

/// The extent of a cell's coordinate `axis`, any number of corners.
double Extent(const UV& uv, vtkIdType npts, const vtkIdType* pts, int axis)
{
  double lo = uv.At(pts[0], axis), hi = lo;
  for (vtkIdType k = 1; k < npts; ++k)
  {
    lo = std::min(lo, uv.At(pts[k], axis));
    hi = std::max(hi, uv.At(pts[k], axis));
  }
  return hi - lo;
}

bool AtPole(const UV& uv, vtkIdType p)
{
  return IsPoleCoordinate(uv.At(p, 1));
}

/// Which of triangles begin .. end - 1 are wider than half the texture in u,
/// or in v when `inV` (appended to `wide`), and which have a corner marked in
/// `poles`, which is null when no point is at a pole (appended to `pole`),
/// for coordinates of type T read in place.
template <typename T>
void ClassifyRange(const vtkIdType* ids, const T* uv, int stride, bool inV,
                   const unsigned char* poles, vtkIdType begin, vtkIdType end,
                   std::vector<vtkIdType>& wide, std::vector<vtkIdType>& pole)
{
  for (vtkIdType c = begin; c < end; ++c)
  {
    const vtkIdType* t = ids + 3 * c;
    const T* a = uv + stride * t[0];
    const T* b = uv + stride * t[1];
    const T* d = uv + stride * t[2];
    bool isWide = false;
    for (int axis = 0; axis < (inV ? 2 : 1); ++axis)
    {
      isWide = isWide || SpansWrapExtent(a[axis], b[axis], d[axis]);
    }
    if (isWide)
    {
      wide.push_back(c);
    }
    if (poles && (poles[t[0]] | poles[t[1]] | poles[t[2]]))
    {
      pole.push_back(c);
    }
  }
}

/// Per point: 1 at v = 0 or 1 (AtPole); empty when no point is (most meshes
/// but spheres). One pass over the coordinates instead of three per triangle.
template <typename T>
std::vector<unsigned char> MarkPoles(const T* uv, int stride, vtkIdType numPoints)
{
  std::vector<unsigned char> poles(numPoints);
  std::atomic<bool> any(false);
  vtkSMPTools::For(0, numPoints,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     unsigned char found = 0;
                     for (vtkIdType p = begin; p < end; ++p)
                     {
                       poles[p] = IsPoleCoordinate(uv[stride * p + 1]);
                       found |= poles[p];
                     }
                     if (found)
                     {
                       any = true;
                     }
                   });
  return any ? poles : std::vector<unsigned char>();
}

/// Pass 1 for a mesh of triangles, on all threads: the triangles wider than
/// half the texture and those with a corner at v = 0 or 1, in cell order,
/// and the pole corners' use counts.
void ClassifyTriangles(vtkCellArray* polys, const UV& uv, vtkIdType numPoints, bool inV,
                       std::vector<vtkIdType>& wide, std::vector<vtkIdType>& poleCells,
                       std::unordered_map<vtkIdType, int>& poleUses)
{
  const vtkIdType n = polys->GetNumberOfCells();
  const auto* ids =
    reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
  const std::vector<unsigned char> poles = uv.Floats ? MarkPoles(uv.Floats, uv.Stride, numPoints)
                                                     : MarkPoles(uv.Doubles, uv.Stride, numPoints);
  const unsigned char* marks = poles.empty() ? nullptr : poles.data();
  // Each chunk lists its own triangles, a few of all: no per-triangle array.
  const vtkIdType chunks = std::min<vtkIdType>(
    std::max<vtkIdType>(n / 4096, 1), 8 * std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
  std::vector<std::vector<vtkIdType>> chunkWide(chunks), chunkPoles(chunks);
  vtkSMPTools::For(0, chunks, 1,
                   [&](vtkIdType chunkBegin, vtkIdType chunkEnd)
                   {
                     for (vtkIdType chunk = chunkBegin; chunk < chunkEnd; ++chunk)
                     {
                       const vtkIdType begin = n * chunk / chunks, end = n * (chunk + 1) / chunks;
                       if (uv.Floats)
                       {
                         ClassifyRange(ids, uv.Floats, uv.Stride, inV, marks, begin, end,
                                       chunkWide[chunk], chunkPoles[chunk]);
                       }
                       else
                       {
                         ClassifyRange(ids, uv.Doubles, uv.Stride, inV, marks, begin, end,
                                       chunkWide[chunk], chunkPoles[chunk]);
                       }
                     }
                   });
  for (vtkIdType chunk = 0; chunk < chunks; ++chunk) // in cell order
  {
    wide.insert(wide.end(), chunkWide[chunk].begin(), chunkWide[chunk].end());
    for (const vtkIdType c : chunkPoles[chunk])
    {
      poleCells.push_back(c);
      for (int k = 0; k < 3; ++k)
      {
        poleUses[ids[3 * c + k]] += AtPole(uv, ids[3 * c + k]);
      }
    }
  }
}

/// Whether the u of a pole's neighbours (n of them, in [0, 1), sorted) make a
/// fan round it: going round the circle of u (a seam's neighbours at 0.98 and
/// 0.02 are close), they cover more than half of it.
bool AroundPole(const double* us, std::size_t n)
{
  if (n < 3)
  {
    return false;
  }
  double gap = 1.0 - us[n - 1] + us[0];
  for (std::size_t i = 1; i < n; ++i)
  {
    gap = std::max(gap, us[i] - us[i - 1]);
  }
  return 1.0 - gap > 0.5;
}

/// The poles among the corners of poleCells (the polygons with a corner at
/// v = 0 or 1, cornersOf(c) their point ids): points at v = 0 or 1 that three
/// polygons or more share (poleUses) and whose polygons' other corners go
/// more than half way round in u; the edge of a plane's texture is not one.
template <typename CornersOf>
std::unordered_set<vtkIdType> FindPoles(const UV& uv, const std::vector<vtkIdType>& poleCells,
                                        const std::unordered_map<vtkIdType, int>& poleUses,
                                        CornersOf&& cornersOf)
{
  std::unordered_map<vtkIdType, std::vector<double>> around; // pole -> its neighbours' u
  for (vtkIdType c : poleCells)
  {
    const std::vector<vtkIdType> pts = cornersOf(c);
    for (vtkIdType p : pts)
    {
      auto uses = poleUses.find(p);
      if (!AtPole(uv, p) || uses == poleUses.end() || uses->second < 3)
      {
        continue;
      }
      std::vector<double>& us = around[p];
      for (vtkIdType q : pts)
      {
        if (!AtPole(uv, q))
        {
          us.push_back(uv.At(q, 0) - std::floor(uv.At(q, 0)));
        }
      }
    }
  }
  std::unordered_set<vtkIdType> poles;
  for (auto& pole : around)
  {
    std::sort(pole.second.begin(), pole.second.end());
    if (AroundPole(pole.second.data(), pole.second.size()))
    {
      poles.insert(pole.first);
    }
  }
  return poles;
}

/// One corner's new point: which input point, and its texture coordinates.
struct Copy
{
  vtkIdType Source;
  double U, V;
};
} // namespace

//------------------------------------------------------------------------------
bool HasPoleToCut(const std::vector<PoleTriangle>& poleTriangles)
{
  // FindPoles' test in one sorted array instead of its maps: each pole
  // corner with its triangle, grouped by point.
  std::vector<std::pair<vtkIdType, std::size_t>> uses; // (pole point, triangle)
  for (std::size_t t = 0; t < poleTriangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (poleTriangles[t].AtPole & (1u << k))
      {
        uses.emplace_back(poleTriangles[t].Corners[k], t);
      }
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<double> us;
  for (std::size_t first = 0, last = 0; first < uses.size(); first = last)
  {
    const vtkIdType pole = uses[first].first;
    while (last < uses.size() && uses[last].first == pole)
    {
      ++last;
    }
    if (last - first < 3)
    {
      continue;
    }
    us.clear();
    for (std::size_t i = first; i < last; ++i)
    {
      const PoleTriangle& t = poleTriangles[uses[i].second];
      for (int j = 0; j < 3; ++j)
      {
        if (!(t.AtPole & (1u << j)))
        {
          us.push_back(t.U[j] - std::floor(t.U[j]));
        }
      }
    }
    std::sort(us.begin(), us.end());
    if (AroundPole(us.data(), us.size()))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> CutPeriodicSeams(vtkPolyData* input, bool inV, SeamCounts& counts)
{
  counts = SeamCounts();
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  vtkCellArray* polys = input->GetPolys();
  if (!tcoords || tcoords->GetNumberOfComponents() < 2)
  {
    return input;
  }
  const UV uv(tcoords);
  const std::vector<int> zeros(64, 0);
  ForEachCell(input->GetStrips(), false,
              [&](vtkIdType, vtkIdType npts, const vtkIdType* pts)
              { counts.SeamStrips += npts >= 3 && Extent(uv, npts, pts, 0) > kWrapExtent; });
  if (polys->GetNumberOfCells() == 0)
  {
    return input;
  }

  // Pass 1 (cheap, every cell): the cells that span more than half the
  // texture, and how many polygons use each point at v = 0 or 1.
  const bool homogeneous = polys->IsStorage64Bit() && polys->IsHomogeneous() == 3;
  std::vector<vtkIdType> wide, poleCells;
  std::unordered_map<vtkIdType, int> poleUses;
  if (homogeneous && sizeof(vtkIdType) == sizeof(vtkTypeInt64))
  {
    ClassifyTriangles(polys, uv, tcoords->GetNumberOfTuples(), inV, wide, poleCells, poleUses);
  }
  else
  {
    ForEachCell(polys, false,
                [&](vtkIdType c, vtkIdType npts, const vtkIdType* pts)
                {
                  if (npts < 3 || npts > 64)
                  {
                    return;
                  }
                  if (Extent(uv, npts, pts, 0) > kWrapExtent ||
                      (inV && Extent(uv, npts, pts, 1) > kWrapExtent))
                  {
                    wide.push_back(c);
                  }
                  bool pole = false;
                  for (vtkIdType k = 0; k < npts; ++k)
                  {
                    if (AtPole(uv, pts[k]))
                    {
                      ++poleUses[pts[k]];
                      pole = true;
                    }
                  }
                  if (pole)
                  {
                    poleCells.push_back(c);
                  }
                });
  }
  // A pole is a fan: at least three polygons round one point.
  if (wide.empty() &&
      std::none_of(poleUses.begin(), poleUses.end(),
                   [](const std::pair<const vtkIdType, int>& use) { return use.second > 2; }))
  {
    return input; // the common case: nothing wraps, no shared pole
  }
  // The mesh's majority orientation in uv, only when something may wrap.
  double majority = 1.0;
  if (!wide.empty())
  {
    vtkIdType positive = 0, negative = 0;
    ForEachCell(polys, homogeneous,
                [&](vtkIdType, vtkIdType npts, const vtkIdType* pts)
                {
                  if (npts >= 3 && npts <= 64)
                  {
                    const double area = SignedArea(uv, npts, pts, zeros.data(), zeros.data());
                    positive += area > 0.0;
                    negative += area < 0.0;
                  }
                });
    majority = positive >= negative ? 1.0 : -1.0;
  }

  // Pass 2: the corners of the cells that may change (their pointers are not
  // kept by the cell iterator).
  std::vector<vtkIdType> candidates(wide);
  candidates.insert(candidates.end(), poleCells.begin(), poleCells.end());
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::unordered_map<vtkIdType, std::vector<vtkIdType>> corners; // cell -> its point ids
  if (homogeneous && sizeof(vtkIdType) == sizeof(vtkTypeInt64))
  {
    const auto* ids =
      reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
    for (vtkIdType c : candidates)
    {
      corners.emplace(c, std::vector<vtkIdType>(ids + 3 * c, ids + 3 * c + 3));
    }
  }
  else
  {
    std::size_t next = 0;
    ForEachCell(polys, false,
                [&](vtkIdType c, vtkIdType npts, const vtkIdType* pts)
                {
                  if (next < candidates.size() && candidates[next] == c)
                  {
                    corners.emplace(c, std::vector<vtkIdType>(pts, pts + npts));
                    ++next;
                  }
                });
  }

  // Shared poles: each polygon its own pole point, at its mid-longitude.
  const std::unordered_set<vtkIdType> poles =
    FindPoles(uv, poleCells, poleUses, [&](vtkIdType c) { return corners[c]; });
  auto isPole = [&](vtkIdType p) { return poles.count(p) > 0; };
  // Seams: the cells oriented against the mesh that one period's shift of
  // their low corners turns right get copies of those corners.
  const vtkIdType numPoints = input->GetNumberOfPoints();
  std::vector<Copy> copies;
  std::unordered_map<vtkIdType, vtkIdType> seamCopy;           // 4 * point + shift -> new id
  std::unordered_map<vtkIdType, std::vector<vtkIdType>> remap; // cell -> new corner ids
  for (vtkIdType c : wide)
  {
    const std::vector<vtkIdType>& pts = corners[c];
    const vtkIdType npts = static_cast<vtkIdType>(pts.size());
    if (npts < 3 || npts > 64)
    {
      continue;
    }
    std::vector<int> su(npts, 0), sv(npts, 0);
    double flips = 1.0; // each wrapped axis turns the cell's uv orientation over
    for (int axis = 0; axis < (inV ? 2 : 1); ++axis)
    {
      std::vector<int>& shift = axis == 0 ? su : sv;
      if (Extent(uv, npts, pts.data(), axis) > kWrapExtent)
      {
        flips = -flips;
        for (vtkIdType k = 0; k < npts; ++k)
        {
          shift[k] = uv.At(pts[k], axis) < 0.5 ? 1 : 0;
        }
      }
    }
    if (SignedArea(uv, npts, pts.data(), zeros.data(), zeros.data()) * majority * flips <= 0.0)
    {
      continue; // not turned over as a wrapped cell is: a cell that really spans the texture
    }
    if (SignedArea(uv, npts, pts.data(), su.data(), sv.data()) * majority <= 0.0 ||
        Extent(uv, npts, pts.data(), 0, su.data()) > kWrapExtent ||
        (inV && Extent(uv, npts, pts.data(), 1, sv.data()) > kWrapExtent))
    {
      continue;
    }
    std::vector<vtkIdType> ids(pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const int code = su[k] + 2 * sv[k];
      if (code != 0 && !isPole(pts[k])) // a pole gets its own u below
      {
        auto made =
          seamCopy.emplace(4 * pts[k] + code, numPoints + static_cast<vtkIdType>(copies.size()));
        if (made.second)
        {
          copies.push_back({ pts[k], uv.At(pts[k], 0) + su[k], uv.At(pts[k], 1) + sv[k] });
        }
        ids[k] = made.first->second;
      }
    }
    remap[c] = ids;
    ++counts.SeamCells;
  }
  counts.SeamPoints = static_cast<vtkIdType>(copies.size());

  // Each pole polygon its own pole point at its mid-longitude: the first
  // keeps the pole's own point (nothing is left unused), the others get copies.
  auto coordinate = [&](vtkIdType id, int axis)
  {
    return id < numPoints ? uv.At(id, axis)
                          : (axis == 0 ? copies[id - numPoints].U : copies[id - numPoints].V);
  };
  std::unordered_map<vtkIdType, double> poleU; // pole point -> its first polygon's u
  for (vtkIdType c : poleCells)
  {
    const std::vector<vtkIdType>& pts = corners[c];
    auto moved = remap.find(c);
    std::vector<vtkIdType> ids = moved == remap.end() ? pts : moved->second;
    double u = 0.0;
    int others = 0;
    for (std::size_t j = 0; j < pts.size(); ++j)
    {
      if (!AtPole(uv, pts[j]))
      {
        u += coordinate(ids[j], 0);
        ++others;
      }
    }
    bool changed = false;
    for (std::size_t k = 0; k < pts.size() && others > 0; ++k)
    {
      if (!isPole(pts[k]))
      {
        continue;
      }
      if (poleU.emplace(pts[k], u / others).second)
      {
        ids[k] = pts[k];
      }
      else
      {
        ids[k] = numPoints + static_cast<vtkIdType>(copies.size());
        copies.push_back({ pts[k], u / others, uv.At(pts[k], 1) });
        ++counts.PolePoints;
      }
      changed = true;
    }
    if (changed)
    {
      remap[c] = ids;
    }
  }
  if (copies.empty())
  {
    return input;
  }

  // The output: the input's points and point data, then the copies, array
  // by array (InsertTuples), and the input's cells with the changed ones
  // replaced (point by point and cell by cell, this was most of the run on a
  // mesh with seams).
  auto output = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType numOut = numPoints + static_cast<vtkIdType>(copies.size());
  vtkNew<vtkIdList> sources, targets;
  sources->SetNumberOfIds(static_cast<vtkIdType>(copies.size()));
  targets->SetNumberOfIds(static_cast<vtkIdType>(copies.size()));
  for (std::size_t i = 0; i < copies.size(); ++i)
  {
    sources->SetId(static_cast<vtkIdType>(i), copies[i].Source);
    targets->SetId(static_cast<vtkIdType>(i), numPoints + static_cast<vtkIdType>(i));
  }
  vtkDataArray* inXYZ = input->GetPoints()->GetData();
  vtkNew<vtkPoints> points;
  points->SetDataType(inXYZ->GetDataType());
  points->SetNumberOfPoints(numOut);
  points->GetData()->InsertTuples(0, numPoints, 0, inXYZ);
  points->GetData()->InsertTuples(targets, sources, inXYZ);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, numOut);
  outPD->CopyData(inPD, 0, numPoints, 0);
  outPD->CopyData(inPD, sources, targets);
  vtkDataArray* outTCoords = outPD->GetTCoords();
  for (const auto& pole : poleU)
  {
    outTCoords->SetComponent(pole.first, 0, pole.second);
  }
  for (std::size_t i = 0; i < copies.size(); ++i)
  {
    const vtkIdType id = numPoints + static_cast<vtkIdType>(i);
    outTCoords->SetComponent(id, 0, copies[i].U);
    outTCoords->SetComponent(id, 1, copies[i].V);
  }
  vtkNew<vtkCellArray> newPolys;
  newPolys->DeepCopy(polys);
  for (const auto& changed : remap)
  {
    newPolys->ReplaceCellAtId(changed.first, static_cast<vtkIdType>(changed.second.size()),
                              changed.second.data());
  }
  output->SetPoints(points);
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->SetPolys(newPolys);
  output->SetStrips(input->GetStrips());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
  return output;
}
} // namespace planetshading
