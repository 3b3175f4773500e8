// The Earth's day-side limb with its atmosphere: all four layers, the sky
// shell and the aerial perspective, seen from 640 km over the western
// Pacific towards the horizon, the sun 50 degrees high over it.
#include "PlanetAtmosphereScene.h"
#include "PlanetRegressionTest.h"

int TestPlanetAtmosphereLimb(int argc, char* argv[])
{
  planet_test::AtmosphereScene scene(400, 400, 256);
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  double camera[3], sun[3];
  planet_test::GeoDirection(150, 15, camera);
  planet_test::GeoDirection(170, 50, sun);
  double horizon[3];
  planet_test::GeoDirection(175, 15, horizon);
  for (int i = 0; i < 3; ++i)
  {
    camera[i] *= 1.1;
    horizon[i] *= 1.01;
  }
  scene.Camera(camera, horizon, 25.0);
  scene.SunTowards(sun);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
