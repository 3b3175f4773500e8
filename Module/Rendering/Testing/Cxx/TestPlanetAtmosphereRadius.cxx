// The atmosphere's radius from the data (vtkPlanetAtmosphere::
// SetModelRadiusFromData): the same Earth as a unit sphere and scaled to 6371
// (a model grid in kilometres), seen from the same place in radii, draws the
// same image, air and sky shell included, without a warning; the atmosphere's
// ModelRadius is then the mesh's. Without it, the 6371 km mesh gets the
// warning that names SetModelRadiusFromData.
#include "PlanetAtmosphereScene.h"

#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

namespace
{
/// The scene's sphere, frames and camera scaled by `scale`; the image.
vtkSmartPointer<vtkImageData> Draw(planet_test::AtmosphereScene& s, double scale,
                                   vtkTest::ErrorObserver* warnings)
{
  vtkNew<vtkTransform> grow;
  grow->Scale(scale, scale, scale);
  vtkNew<vtkTransformFilter> scaled;
  scaled->SetTransform(grow);
  scaled->SetInputConnection(s.Frames->GetOutputPort());
  s.Mapper->SetInputConnection(scaled->GetOutputPort());
  s.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  const double position[3] = { 3.2 * scale, -1.2 * scale, 1.0 * scale }, focal[3] = { 0, 0, 0 };
  s.Camera(position, focal, 30.0);
  s.Render(); // the first frame measures the mesh
  s.Renderer->ResetCameraClippingRange();
  return s.Capture();
}
} // namespace

int TestPlanetAtmosphereRadius(int argc, char* argv[])
{
  using planet_test::Expect;
  planet_test::AtmosphereScene unit(240, 240, 96);
  unit.LoadEarth(argc, argv);
  unit.SunAbove(-40, 10);
  vtkNew<vtkTest::ErrorObserver> unitWarnings;
  auto reference = Draw(unit, 1.0, unitWarnings);

  planet_test::AtmosphereScene km(240, 240, 96);
  km.LoadEarth(argc, argv);
  km.SunAbove(-40, 10);
  km.Atmosphere->ModelRadiusFromDataOn();
  vtkNew<vtkTest::ErrorObserver> kmWarnings;
  auto scaled = Draw(km, 6371.0, kmWarnings);
  vtkIdType over = 0;
  const int worst = planet_test::MaxDifference(reference, scaled, 2, &over);
  Expect(!kmWarnings->GetWarning(), "radius from the data: no warning (" +
      kmWarnings->GetWarningMessage() + ")");
  Expect(std::abs(km.Atmosphere->GetModelRadius() / 6371.0 - 1.0) < 1e-3,
    "radius from the data: ModelRadius " + std::to_string(km.Atmosphere->GetModelRadius()));
  Expect(over <= reference->GetNumberOfPoints() * 3 / 1000,
    "the 6371 km Earth draws the unit Earth's image (largest difference " + std::to_string(worst) +
      " levels, " + std::to_string(over) + " values over 2)");

  planet_test::AtmosphereScene fixed(240, 240, 96);
  fixed.LoadEarth(argc, argv);
  vtkNew<vtkTest::ErrorObserver> fixedWarnings;
  Draw(fixed, 6371.0, fixedWarnings);
  Expect(fixedWarnings->GetWarning() &&
      fixedWarnings->GetWarningMessage().find("SetModelRadiusFromData") != std::string::npos,
    "ModelRadius 1 on a 6371 km mesh: the warning names the fix");
  return planet_test::Failures() == 0 ? 0 : 1;
}
