// Ocean glint on pixels (a black day map and no property specular, so every
// lit level is glint):
// - the highlight sits where the half vector meets the sphere (the point
//   whose normal is normalize(L + V)), within 2 px at 800x600;
// - with water west of the prime meridian and land east of it, no land pixel
//   shines;
// - a mask of 0 everywhere gives the image without a mask layer;
// - the mask in the day texture's alpha (GlintFromDayAlpha) gives the image
//   of the separate mask layer; without an alpha, a warning and no glint;
// - the bundled GSHHG water mask agrees with the NASA day map it goes with.
#include "PlanetTestScene.h"

#include "vtkCamera.h"
#include "vtkCoordinate.h"
#include "vtkMath.h"

using namespace planet_test;

namespace
{
vtkSmartPointer<vtkImageData> Grey(int nc, int value, int alpha = 255)
{
  return MakeImage(8, 4, nc,
                   [=](double, double, unsigned char* p)
                   {
                     for (int k = 0; k < nc; ++k)
                     {
                       p[k] = static_cast<unsigned char>(k == 3 ? alpha : value);
                     }
                   });
}

/// Water (255) west of the prime meridian, land (0) east of it.
vtkSmartPointer<vtkImageData> WestIsWater()
{
  return MakeImage(360, 180, 1,
                   [](double u, double, unsigned char* p) { p[0] = u < 0.5 ? 255 : 0; });
}

struct GlintScene : Scene
{
  GlintScene()
    : Scene(800, 600, 256)
  {
    SetLayer(vtkPlanetMapper::DAY, Grey(3, 0));
    Sun->SetPositional(false);
    LookFrom(0, 0);
  }

  /// Display position of a world point.
  void Project(const double p[3], double xy[2])
  {
    vtkNew<vtkCoordinate> c;
    c->SetCoordinateSystemToWorld();
    c->SetValue(const_cast<double*>(p));
    const double* d = c->GetComputedDoubleDisplayValue(Renderer);
    xy[0] = d[0];
    xy[1] = d[1];
  }

  /// The surface point whose normal is the half vector of the sun and the eye.
  void HalfVectorPoint(double p[3])
  {
    double l[3], eye[3];
    Sun->GetPosition(l);
    vtkMath::Normalize(l);
    Renderer->GetActiveCamera()->GetPosition(eye);
    for (int k = 0; k < 3; ++k)
    {
      p[k] = l[k];
    }
    for (int i = 0; i < 200; ++i)
    {
      double v[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] };
      vtkMath::Normalize(v);
      for (int k = 0; k < 3; ++k)
      {
        p[k] = l[k] + v[k];
      }
      vtkMath::Normalize(p);
    }
  }

  /// Geographic longitude of the surface under pixel (i, j), false off the disc.
  bool Longitude(int i, int j, double& lon)
  {
    double p[3];
    if (!planet_test::SurfaceUnderPixel(Renderer, i, j, p))
    {
      return false;
    }
    lon = std::atan2(p[1], p[0]) * 180.0 / M_PI - 180.0; // the scene's 0 E is at -x
    lon += lon < -180.0 ? 360.0 : 0.0;
    return true;
  }
};

/// Intensity-weighted centroid (display coordinates) of the pixels above
/// half the brightest red level; the brightest level.
int HighlightCentroid(vtkImageData* image, double xy[2])
{
  int dims[3];
  image->GetDimensions(dims);
  int peak = 0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      peak = std::max(peak, int(Pixel(image, i, j)[0]));
    }
  }
  double total = 0, sx = 0, sy = 0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const int v = Pixel(image, i, j)[0];
      if (2 * v >= peak)
      {
        total += v;
        sx += v * (i + 0.5);
        sy += v * (j + 0.5);
      }
    }
  }
  xy[0] = sx / std::max(1.0, total);
  xy[1] = sy / std::max(1.0, total);
  return peak;
}

void HighlightPosition()
{
  const double suns[2][2] = { { 40.0, 20.0 }, { -30.0, -10.0 } };
  for (const auto& sun : suns)
  {
    GlintScene s;
    s.SunFrom(sun[0], sun[1]);
    s.SetLayer(vtkPlanetMapper::SPECULAR_MASK, Grey(1, 255));
    auto image = s.Capture();
    double found[2], p[3], expected[2];
    const int peak = HighlightCentroid(image, found);
    s.HalfVectorPoint(p);
    s.Project(p, expected);
    const double error = std::hypot(found[0] - expected[0], found[1] - expected[1]);
    std::cout << "  sun over (" << sun[0] << ", " << sun[1] << "): highlight (" << found[0] << ", "
              << found[1] << "), half-vector point (" << expected[0] << ", " << expected[1]
              << "): " << error << " px; peak level " << peak << "\n";
    Expect(peak > 100 && error <= 2.0,
           "the highlight where the half vector meets the sphere (2 px at 800x600)");
  }
}

void NoGlintOnLand()
{
  GlintScene s;
  s.SunFrom(0.0, 0.0); // the highlight straddles the coast at 0 E
  s.SetLayer(vtkPlanetMapper::SPECULAR_MASK, WestIsWater());
  auto image = s.Capture();
  int land = 0, landLit = 0, waterLit = 0;
  for (int j = 0; j < 600; j += 2)
  {
    for (int i = 0; i < 800; i += 2)
    {
      double lon;
      if (!s.Longitude(i, j, lon) || std::abs(lon) < 1.5) // one mask texel and a bit
      {
        continue;
      }
      const int v = Pixel(image, i, j)[0];
      if (lon > 0)
      {
        ++land;
        landLit += v > 0;
      }
      else
      {
        waterLit += v > 20;
      }
    }
  }
  std::cout << "  " << land << " land pixels, " << landLit << " of them lit; " << waterLit
            << " bright water pixels\n";
  Expect(land > 1000 && landLit == 0 && waterLit > 100, "no glint on land, glint on water");
}

void ZeroMask()
{
  GlintScene s;
  s.SunFrom(20.0, 10.0);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(3, 120));
  auto without = s.Capture();
  s.SetLayer(vtkPlanetMapper::SPECULAR_MASK, Grey(1, 0));
  auto zero = s.Capture();
  Expect(MaxDifference(without, zero, 0) == 0, "a mask of 0 everywhere: the image without a mask");
}

void MaskInDayAlpha()
{
  GlintScene s;
  s.SunFrom(20.0, 10.0);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(3, 60));
  s.SetLayer(vtkPlanetMapper::SPECULAR_MASK, Grey(1, 200));
  auto separate = s.Capture();
  s.SetLayer(vtkPlanetMapper::SPECULAR_MASK, nullptr);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(4, 60, 200));
  s.Mapper->SetGlintFromDayAlpha(true);
  auto packed = s.Capture();
  const int d = MaxDifference(separate, packed, 0);
  std::cout << "  mask in the day alpha vs separate mask: max difference " << d << ", layers "
            << s.Mapper->GetLayerKey() << "\n";
  Expect(d <= 1 && s.Mapper->GetLayerKey().find("glint(day alpha)") != std::string::npos,
         "the mask in the day texture's alpha: the separate mask's image");

  vtkNew<vtkTest::ErrorObserver> warnings;
  s.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(3, 60));
  s.Render();
  Expect(warnings->GetWarningMessage().find("no alpha: no ocean glint") != std::string::npos &&
           s.Mapper->GetLayerKey().find("glint") == std::string::npos,
         "GlintFromDayAlpha on a 3-component day image: a warning, no glint");
}

// The GSHHG mask and the NASA day map: water texels are ocean-coloured
// (blue above red), land texels mostly are not, between 60 S and 60 N.
void BundledMaskMatchesTheDayMap(int argc, char* argv[])
{
  auto water = ReadImage(argc, argv, "Textures/earth_water.png");
  auto day = ReadImage(argc, argv, "Textures/earth_day.jpg");
  int dims[3], dayDims[3];
  water->GetDimensions(dims);
  day->GetDimensions(dayDims);
  Expect(dims[0] == dayDims[0] && dims[1] == dayDims[1], "the water mask has the day map's size");
  long waterTexels = 0, waterBlue = 0, landTexels = 0, landBlue = 0;
  for (int j = dims[1] / 6; j < dims[1] * 5 / 6; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const auto* w = static_cast<unsigned char*>(water->GetScalarPointer(i, j, 0));
      const auto* c = static_cast<unsigned char*>(day->GetScalarPointer(i, j, 0));
      const bool blue = c[2] > c[0] + 10;
      if (w[0] == 255)
      {
        ++waterTexels;
        waterBlue += blue;
      }
      else if (w[0] == 0)
      {
        ++landTexels;
        landBlue += blue;
      }
    }
  }
  const double wb = double(waterBlue) / waterTexels, lb = double(landBlue) / landTexels;
  std::cout << "  water texels ocean-coloured " << wb << ", land texels " << lb << "\n";
  Expect(wb > 0.97 && lb < 0.05, "the bundled water mask agrees with the day map");
}
} // namespace

int TestPlanetGlint(int argc, char* argv[])
{
  HighlightPosition();
  NoGlintOnLand();
  ZeroMask();
  MaskInDayAlpha();
  BundledMaskMatchesTheDayMap(argc, argv);
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
