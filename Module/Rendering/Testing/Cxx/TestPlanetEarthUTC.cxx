// The Earth lit as it was at the 2024 June solstice, 2024-06-20 20:51 UTC
// (USNO), by vtkSunEphemeris: seen over the Atlantic, the Americas in
// daylight, Europe and Africa at night, the Arctic in the midnight sun.
// Before the baseline, the terminator is measured where the almanac puts it:
// with a constant day colour, every disc pixel whose sun elevation (from the
// ephemeris' subsolar point) is above +3 degrees is lit, and every one below
// -1 degree is dark.
#include "PlanetRegressionTest.h"
#include "PlanetTestScene.h"

#include "vtkCoordinate.h"
#include "vtkSunEphemeris.h"

using namespace planet_test;

namespace
{
/// Sine of the sun's elevation at geographic (lon, lat) for a subsolar point.
double SunElevationSine(double lon, double lat, double subLon, double subLat)
{
  double p[3], s[3];
  GeoDirection(lon, lat, p);
  GeoDirection(subLon, subLat, s);
  return p[0] * s[0] + p[1] * s[1] + p[2] * s[2];
}

bool TerminatorWhereTheAlmanacPutsIt(vtkSunEphemeris* clock)
{
  Scene s(200, 200, 128);
  s.SetLayer(
    vtkPlanetMapper::DAY,
    MakeImage(8, 4, 3, [](double, double, unsigned char* p) { p[0] = p[1] = p[2] = 200; }));
  s.LookFrom(-60, 30);
  clock->ApplyToLight(s.Sun, s.Actor);
  auto image = s.Capture();
  vtkNew<vtkCoordinate> world;
  world->SetCoordinateSystemToWorld();
  int lit = 0, dark = 0, wrong = 0;
  // Geographic grid points on the visible hemisphere, projected to pixels.
  double view[3];
  GeoDirection(-60, 30, view);
  for (double lat = -80; lat <= 80; lat += 4)
  {
    for (double lon = -180; lon < 180; lon += 4)
    {
      double p[3];
      GeoDirection(lon, lat, p);
      if (p[0] * view[0] + p[1] * view[1] + p[2] * view[2] < 0.5) // near the limb
      {
        continue;
      }
      world->SetValue(p);
      const int* px = world->GetComputedDisplayValue(s.Renderer);
      const double e =
        SunElevationSine(lon, lat, clock->GetSubsolarLongitude(), clock->GetSubsolarLatitude());
      const int level = Pixel(image, px[0], px[1])[0];
      if (e > std::sin(3.0 * M_PI / 180.0))
      {
        ++lit;
        wrong += level < 40;
      }
      else if (e < std::sin(-1.0 * M_PI / 180.0))
      {
        ++dark;
        wrong += level > 1;
      }
    }
  }
  std::cout << "  " << lit << " points in daylight, " << dark << " at night, " << wrong
            << " on the wrong side\n";
  return lit > 50 && dark > 50 && wrong == 0;
}
} // namespace

int TestPlanetEarthUTC(int argc, char* argv[])
{
  vtkNew<vtkSunEphemeris> clock;
  clock->SetUTC("2024-06-20T20:51:00Z");
  Expect(TerminatorWhereTheAlmanacPutsIt(clock), "the terminator where the ephemeris puts it");

  Scene scene;
  if (!scene.LoadEarth(argc, argv))
  {
    return EXIT_FAILURE;
  }
  scene.Mapper->SetNightLightGain(3.0);
  scene.LookFrom(-60, 30);
  clock->ApplyToLight(scene.Sun, scene.Actor);
  scene.Render();
  const int image = CompareWithBaseline(argc, argv, scene.Window);
  return Failures() == 0 ? image : EXIT_FAILURE;
}
