// Helpers shared by the tangent-space tests: small meshes with known frames
// and checks that print what failed.
#ifndef TangentTestUtilities_h
#define TangentTestUtilities_h

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTextureMapToSphere.h"
#include "vtkTexturedSphereSource.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

// PLANET_ASAN: built with AddressSanitizer, which reserves terabytes of
// address space and under which the filter maps no block.
#if defined(__SANITIZE_ADDRESS__)
#define PLANET_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PLANET_ASAN 1
#endif
#endif

namespace tangent_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
  return ok;
}

struct Vec
{
  double x, y, z;
};

inline double Dot(const Vec& a, const Vec& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double Norm(const Vec& a)
{
  return std::sqrt(Dot(a, a));
}

inline Vec Tuple(vtkDataArray* a, vtkIdType i)
{
  double t[4] = { 0, 0, 0, 0 };
  a->GetTuple(i, t);
  return { t[0], t[1], t[2] };
}

/// Angle in degrees between two vectors (atan2 form, accurate near 0).
inline double AngleDeg(const Vec& a, const Vec& b)
{
  const Vec c{ a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
  return std::atan2(Norm(c), Dot(a, b)) * 180.0 / M_PI;
}

/// Every tuple of a 3+ component array is finite and of unit length.
inline bool AllFiniteUnit(vtkDataArray* a, double tol = 1e-5)
{
  if (!a)
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const Vec v = Tuple(a, i);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) ||
        std::abs(Norm(v) - 1.0) > tol)
    {
      std::cerr << "  tuple " << i << " of " << (a->GetName() ? a->GetName() : "?") << " = (" << v.x
                << ", " << v.y << ", " << v.z << ")\n";
      return false;
    }
  }
  return true;
}

/// Two triangles per quad of an nx x ny lattice of points numbered row by row.
inline vtkSmartPointer<vtkCellArray> LatticeTriangles(int nx, int ny)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const vtkIdType a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  return polys;
}

/// A grid of nx x ny points on the plane z = 0 over [0,1]^2, in triangles,
/// u = x (or 1 - x when mirrored), v = y, scaled by `scale`.
inline vtkSmartPointer<vtkPolyData> MakeGrid(int nx, int ny, bool mirroredU = false,
                                             double scale = 1.0, int pointType = VTK_DOUBLE)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataType(pointType);
  vtkNew<vtkFloatArray> tc;
  tc->SetNumberOfComponents(2);
  tc->SetName("TCoords");
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double x = double(i) / (nx - 1), y = double(j) / (ny - 1);
      pts->InsertNextPoint(x * scale, y * scale, 0.0);
      tc->InsertNextTuple2(mirroredU ? 1.0 - x : x, y);
    }
  }
  pd->SetPoints(pts);
  pd->SetPolys(LatticeTriangles(nx, ny));
  pd->GetPointData()->SetTCoords(tc);
  return pd;
}

/// vtkTexturedSphereSource's sphere (float points, uv and normals), copied.
inline vtkSmartPointer<vtkPolyData> TexturedSphere(int theta, int phi)
{
  vtkNew<vtkTexturedSphereSource> s;
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  s->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(s->GetOutput());
  return pd;
}

/// vtkSphereSource's sphere mapped by vtkTextureMapToSphere about the origin:
/// with PreventSeam off, a column of cells wraps from u = 1 back to 0, and
/// the poles are points that their fans share.
inline vtkSmartPointer<vtkPolyData> MappedSphere(int theta, int phi, bool preventSeam)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  vtkNew<vtkTextureMapToSphere> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->SetPreventSeam(preventSeam);
  map->AutomaticSphereGenerationOff();
  map->SetCenter(0, 0, 0);
  map->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(map->GetOutput());
  return mesh;
}

/// Replaces the mesh's points with double-precision ones times `scale`.
inline void ScalePointsToDouble(vtkPolyData* pd, double scale)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    const double* p = pd->GetPoint(i);
    pts->SetPoint(i, p[0] * scale, p[1] * scale, p[2] * scale);
  }
  pd->SetPoints(pts);
}

/// A torus (radii 1 and 0.3) with u around the ring and v around the tube,
/// both from 0 to 1 with a seam column and row of their own.
inline vtkSmartPointer<vtkPolyData> MakeTorus(int nu, int nv)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> tc;
  tc->SetNumberOfComponents(2);
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      const double u = double(i) / nu, v = double(j) / nv;
      const double a = 2 * M_PI * u, b = 2 * M_PI * v, r = 1.0 + 0.3 * std::cos(b);
      pts->InsertNextPoint(r * std::cos(a), r * std::sin(a), 0.3 * std::sin(b));
      tc->InsertNextTuple2(u, v);
    }
  }
  pd->SetPoints(pts);
  pd->SetPolys(LatticeTriangles(nu + 1, nv + 1));
  pd->GetPointData()->SetTCoords(tc);
  return pd;
}
} // namespace tangent_test

#endif
