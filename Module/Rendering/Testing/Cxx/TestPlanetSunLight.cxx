// vtkPlanetMapper::SetSunLight: in a renderer with a light kit (ParaView's
// lighting) and a sun, the Earth with the sun as its one light is drawn as
// with the sun alone in the renderer, value for value, city lights and air
// included; the kit alone lights the night side. A sun light that is not in
// the renderer warns once and leaves all the lights on the planet; an unlit
// actor has no light to choose and no warning.
#include "PlanetAtmosphereScene.h"

#include "vtkCallbackCommand.h"
#include "vtkLightKit.h"

namespace
{
using planet_test::Expect;

// Counts the warnings an object emits and keeps the last one.
struct WarningCounter
{
  int Count = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Command;

  explicit WarningCounter(vtkObject* watched)
  {
    Command->SetClientData(this);
    Command->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* message)
      {
        auto* counter = static_cast<WarningCounter*>(self);
        ++counter->Count;
        counter->Last = static_cast<const char*>(message);
      });
    watched->AddObserver(vtkCommand::WarningEvent, Command);
  }
};

// Mean display level (over channels) of the pixels on the side `side` of the
// terminator (1 night, 2 day), away from it by 6 pixels.
double MeanOnSide(vtkImageData* image, vtkRenderer* renderer, const double sunPosition[3], int side)
{
  int dims[3];
  image->GetDimensions(dims);
  const std::vector<char> band =
    planet_test::TerminatorBand(renderer, sunPosition, dims[0], dims[1], 6);
  double sum = 0.0;
  long n = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      if (band[y * dims[0] + x] || planet_test::PixelSide(renderer, sunPosition, x, y) != side)
      {
        continue;
      }
      const unsigned char* c = planet_test::Pixel(image, x, y);
      sum += (c[0] + c[1] + c[2]) / 3.0;
      ++n;
    }
  }
  return n ? sum / n : -1.0;
}

// The scene's sun after a light kit's lights, so that it is not light 0.
void AddLightKitBeforeSun(planet_test::Scene& scene)
{
  scene.Renderer->RemoveAllLights();
  vtkNew<vtkLightKit> kit;
  kit->AddLightsToRenderer(scene.Renderer);
  scene.Renderer->AddLight(scene.Sun);
}

void CheckEarth(int argc, char* argv[], bool withAtmosphere)
{
  const std::string what = withAtmosphere ? "with the atmosphere: " : "";
  planet_test::AtmosphereScene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    Expect(false, "the Earth's textures load");
    return;
  }
  if (!withAtmosphere)
  {
    scene.Mapper->SetAtmosphere(nullptr);
    scene.Renderer->RemoveActor(scene.Sky);
  }
  scene.Mapper->SetNightLightGain(3.0);
  scene.LookFrom(15, 20);
  scene.SunAbove(15 - 90, 0); // the terminator across the disc
  double sunPosition[3];
  scene.Sun->GetPosition(sunPosition);
  for (int i = 0; i < 3; ++i)
  {
    sunPosition[i] *= 1000.0; // a far point in the directional sun's direction
  }
  auto sunAlone = scene.Capture();

  AddLightKitBeforeSun(scene);
  auto allLights = scene.Capture();
  scene.Mapper->SetSunLight(scene.Sun);
  scene.SkyMapper->SetSunLight(scene.Sun);
  auto sunOnly = scene.Capture();

  vtkIdType over = 0;
  const int worst = planet_test::MaxDifference(sunOnly, sunAlone, 0, &over);
  Expect(worst == 0,
         what +
           "with a light kit and SunLight the image equals the sun alone's (largest "
           "difference " +
           std::to_string(worst) + ", " + std::to_string(over) + " values)");
  Expect(scene.Mapper->GetLayerKey().find("|sun light 5") != std::string::npos,
         what + "the sun is the 6th light VTK uploads: " + scene.Mapper->GetLayerKey());
  const double nightAlone = MeanOnSide(sunAlone, scene.Renderer, sunPosition, 1);
  const double nightKit = MeanOnSide(allLights, scene.Renderer, sunPosition, 1);
  std::cout << "  night side's mean level: sun alone " << nightAlone << ", with the kit "
            << nightKit << "\n";
  Expect(nightKit > nightAlone + 20.0, what + "the kit lights the night side when all lights do");

  scene.Mapper->SetSunLight(nullptr);
  scene.SkyMapper->SetSunLight(nullptr);
  auto again = scene.Capture();
  Expect(planet_test::MaxDifference(again, allLights, 0) == 0,
         what + "SunLight back to none: all the lights again, value for value");
}

void CheckSunNotInRenderer(int argc, char* argv[])
{
  planet_test::Scene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    Expect(false, "the Earth's textures load");
    return;
  }
  auto plain = scene.Capture();
  vtkNew<vtkLight> stray;
  WarningCounter warnings(scene.Mapper);
  scene.Mapper->SetSunLight(stray);
  auto strayImage = scene.Capture();
  scene.Capture();
  Expect(warnings.Count == 1 && warnings.Last.find("not a switched-on light") != std::string::npos,
         "a sun light not in the renderer: one warning over two renders (" +
           std::to_string(warnings.Count) + ")");
  Expect(planet_test::MaxDifference(strayImage, plain, 0) == 0,
         "a sun light not in the renderer: the planet keeps all the lights");
  scene.Mapper->SetSunLight(scene.Sun);
  scene.Actor->GetProperty()->LightingOff();
  scene.Capture();
  Expect(warnings.Count == 1, "an unlit actor with a sun light: no warning (" +
                                std::to_string(warnings.Count) + " in all)");
  scene.Actor->GetProperty()->LightingOn();
  scene.Sun->SwitchOff();
  scene.Capture();
  Expect(warnings.Count == 2,
         "a sun light switched off: warned (" + std::to_string(warnings.Count) + ")");
}
} // namespace

int TestPlanetSunLight(int argc, char* argv[])
{
  CheckEarth(argc, argv, false);
  CheckEarth(argc, argv, true);
  CheckSunNotInRenderer(argc, argv);
  return planet_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
