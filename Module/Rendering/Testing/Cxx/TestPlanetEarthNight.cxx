// The Earth's night side over Europe and Africa: city lights where there are
// no clouds, the lit crescent of the far side at the limb.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"

int TestPlanetEarthNight(int argc, char* argv[])
{
  planet_test::Scene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  scene.Mapper->SetNightLightGain(3.0);
  scene.LookFrom(15, 35);
  scene.SunFrom(15 - 150, -10);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
