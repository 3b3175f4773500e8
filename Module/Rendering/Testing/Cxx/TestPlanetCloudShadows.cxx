// Cloud shadows on pixels, with one synthetic cloud spot over (0 E, 0 N) and
// a cloud shell at 10 % of the radius (exaggerated, so the shadow clears its
// cloud by many pixels): the centroid of the shadow (the image without shadows minus the
// image with them) lies where the exact ray-shell geometry puts it, within
// 1 px, for the sun 30 and 60 degrees from the zenith; on the night side there
// is no shadow; strength 0 puts no code in the shader and gives the image of a
// mapper that never had shadows.
#include "PlanetTestScene.h"

#include "vtkCoordinate.h"

using namespace planet_test;

namespace
{
// Cloud height / radius: high enough that the shadow clears its cloud (a
// cloud hides the ground, and its shadow, under it).
constexpr double kHeight = 0.1;

/// Density 1 within 1 degree of (0, 0), fading out by 1.6 degrees.
vtkSmartPointer<vtkImageData> CloudSpot()
{
  return MakeImage(2048, 1024, 1,
                   [](double u, double v, unsigned char* p)
                   {
                     const double lon = 360.0 * u - 180.0, lat = 180.0 * (v - 0.5);
                     const double r = std::sqrt(lon * lon + lat * lat);
                     const double d = r < 1.0 ? 1.0 : r > 1.6 ? 0.0 : (1.6 - r) / 0.6;
                     p[0] = static_cast<unsigned char>(std::lround(255.0 * d));
                   });
}

/// Longitude west of the spot (degrees) of the ground point whose ray towards
/// a sun at zenith angle `zenithDeg` (over the spot, to the east) meets the
/// cloud shell right above the spot: beta = theta_P - asin(sin(theta_P) /
/// (1 + h)) with theta_P = zenith + beta (the law of sines in the triangle
/// centre, ground point, cloud point).
double ShadowOffsetDeg(double zenithDeg)
{
  const double z = zenithDeg * M_PI / 180.0;
  double beta = 0.0;
  for (int i = 0; i < 100; ++i)
  {
    const double theta = z + beta;
    beta = theta - std::asin(std::sin(theta) / (1.0 + kHeight));
  }
  return beta * 180.0 / M_PI;
}

struct ShadowScene : Scene
{
  ShadowScene()
    : Scene(400, 400, 256)
  {
    SetLayer(
      vtkPlanetMapper::DAY,
      MakeImage(8, 4, 3, [](double, double, unsigned char* p) { p[0] = p[1] = p[2] = 200; }));
    SetLayer(
      vtkPlanetMapper::CLOUDS,
      MakeImage(8, 4, 3, [](double, double, unsigned char* p) { p[0] = p[1] = p[2] = 255; }));
    SetLayer(vtkPlanetMapper::CLOUD_MASK, CloudSpot());
    Sun->SetPositional(false);
    LookFrom(0, 0, 2.5);
    Mapper->SetCloudHeight(kHeight);
    Mapper->SetPlanetRadius(1.0);
  }

  /// The shadow alone: red levels lost when the shadows are on.
  vtkSmartPointer<vtkImageData> Shadow(double strength)
  {
    Mapper->SetCloudShadowStrength(0.0);
    auto without = Capture();
    Mapper->SetCloudShadowStrength(strength);
    auto with = Capture();
    auto* a = static_cast<unsigned char*>(without->GetScalarPointer());
    auto* b = static_cast<unsigned char*>(with->GetScalarPointer());
    for (vtkIdType i = 0; i < without->GetNumberOfPoints() * 3; ++i)
    {
      a[i] = static_cast<unsigned char>(std::max(0, a[i] - b[i]));
    }
    return without;
  }

  /// Display position of geographic (lon, lat) on the surface.
  void Project(double lon, double lat, double xy[2])
  {
    double p[3];
    GeoDirection(lon, lat, p);
    vtkNew<vtkCoordinate> c;
    c->SetCoordinateSystemToWorld();
    c->SetValue(p);
    const double* d = c->GetComputedDoubleDisplayValue(Renderer);
    xy[0] = d[0];
    xy[1] = d[1];
  }
};

/// Weighted centroid of the red channel in display coordinates (pixel i
/// spans [i, i + 1)); returns the total weight.
double Centroid(vtkImageData* image, double xy[2])
{
  int dims[3];
  image->GetDimensions(dims);
  double total = 0.0, sx = 0.0, sy = 0.0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const double w = Pixel(image, i, j)[0];
      total += w;
      sx += w * i;
      sy += w * j;
    }
  }
  xy[0] = total > 0 ? sx / total + 0.5 : -1;
  xy[1] = total > 0 ? sy / total + 0.5 : -1;
  return total;
}

void Offset(double zenithDeg)
{
  ShadowScene s;
  s.SunFrom(zenithDeg, 0.0); // east of the spot
  auto shadow = s.Shadow(1.0);
  double found[2], expected[2], under[2];
  const double weight = Centroid(shadow, found);
  const double beta = ShadowOffsetDeg(zenithDeg);
  s.Project(-beta, 0.0, expected);
  s.Project(0.0, 0.0, under);
  const double error = std::hypot(found[0] - expected[0], found[1] - expected[1]);
  std::cout << "  sun " << zenithDeg << " deg from the zenith: shadow " << beta
            << " deg west of the cloud; centroid (" << found[0] << ", " << found[1]
            << "), expected (" << expected[0] << ", " << expected[1] << "), cloud at (" << under[0]
            << ", " << under[1] << "): " << error << " px off\n";
  Expect(weight > 1000 && error <= 1.0 && std::abs(found[0] - under[0]) > 3.0,
         "sun " + std::to_string(int(zenithDeg)) +
           " deg from the zenith: the shadow's centroid at the analytic offset (1 px)");
}

void NightSide()
{
  ShadowScene s;
  s.SunFrom(100.0, 0.0); // the spot 10 degrees beyond the terminator
  auto shadow = s.Shadow(1.0);
  double xy[2];
  Expect(Centroid(shadow, xy) == 0.0, "night side: no shadow at all");
}

void StrengthZero()
{
  ShadowScene s;
  s.SunFrom(40.0, 0.0);
  auto never = s.Capture();
  s.Mapper->SetCloudShadowStrength(0.5);
  s.Render();
  s.Mapper->SetCloudShadowStrength(0.0);
  auto zero = s.Capture();
  Expect(MaxDifference(never, zero, 0) == 0 &&
           s.Mapper->GetLayerKey().find("shadow") == std::string::npos,
         "strength 0: no shadow code, the image of a mapper that never had shadows");
}
} // namespace

int TestPlanetCloudShadows(int, char*[])
{
  Offset(30.0);
  Offset(60.0);
  NightSide();
  StrengthZero();
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
