// The atmosphere's properties measured on pixels: the day-side limb is blue,
// it reddens as the sun approaches the horizon, the sky in the planet's
// shadow is dark, the air dims the ground more at the limb than at the disc
// centre, the halo is gone before the shell's edge, depth peeling draws the
// same sky, and without the atmosphere the images are bit-identical to those
// of a mapper that never had one. Bad set-ups get one clear message.
#include "PlanetAtmosphereScene.h"

#include "vtkCommand.h"

#include <cstdio>

namespace
{
/// Counts the warnings or errors an object emits and keeps the last one.
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  int Count = 0;
  std::string Last;
};

using planet_test::AtmosphereScene;
using planet_test::Expect;
using planet_test::Pixel;

/// The lowest height (km) of pixel (x, y)'s ray above the Earth (negative: it hits the ground).
double LowestHeightKm(AtmosphereScene& scene, int x, int y)
{
  double o[3], d[3];
  scene.PixelRay(x, y, o, d);
  const double b = vtkMath::Dot(o, d);
  const double c = vtkMath::Dot(o, o) - 1.0;
  if (b * b - c > 0.0 && -b - std::sqrt(b * b - c) > 0.0)
  {
    return -1.0;
  }
  double p[3] = { o[0] - b * d[0], o[1] - b * d[1], o[2] - b * d[2] };
  return (vtkMath::Norm(p) - 1.0) * scene.Atmosphere->GetPlanetRadius() / 1000.0;
}

/// The first pixel of row y (scanning in x from x0 by step) whose ray passes
/// `km` or more above the ground.
int PixelAtHeight(AtmosphereScene& scene, int x0, int step, int y, double km)
{
  for (int x = x0; x >= 0 && x < scene.Window->GetSize()[0]; x += step)
  {
    if (LowestHeightKm(scene, x, y) >= km)
    {
      return x;
    }
  }
  return -1;
}

void Camera(AtmosphereScene& scene, double fx, double fy, double fz, double angle)
{
  const double position[3] = { 0, -4.4, 0 }, focal[3] = { fx, fy, fz };
  scene.Camera(position, focal, angle);
}
} // namespace

int TestPlanetAtmosphereProperties(int, char*[])
{
  AtmosphereScene scene(300, 300, 256);
  scene.Actor->GetProperty()->SetColor(0.3, 0.3, 0.3);

  // 1. The day-side limb is blue: B > G > R at 10 to 40 km over the limb,
  //    sun high over it (the east limb, phase 60 degrees).
  {
    const double s60 = std::sin(vtkMath::RadiansFromDegrees(60.0));
    const double sun[3] = { s60, -0.5, 0 };
    scene.SunTowards(sun);
    Camera(scene, 1.0, 0, 0, 2.0);
    auto image = scene.Capture();
    bool blue = true;
    int checked = 0;
    for (int x = 150; x < 300; ++x)
    {
      const double km = LowestHeightKm(scene, x, 150);
      if (km >= 10.0 && km <= 40.0)
      {
        const unsigned char* c = Pixel(image, x, 150);
        blue = blue && c[2] > c[1] && c[1] > c[0];
        ++checked;
      }
    }
    Expect(checked >= 5 && blue,
           "day-side limb blue, B > G > R (" + std::to_string(checked) + " pixels at 10-40 km)");
  }

  // 2. The limb reddens as the sun nears the horizon along it: the red/blue
  //    ratio 8 km over the north limb rises at every step of the sun's
  //    elevation there (60 to 2 degrees).
  {
    Camera(scene, 0, 0, 1.0, 2.0);
    scene.Render();
    const int x = 150;
    int row = -1;
    for (int j = 0; j < 300 && row < 0; ++j)
    {
      if (LowestHeightKm(scene, x, j) >= 8.0)
      {
        row = j;
      }
    }
    double previous = 0.0;
    bool rises = row >= 0;
    for (double elevation : { 60.0, 30.0, 15.0, 8.0, 4.0, 2.0 })
    {
      const double e = vtkMath::RadiansFromDegrees(elevation);
      const double sun[3] = { std::cos(e), 0, std::sin(e) };
      scene.SunTowards(sun);
      auto image = scene.Capture();
      const unsigned char* c = Pixel(image, x, std::max(row, 0));
      const double ratio =
        planet_test::LinearOfLevel(c[0]) / std::max(planet_test::LinearOfLevel(c[2]), 1e-6);
      std::printf("  sun %4.0f deg over the limb: pixel %d %d %d, red/blue %.3f\n", elevation, c[0],
                  c[1], c[2], ratio);
      rises = rises && ratio > previous && c[2] > 0;
      previous = ratio;
    }
    Expect(rises, "the limb's red/blue ratio rises as the sun approaches the horizon");
  }

  // 3. In the planet's shadow (sun behind the planet, the limb 90 degrees
  //    past the terminator) the sky is dark: below 2 levels.
  {
    const double sun[3] = { -1, 0, 0 };
    scene.SunTowards(sun);
    Camera(scene, 1.0, 0, 0, 2.0);
    auto image = scene.Capture();
    int brightest = 0;
    for (int x = 0; x < 300; ++x)
    {
      if (LowestHeightKm(scene, x, 150) >= 0.0)
      {
        const unsigned char* c = Pixel(image, x, 150);
        brightest = std::max({ brightest, int(c[0]), int(c[1]), int(c[2]) });
      }
    }
    Expect(brightest < 2,
           "the sky in the planet's shadow is below 2 levels (brightest " +
             std::to_string(brightest) + ")");
  }

  // 4. The air dims the ground more at the limb than at the disc centre: the
  //    difference between two albedos with the atmosphere, over the same
  //    without it, is what reaches the camera of the ground's light (the
  //    sun's path and the view's path through the air; the in-scattered light
  //    cancels). Sun behind the camera.
  {
    const double sun[3] = { 0, -1, 0 };
    scene.SunTowards(sun);
    Camera(scene, 0, 0, 0, 30.0);
    auto capture = [&](double albedo, bool air)
    {
      scene.Actor->GetProperty()->SetColor(albedo, albedo, albedo);
      scene.Mapper->SetAtmosphere(air ? scene.Atmosphere.GetPointer() : nullptr);
      scene.Sky->SetVisibility(air);
      return scene.Capture();
    };
    auto brightOn = capture(0.8, true), darkOn = capture(0.2, true);
    auto brightOff = capture(0.8, false), darkOff = capture(0.2, false);
    scene.Mapper->SetAtmosphere(scene.Atmosphere);
    scene.Sky->VisibilityOn();
    // The centre, and a point 0.9 of the disc's radius out along the row.
    const int centre = 150;
    const int limb =
      centre + static_cast<int>(0.9 * (PixelAtHeight(scene, centre, 1, centre, 0.0) - centre));
    auto transmitted = [&](int x, int channel)
    {
      auto lin = [&](vtkImageData* im)
      { return planet_test::LinearOfLevel(Pixel(im, x, centre)[channel]); };
      return (lin(brightOn) - lin(darkOn)) / (lin(brightOff) - lin(darkOff));
    };
    const double tCentre = transmitted(centre, 2), tLimb = transmitted(limb, 2);
    std::printf("  blue transmitted: centre %.3f, at 0.9 of the radius %.3f\n", tCentre, tLimb);
    Expect(tLimb < tCentre && tCentre < 1.0,
           "the ground is dimmed more near the limb than at the centre");
  }

  // 5. The halo is gone before the shell's geometric edge: below 1 level
  //    where the rays pass within 1 % of the top.
  {
    const double s60 = std::sin(vtkMath::RadiansFromDegrees(60.0));
    const double sun[3] = { s60, -0.5, 0 };
    scene.SunTowards(sun);
    const double topKm = scene.Atmosphere->GetAtmosphereHeight() / 1000.0;
    Camera(scene, 1.0 + 0.9 * (scene.Atmosphere->GetTopRadius() - 1.0), 0, 0, 1.0);
    auto image = scene.Capture();
    int brightest = 0, checked = 0;
    for (int x = 0; x < 300; ++x)
    {
      const double km = LowestHeightKm(scene, x, 150);
      if (km >= 0.99 * topKm)
      {
        const unsigned char* c = Pixel(image, x, 150);
        brightest = std::max({ brightest, int(c[0]), int(c[1]), int(c[2]) });
        ++checked;
      }
    }
    Expect(checked > 10 && brightest <= 1,
           "the halo is at most 1 level near the shell's edge (" + std::to_string(checked) +
             " pixels, brightest " + std::to_string(brightest) + ")");
  }

  // 6. Depth peeling draws the same sky as VTK's default translucency.
  {
    Camera(scene, 1.0, 0, 0, 2.0);
    auto usual = scene.Capture();
    scene.Renderer->UseDepthPeelingOn();
    scene.Renderer->SetMaximumNumberOfPeels(4);
    auto peeled = scene.Capture();
    scene.Renderer->UseDepthPeelingOff();
    const int worst = planet_test::MaxDifference(usual, peeled, 2);
    Expect(worst <= 2,
           "depth peeling: the same sky within 2 levels (max " + std::to_string(worst) + ")");
  }

  // 7. Without the atmosphere, bit-identical to a mapper that never had one.
  {
    planet_test::Scene plain(300, 300, 64);
    plain.Sun->SetPositional(false);
    plain.Sun->SetPosition(1, -1, 0.5);
    auto reference = plain.Capture();
    vtkNew<vtkPlanetAtmosphere> air;
    plain.Mapper->SetAtmosphere(air);
    auto withAir = plain.Capture();
    Expect(plain.Mapper->GetLayerKey().find("atmosphere") != std::string::npos,
           "the layer key names the atmosphere");
    plain.Mapper->SetAtmosphere(nullptr);
    auto without = plain.Capture();
    Expect(planet_test::MaxDifference(reference, withAir, 0) > 0,
           "the atmosphere changes the image");
    Expect(planet_test::MaxDifference(reference, without, 0) == 0,
           "removed again: bit-identical to never having one");
  }

  // 8. Bad set-ups: a mesh whose radius is not ModelRadius warns once; a sky
  //    mapper without an atmosphere errors once and draws nothing.
  {
    planet_test::Scene big(200, 200, 32);
    big.Sphere->SetRadius(2.0);
    vtkNew<vtkPlanetAtmosphere> air;
    big.Mapper->SetAtmosphere(air);
    vtkNew<MessageCounter> warnings;
    big.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    big.Render();
    big.Render();
    Expect(warnings->Count == 1 && warnings->Last.find("SetModelRadius(2)") != std::string::npos,
           "one warning, naming the mesh's radius");
    air->SetModelRadius(2.0);
    warnings->Count = 0;
    big.Render();
    Expect(warnings->Count == 0, "no warning once the radii agree");

    vtkNew<vtkPlanetAtmosphereMapper> lonely;
    vtkNew<vtkActor> lonelyActor;
    lonelyActor->SetMapper(lonely);
    big.Renderer->AddActor(lonelyActor);
    vtkNew<MessageCounter> errors;
    lonely->AddObserver(vtkCommand::ErrorEvent, errors);
    big.Render();
    big.Render();
    Expect(errors->Count == 1 && errors->Last.find("SetAtmosphere") != std::string::npos,
           "one error for a sky without an atmosphere, naming SetAtmosphere");
  }
  return planet_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
