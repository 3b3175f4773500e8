// Mars with its dusty atmosphere (the Mars preset: red-weighted Rayleigh and
// dust Mie) and Lunar-Lambert photometry, as PlanetViewer shows it.
#include "PlanetAtmosphereScene.h"
#include "PlanetRegressionTest.h"

int TestPlanetAtmosphereMars(int argc, char* argv[])
{
  planet_test::AtmosphereScene scene(400, 400, 256);
  auto color = planet_test::ReadImage(argc, argv, "Textures/mars_color.jpg");
  if (!color)
  {
    return EXIT_FAILURE;
  }
  scene.SetLayer(vtkPlanetMapper::DAY, color);
  scene.Mapper->SetPhotometryToLunarLambert();
  scene.Atmosphere->SetMarsPreset();
  double camera[3];
  planet_test::GeoDirection(-60, 10, camera);
  for (double& c : camera)
  {
    c *= 4.4;
  }
  const double centre[3] = { 0, 0, 0 };
  scene.Camera(camera, centre, 30.0);
  scene.SunAbove(-10, 0);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
