// A cloud-heavy region seen closer: the storm belt of the southern ocean and
// the clouds over the Atlantic, lit by a low sun from the north-east.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"

int TestPlanetEarthClouds(int argc, char* argv[])
{
  planet_test::Scene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  scene.LookFrom(-20, -40, 2.6);
  scene.SunFrom(30, 10);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
