// The Moon, normal-mapped (Stellarium's tangent-space map): the near side lit
// from the east and from the west, and the southern highlands lit from the
// north and from the south, each at a low angle, so relief shows: the inner
// wall of a crater that faces the sun is bright, the one facing away dark.
// Stellarium's map stores green pointing down the image (-v, the DirectX
// convention): with green taken as +v the craters look like domes under a
// northern sun, so the test sets NormalMapGreenUp off.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"

int TestPlanetMoon(int argc, char* argv[])
{
  planet_test::Scene scene(600, 600);
  auto color = planet_test::ReadImage(argc, argv, "Textures/moon_color.jpg");
  auto normals = planet_test::ReadImage(argc, argv, "Textures/moon_normal.png");
  if (!color || !normals)
  {
    return EXIT_FAILURE;
  }
  scene.SetLayer(vtkPlanetMapper::DAY, color);
  scene.SetLayer(vtkPlanetMapper::NORMAL_MAP, normals);
  scene.Mapper->SetNormalMapGreenUp(false);
  const planet_test::Scene::View views[4] = {
    { 0, 0, 75, 0 }, { 0, 0, -75, 0 }, { 10, -35, 10, 55 }, { 10, -35, 10, -125 }
  };
  scene.UseFourViews(views);
  scene.Render();
  if (!scene.Mapper->GetLayerUsed(vtkPlanetMapper::NORMAL_MAP))
  {
    std::cerr << "FAILED: the normal map was not used\n";
    return EXIT_FAILURE;
  }
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
