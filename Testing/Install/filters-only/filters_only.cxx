// Built against an installed PlanetShading's Filters component alone: frames
// on a sphere, with no OpenGL library loaded.
#include "PlanetLoadedLibraries.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTangentSpaceFilter.h"
#include "vtkTexturedSphereSource.h"

#include <iostream>

int main()
{
  vtkNew<vtkTexturedSphereSource> sphere;
  vtkNew<vtkTangentSpaceFilter> frames;
  frames->SetInputConnection(sphere->GetOutputPort());
  frames->Update();
  vtkDataArray* t = frames->GetOutput()->GetPointData()->GetTangents();
  const auto gl = planettest::LoadedLibrariesNamed(planettest::OpenGLLibraryNames());
  for (const std::string& library : gl)
  {
    std::cout << "filters only: FAILED: loaded " << library << "\n";
  }
  const bool ok = t && t->GetNumberOfTuples() > 0 && gl.empty() &&
    planettest::LoadedLibrariesReadable();
  std::cout << (ok ? "filters only: ok" : "filters only: FAILED") << "\n";
  return ok ? 0 : 1;
}
