// Seam welding: coincident points that agree get one normal and one tangent
// frame (PlanetFrameBuilder.h; the coincident points from PlanetCoincidentPoints).
#include "PlanetFrameBuilder.h"

#include "PlanetCoincidentPoints.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace planetshading
{
template <typename PT, typename UT, typename NT>
void TangentSpaceBuilder<PT, UT, NT>::FindCoincidentPoints()
{
  // The candidates come from the sums (SumRange).
  Coincident = planetshading::FindCoincidentPoints(P, NumInputPoints, SplitSource,
                                                   kWeldPositionRelative, &WeldCandidates);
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
        sum.Seen |= F[v].Seen & SEEN_SIGNS;
      }
      for (vtkIdType v : members)
      {
        F[v] = sum;
      }
      C.Welded += static_cast<vtkIdType>(members.size());
    }
  }
}

#define PLANET_INSTANTIATE(P, U, N)                                                                \
  template void TangentSpaceBuilder<P, U, N>::FindCoincidentPoints();                              \
  template void TangentSpaceBuilder<P, U, N>::WeldNormals();                                       \
  template void TangentSpaceBuilder<P, U, N>::WeldTangents();
PLANET_FOR_EACH_FRAME_BUILDER(PLANET_INSTANTIATE)
#undef PLANET_INSTANTIATE
} // namespace planetshading
