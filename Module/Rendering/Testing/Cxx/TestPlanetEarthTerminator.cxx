// A view across the terminator: day over Africa on the right, twilight band,
// city lights of Europe and the Americas' east coast on the left.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"

int TestPlanetEarthTerminator(int argc, char* argv[])
{
  planet_test::Scene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  scene.Mapper->SetNightLightGain(3.0);
  scene.LookFrom(0, 30);
  scene.SunFrom(90, 5);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
