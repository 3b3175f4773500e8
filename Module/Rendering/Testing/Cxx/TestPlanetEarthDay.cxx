// The Earth with all four layers, day side: the seed's scene (sun at
// (15,15,15), white light and material), the planet turned so that Africa and
// Europe face the sun, seen from the sun's side.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"

int TestPlanetEarthDay(int argc, char* argv[])
{
  planet_test::Scene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  // Sun at (15,15,15): world longitude 45 deg; turn longitude 20 E there.
  scene.RotatePlanet(45.0 - 180.0 - 20.0);
  scene.LookFrom(20, 25);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
