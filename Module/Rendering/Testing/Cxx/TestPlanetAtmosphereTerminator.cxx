// The Earth at the terminator with its atmosphere: the air over the
// twilight zone reddens and the night-side limb goes dark, from the model
// alone (nothing is painted). Sun low over the Indian Ocean's eastern edge.
#include "PlanetAtmosphereScene.h"
#include "PlanetRegressionTest.h"

int TestPlanetAtmosphereTerminator(int argc, char* argv[])
{
  planet_test::AtmosphereScene scene(400, 400, 256);
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  double camera[3];
  planet_test::GeoDirection(80, 10, camera);
  for (double& c : camera)
  {
    c *= 4.4;
  }
  const double centre[3] = { 0, 0, 0 };
  scene.Camera(camera, centre, 30.0);
  scene.SunAbove(170, 5); // the terminator near 80 E, across the disc
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
