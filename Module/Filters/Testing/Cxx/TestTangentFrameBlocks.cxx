// The frame builder's vector path against its scalar one: FramesOf computes
// blocks of triangle frames two triangles per vector and must give exactly
// what FrameOf gives one triangle at a time (every field, every bit), for
// every weighting, with and without input normals, for float and double
// inputs, and for triangles that the fast path hands back to FrameOf (zero
// area, zero uv determinant, NaN, infinities, 1e-200 and 1e+200 coordinates)
// mixed into the same blocks as ordinary ones; 1e-30 and 1e+30 coordinates
// stay on the vector path. Then the whole filter: its output (tangents,
// binormals, normals, every bit) with each vector width against FrameOf
// alone (lanes 1), on the same meshes and on ones whose sums or normals
// leave the usual range.
#include "PlanetFrameBuilder.h"
#include "PlanetTriangleList.h"
#include "TangentTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTangentSpaceFilter.h"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using namespace planetshading;
using tangent_test::ScalePointsToDouble;
using tangent_test::TexturedSphere;

namespace
{
bool SameFrame(const TriangleFrame& a, const TriangleFrame& b)
{
  return std::memcmp(&a.T, &b.T, sizeof(a.T)) == 0 &&
    std::memcmp(&a.FaceNormal, &b.FaceNormal, sizeof(a.FaceNormal)) == 0 &&
    std::memcmp(a.CornerWeight, b.CornerWeight, sizeof(a.CornerWeight)) == 0 &&
    std::memcmp(&a.TanLength, &b.TanLength, sizeof(a.TanLength)) == 0 && a.Sign == b.Sign &&
    a.State == b.State;
}

/// A 48x24 sphere in double precision (points scaled by `scale`).
vtkSmartPointer<vtkPolyData> DoubleSphere(double scale)
{
  auto mesh = TexturedSphere(48, 24);
  ScalePointsToDouble(mesh, scale);
  vtkNew<vtkDoubleArray> uv;
  uv->DeepCopy(mesh->GetPointData()->GetTCoords());
  mesh->GetPointData()->SetTCoords(uv);
  vtkNew<vtkDoubleArray> normals;
  normals->DeepCopy(mesh->GetPointData()->GetNormals());
  mesh->GetPointData()->SetNormals(normals);
  return mesh;
}

/// The same with every 23rd triangle's first corner spoiled one way or
/// another among its ordinary neighbours.
vtkSmartPointer<vtkPolyData> SpoiledSphere(double scale)
{
  auto mesh = DoubleSphere(scale);
  vtkPoints* points = mesh->GetPoints();
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 3, k = 0; c < mesh->GetNumberOfPolys(); c += 23, ++k)
  {
    mesh->GetCellPoints(c, npts, pts);
    switch (k % 7)
    {
      case 0: // zero area
        points->SetPoint(pts[0], points->GetPoint(pts[1]));
        break;
      case 1: // zero uv determinant
        uv->SetTuple(pts[0], uv->GetTuple(pts[1]));
        break;
      case 2:
        points->SetPoint(pts[0], nan, 0.0, 0.0);
        break;
      case 3:
        uv->SetTuple2(pts[0], inf, 0.5);
        break;
      case 4: // a normal against the winding: the other handedness
        normals->SetTuple3(pts[0], -3.0, -3.0, -3.0);
        break;
      case 5:
        normals->SetTuple3(pts[0], nan, 0.0, 1.0);
        break;
      default: // facing exactly 0: the sign follows the uv orientation alone
        for (vtkIdType j = 0; j < npts; ++j)
        {
          normals->SetTuple3(pts[j], 0.0, 0.0, 0.0);
        }
        break;
    }
  }
  return mesh;
}

/// Compares every block of every triangle; returns the mismatches and counts
/// the frames FrameOf reports as not used (which must occur).
template <typename PT, typename UT, typename NT>
int CompareBlocks(const PT* p, const UT* uv, int uvStride, const NT* n, vtkIdType numPoints,
                  const TriangleList& tris, int weighting, vtkIdType& notUsed)
{
  TangentSpaceBuilder<PT, UT, NT> builder(p, uv, uvStride, n, numPoints, tris, weighting);
  int mismatches = 0;
  FrameBlock frames;
  for (vtkIdType first = 0; first < tris.Count; first += kFrameBlock)
  {
    const int count = static_cast<int>(std::min<vtkIdType>(kFrameBlock, tris.Count - first));
    builder.FramesOf(first, count, frames);
    for (int i = 0; i < count; ++i)
    {
      const TriangleFrame one = builder.FrameOf(first + i, true);
      notUsed += one.State != TriangleFrame::USED;
      if (!SameFrame(frames.Get(i), one))
      {
        ++mismatches;
      }
    }
  }
  return mismatches;
}

/// The filter's output arrays, byte by byte, with `lanes` per vector;
/// `glTF`: 4-component tangents and no binormals (the other output layout
/// that the vectors write); `fastest`: without weld, split or seam cut (the
/// sums' loop without edge parity).
std::string FilterBytes(vtkPolyData* mesh, int weighting, int lanes, bool glTF = false,
                        bool fastest = false)
{
  SetFrameBlockLanes(lanes);
  vtkNew<vtkTangentSpaceFilter> f;
  f->SetInputData(mesh);
  f->SetWeighting(weighting);
  f->SetWeldSeams(!fastest);
  f->SetSplitMirroredVertices(!fastest);
  f->SetCutPeriodicSeams(!fastest);
  f->SetTangentsWithHandedness(glTF);
  f->SetComputeBinormals(!glTF);
  f->GlobalWarningDisplayOff(); // the spoiled triangles are reported
  f->Update();
  std::string bytes;
  for (const char* name : { "Tangents", "Binormals", "Normals" })
  {
    vtkDataArray* a = f->GetOutput()->GetPointData()->GetArray(name);
    if (a)
    {
      bytes.append(static_cast<const char*>(a->GetVoidPointer(0)),
                   a->GetNumberOfValues() * a->GetDataTypeSize());
    }
    bytes += '|';
  }
  return bytes;
}

template <typename T>
const T* Pointer(vtkDataArray* a)
{
  return a ? static_cast<const T*>(a->GetVoidPointer(0)) : nullptr;
}
} // namespace

int TestTangentFrameBlocks(int, char*[])
{
  int failures = 0;
  auto check = [&failures](bool ok, const std::string& what)
  {
    std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
    failures += !ok;
  };
  // Both vector widths: two triangles per vector (SSE2, every x86-64), and
  // four (AVX2) where this processor has it.
  for (int requested : { 2, 4 })
  {
    SetFrameBlockLanes(requested);
    if (FrameBlockLanes() != requested)
    {
      std::cout << "skip " << requested << " lanes: not on this processor\n";
      continue;
    }
    const std::string lanes = std::to_string(requested) + " lanes, ";
    const char* weightings[3] = { "Uniform", "Area", "Angle" };
    for (double scale : { 1.0, 1e-30, 1e+30, 1e-200, 1e+200 })
    {
      auto mesh = SpoiledSphere(scale);
      TriangleList tris;
      tris.Build(mesh);
      const vtkIdType np = mesh->GetNumberOfPoints();
      const double* p = Pointer<double>(mesh->GetPoints()->GetData());
      const double* uv = Pointer<double>(mesh->GetPointData()->GetTCoords());
      const double* n = Pointer<double>(mesh->GetPointData()->GetNormals());
      // Products of 1e+-200 coordinates overflow or vanish: every frame there
      // comes from FrameOf; at 1e+-30 and 1 most take the vector path, the
      // spoiled ones and their neighbours (14-17 %) FrameOf.
      const bool extreme = scale < 1e-100 || scale > 1e100;
      char name[64];
      std::snprintf(name, sizeof(name), "double sphere x %g", scale);
      for (int w = 0; w < 3; ++w)
      {
        for (bool withNormals : { true, false })
        {
          vtkIdType notUsed = 0;
          const int mismatches =
            CompareBlocks(p, uv, 2, withNormals ? n : nullptr, np, tris, w, notUsed);
          const bool mixed =
            extreme ? notUsed == tris.Count : notUsed > tris.Count / 10 && notUsed < tris.Count / 2;
          check(mismatches == 0 && mixed,
                lanes + std::string(name) + ", " + weightings[w] +
                  (withNormals ? ", input normals" : ", no normals") + ": " +
                  std::to_string(mismatches) + " of " + std::to_string(tris.Count) +
                  " frames differ (" + std::to_string(notUsed) + " not used)");
        }
      }
    }

    // The float sphere as vtkTexturedSphereSource makes it, with its 2-component
    // float coordinates and float normals.
    auto sphere = TexturedSphere(64, 32);
    TriangleList tris;
    tris.Build(sphere);
    for (int w = 0; w < 3; ++w)
    {
      vtkIdType notUsed = 0;
      const int mismatches = CompareBlocks(Pointer<float>(sphere->GetPoints()->GetData()),
                                           Pointer<float>(sphere->GetPointData()->GetTCoords()), 2,
                                           Pointer<float>(sphere->GetPointData()->GetNormals()),
                                           sphere->GetNumberOfPoints(), tris, w, notUsed);
      check(mismatches == 0,
            lanes + "float sphere, " + weightings[w] + ": " + std::to_string(mismatches) + " of " +
              std::to_string(tris.Count) + " frames differ");
    }
  }

  // The whole filter, every vector width against FrameOf alone.
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes;
  for (double scale : { 1.0, 1e-30, 1e+30 })
  {
    char name[64];
    std::snprintf(name, sizeof(name), "double sphere x %g", scale);
    meshes.emplace_back(name, SpoiledSphere(scale));
  }
  // Sums (tangents of about 1e+150 and 1e-150: uv scaled against the points)
  // and input normals (1e+-150, on a sphere whose normals are all usable, so
  // that they are read, not repaired) that need the scaled normalisations.
  auto scaled = [](double points, double uv, double normals, bool spoiled = true)
  {
    // Unspoiled: usable input normals everywhere, so that they are read.
    auto mesh = spoiled ? SpoiledSphere(points) : DoubleSphere(points);
    for (auto* a : { mesh->GetPointData()->GetTCoords(), mesh->GetPointData()->GetNormals() })
    {
      const double by = a == mesh->GetPointData()->GetTCoords() ? uv : normals;
      double* v = static_cast<double*>(a->GetVoidPointer(0));
      for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      {
        v[i] *= by;
      }
    }
    return mesh;
  };
  meshes.emplace_back("double sphere, points x 1e+60, uv x 1e-90", scaled(1e60, 1e-90, 1.0));
  meshes.emplace_back("double sphere, points x 1e-60, uv x 1e+90", scaled(1e-60, 1e90, 1.0));
  meshes.emplace_back("double sphere, normals x 1e-150", scaled(1.0, 1.0, 1e-150, false));
  meshes.emplace_back("double sphere, normals x 1e+150", scaled(1.0, 1.0, 1e150, false));
  meshes.emplace_back("float sphere", TexturedSphere(64, 32));
  const char* weightings[3] = { "Uniform", "Area", "Angle" };
  for (const auto& m : meshes)
  {
    // The three weightings, Angle in the glTF layout, then Uniform and Area
    // without weld, split or seam cut.
    for (int w = 0; w < 6; ++w)
    {
      const bool glTF = w == 3, fastest = w > 3;
      const int weighting = glTF ? 2 : fastest ? w - 4 : w;
      const std::string scalar = FilterBytes(m.second, weighting, 1, glTF, fastest);
      for (int requested : { 2, 4 })
      {
        SetFrameBlockLanes(requested);
        if (FrameBlockLanes() != requested)
        {
          continue;
        }
        // The fastest modes with one thread too, where the sums take whole
        // blocks at once (every corner is the thread's).
        for (int threads : { 2, 1 })
        {
          if (threads == 1 && !fastest)
          {
            continue;
          }
          vtkSMPTools::Initialize(threads);
          check(FilterBytes(m.second, weighting, requested, glTF, fastest) == scalar &&
                  scalar.size() > 3,
                "filter output, " + m.first + ", " + weightings[weighting] +
                  (glTF ? " (4-component tangents, no binormals)" : "") +
                  (fastest ? " (no weld, split or seam cut)" : "") + ", " +
                  std::to_string(requested) + " lanes, " + std::to_string(threads) +
                  (threads == 1 ? " thread" : " threads") +
                  ": the same bytes as FrameOf's alone (" + std::to_string(scalar.size()) + ")");
        }
        vtkSMPTools::Initialize(2);
      }
    }
  }
  SetFrameBlockLanes(0);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
