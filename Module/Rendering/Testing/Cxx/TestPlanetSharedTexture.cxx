// One vtkTexture for two layers of different colour spaces (a grey cloud image
// as its own density mask, as scripts often do): vtkPlanetMapper::SetLayerTexture
// gives the second layer a texture of its own, so the picture is that of two
// textures of the image, level for level. Put on the property directly, the
// shared texture keeps the first layer's colour space (it is not switched,
// and so uploaded again, every frame) and one warning says so.
#include "PlanetTestScene.h"

#include "vtkTestErrorObserver.h"

int TestPlanetSharedTexture(int argc, char* argv[])
{
  using planet_test::Expect;
  planet_test::Scene scene(240, 240, 64);
  auto day = planet_test::ReadImage(argc, argv, "Textures/earth_day.jpg");
  auto clouds = planet_test::ReadImage(argc, argv, "Textures/earth_clouds.jpg");
  if (!day || !clouds)
  {
    return 1;
  }
  scene.SetLayer(vtkPlanetMapper::DAY, day);
  scene.SetLayer(vtkPlanetMapper::CLOUDS, clouds);
  scene.SetLayer(vtkPlanetMapper::CLOUD_MASK, clouds); // a texture of its own
  auto twoTextures = scene.Capture();

  vtkNew<vtkTexture> shared;
  shared->SetInputData(clouds);
  vtkProperty* property = scene.Actor->GetProperty();
  vtkPlanetMapper::SetLayerTexture(property, vtkPlanetMapper::CLOUDS, shared);
  vtkPlanetMapper::SetLayerTexture(property, vtkPlanetMapper::CLOUD_MASK, shared);
  auto oneTexture = scene.Capture();
  Expect(property->GetTexture("planetClouds") == shared.Get() &&
      property->GetTexture("planetCloudMask") != shared.Get(),
    "SetLayerTexture gives the mask a texture of its own");
  Expect(shared->GetUseSRGBColorSpace() &&
      !property->GetTexture("planetCloudMask")->GetUseSRGBColorSpace(),
    "the clouds sampled as sRGB, the mask linearly");
  vtkIdType over = 0;
  const int worst = planet_test::MaxDifference(twoTextures, oneTexture, 0, &over);
  Expect(worst == 0, "one texture set for both layers draws as two textures (max difference " +
      std::to_string(worst) + " levels, " + std::to_string(over) + " values)");
  // Set again, the mask keeps the texture it was given.
  vtkTexture* own = property->GetTexture("planetCloudMask");
  vtkPlanetMapper::SetLayerTexture(property, vtkPlanetMapper::CLOUD_MASK, shared);
  Expect(property->GetTexture("planetCloudMask") == own, "setting it again keeps the mask's texture");

  // Put on the property by hand: the first layer's colour space stays.
  property->RemoveTexture("planetCloudMask");
  property->SetTexture("planetCloudMask", shared);
  vtkNew<vtkTest::ErrorObserver> warnings;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  scene.Render();
  const vtkMTimeType after1 = shared->GetMTime();
  scene.Render();
  Expect(shared->GetMTime() == after1, "the shared texture is not modified every frame");
  Expect(shared->GetUseSRGBColorSpace(), "the shared texture keeps the clouds' sRGB");
  Expect(warnings->GetWarning() &&
      warnings->GetWarningMessage().find("\"planetCloudMask\" is also \"planetClouds\"") !=
        std::string::npos,
    "one warning names both layers: " + warnings->GetWarningMessage());
  return planet_test::Failures() == 0 ? 0 : 1;
}
