// The filters module is usable where there is no OpenGL (pvbatch's data
// processing, a headless Python script): a pipeline of its three classes runs,
// and no OpenGL library nor rendering module is mapped into the process.
#include "PlanetLoadedLibraries.h"

#include "vtkDataArray.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkIcosphereSource.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTangentSpaceFilter.h"
#include "vtkTexturedSphereSource.h"

#include <iostream>

int TestFiltersWithoutOpenGL(int, char*[])
{
  vtkNew<vtkTexturedSphereSource> sphere;
  vtkNew<vtkTangentSpaceFilter> frames;
  frames->SetInputConnection(sphere->GetOutputPort());
  frames->Update();
  vtkNew<vtkIcosphereSource> ico;
  ico->Update();
  vtkNew<vtkImageData> height;
  height->SetDimensions(16, 8, 1);
  height->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkHeightMapToNormalMap> normals;
  normals->SetInputData(height);
  normals->Update();

  int failures = 0;
  vtkDataArray* tangents = frames->GetOutput()->GetPointData()->GetTangents();
  if (!tangents || tangents->GetNumberOfTuples() != frames->GetOutput()->GetNumberOfPoints() ||
    ico->GetOutput()->GetNumberOfPoints() == 0 ||
    normals->GetOutput()->GetNumberOfPoints() != 16 * 8)
  {
    std::cerr << "FAILED: the filters' pipeline gave no output\n";
    ++failures;
  }
  failures += planettest::CountOpenGLLoaded("the filters", "PlanetShadingFilters");
  std::cout << "filters without OpenGL: " << tangents->GetNumberOfTuples() << " tangents, "
            << ico->GetOutput()->GetNumberOfPoints() << " icosphere points\n";
  return failures == 0 ? 0 : 1;
}
