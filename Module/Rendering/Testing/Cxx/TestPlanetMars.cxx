// Mars, normal-mapped with a map derived from its albedo as a height proxy
// (vtkHeightMapToNormalMap; Debian ships no Mars normal map): two views, each
// lit from the east and from the west at a low angle.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"
#include "vtkHeightMapToNormalMap.h"

int TestPlanetMars(int argc, char* argv[])
{
  planet_test::Scene scene(600, 600);
  auto color = planet_test::ReadImage(argc, argv, "Textures/mars_color.jpg");
  if (!color)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkHeightMapToNormalMap> relief;
  relief->SetInputData(color);
  relief->SetHeightScale(0.004);
  relief->Update();
  scene.SetLayer(vtkPlanetMapper::DAY, color);
  scene.SetLayer(vtkPlanetMapper::NORMAL_MAP, relief->GetOutput());
  const planet_test::Scene::View views[4] = {
    { -60, 0, 15, 0 }, { -60, 0, -135, 0 }, { 70, 20, 145, 10 }, { 70, 20, -5, 10 }
  };
  scene.UseFourViews(views);
  scene.Render();
  return planet_test::CompareWithBaseline(argc, argv, scene.Window);
}
