// Built against an installed PlanetShading: frames on a sphere, and a mapper
// object (its composer's code for a day-only Earth), without a window.
#include "vtkPlanetMapper.h"
#include "vtkPlanetShaderComposer.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTexturedSphereSource.h"

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkTexturedSphereSource> sphere;
  vtkNew<vtkTangentSpaceFilter> frames;
  frames->SetInputConnection(sphere->GetOutputPort());
  frames->GlobalWarningDisplayOff();
  frames->Update();
  vtkDataArray* t = frames->GetOutput()->GetPointData()->GetTangents();
  double v[3];
  t->GetTuple(10, v);
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  vtkNew<vtkPlanetMapper> mapper;
  vtkNew<vtkPlanetShaderComposer> composer;
  composer->DayLayerOn();
  const bool ok = t && std::abs(length - 1.0) < 1e-6 &&
    composer->GetFragmentImplementation().find("planetDay") != std::string::npos &&
    std::string(vtkPlanetMapper::GetTextureName(vtkPlanetMapper::DAY)) == "planetDay";
  std::cout << (ok ? "downstream: ok" : "downstream: FAILED") << " (" << t->GetNumberOfTuples()
            << " tangents, |t10| = " << length << ")\n";
  return ok ? 0 : 1;
}
