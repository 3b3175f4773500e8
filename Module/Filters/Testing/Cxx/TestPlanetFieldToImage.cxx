// vtkPlanetFieldToImage: a point field (linear in z, NaN in a cap) and a cell
// field (by the cell's side of the x = 0 plane) on an icosphere, resampled
// to an equirectangular image: each pixel the field at its direction mapped
// to 0..255 (within 1 level for the interpolated points, exactly for cells),
// NaN as NanValue, the longitude conventions (LongitudeAtX, LongitudeAtLeft)
// where they put +x; a missing array is an error naming it, not a crash.
#include "vtkPlanetFieldToImage.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIcosphereSource.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkExecutive.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

unsigned char At(vtkImageData* image, int i, int j)
{
  return *static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0));
}
} // namespace

int TestPlanetFieldToImage(int, char*[])
{
  vtkNew<vtkIcosphereSource> ico;
  ico->SetSubdivisions(5);
  ico->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(ico->GetOutput());
  vtkNew<vtkDoubleArray> height;
  height->SetName("height");
  height->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double z = mesh->GetPoint(p)[2];
    height->SetValue(p, z > 0.95 ? std::numeric_limits<double>::quiet_NaN() : 0.5 + 0.4 * z);
  }
  mesh->GetPointData()->AddArray(height);
  vtkNew<vtkDoubleArray> side;
  side->SetName("side");
  side->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double centre[3] = { 0, 0, 0 };
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      centre[0] += mesh->GetPoint(ids[k])[0] / n;
    }
    side->SetValue(c, centre[0] > 0 ? 1.0 : 0.0);
  }
  mesh->GetCellData()->AddArray(side);

  vtkNew<vtkPlanetFieldToImage> points;
  points->SetInputData(mesh);
  points->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "height");
  points->SetWidth(144);
  points->SetHeight(72);
  points->SetNanValue(7);
  points->Update();
  vtkImageData* image = points->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  Expect(dims[0] == 144 && dims[1] == 72 && image->GetNumberOfScalarComponents() == 1,
    "a 144 x 72 one-channel image");
  int worst = 0, nans = 0, cap = 0;
  for (int j = 0; j < 72; ++j)
  {
    const double lat = (-90.0 + 180.0 * (j + 0.5) / 72) * M_PI / 180.0;
    for (int i = 0; i < 144; ++i)
    {
      const int v = At(image, i, j);
      if (std::sin(lat) > 0.97)
      {
        ++cap;
        nans += v == 7;
        continue;
      }
      if (std::sin(lat) > 0.93)
      {
        continue; // the cap's edge: points on both sides of it
      }
      worst = std::max(worst, std::abs(v - static_cast<int>(std::lround(255 * (0.5 + 0.4 * std::sin(lat))))));
    }
  }
  Expect(worst <= 1, "point field: each pixel the field at its direction within 1 level (worst " +
      std::to_string(worst) + ")");
  Expect(cap > 0 && nans == cap, "NaN: the NanValue (" + std::to_string(nans) + " of " +
      std::to_string(cap) + " pixels in the cap)");

  vtkNew<vtkPlanetFieldToImage> cells;
  cells->SetInputData(mesh);
  cells->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "side");
  cells->SetWidth(36);
  cells->SetHeight(18);
  cells->Update();
  // Longitude 0 (the column right of the middle) along +x; 180 (the edges) along -x.
  Expect(At(cells->GetOutput(), 18, 9) == 255 && At(cells->GetOutput(), 0, 9) == 0 &&
      At(cells->GetOutput(), 35, 9) == 0,
    "cell field, longitude 0 along +x: +x in the middle, -x at the edges");
  cells->SetLongitudeAtX(-180.0); // vtkTexturedSphereSource's frame
  cells->Update();
  Expect(At(cells->GetOutput(), 18, 9) == 0 && At(cells->GetOutput(), 0, 9) == 255,
    "cell field, longitude -180 along +x: +x at the edges");
  cells->SetLongitudeAtLeft(0.0);
  cells->Update();
  Expect(At(cells->GetOutput(), 18, 9) == 255 && At(cells->GetOutput(), 0, 9) == 0,
    "the image's left edge at 0: 180 (+x) in the middle");

  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkPlanetFieldToImage> missing;
  missing->AddObserver(vtkCommand::ErrorEvent, errors);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  missing->SetInputData(mesh);
  missing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nothing");
  missing->Update();
  Expect(errors->GetError() && errors->GetErrorMessage().find("nothing") != std::string::npos,
    "a missing array: an error naming it (" + errors->GetErrorMessage() + ")");
  return failures == 0 ? 0 : 1;
}
