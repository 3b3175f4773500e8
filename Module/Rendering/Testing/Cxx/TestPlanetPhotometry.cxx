// Planetary photometry on pixels, with a parallel camera (one view direction)
// and a directional sun, so every pixel's incidence, emission and phase angles
// are known exactly:
// - at zero phase, Lommel-Seeliger (L = 1) draws the full Moon evenly bright
//   to the limb (within 2 %), while Lambert darkens the limb;
// - Lunar-Lambert at 30 and 70 degrees of phase matches McEwen's formula, as
//   USGS ISIS computes it, within 2 levels at sample points across the disc;
// - back to Lambert, the image is the one never switched.
#include "PlanetTestScene.h"

#include "vtkMath.h"

using namespace planet_test;

namespace
{
constexpr int kSize = 200;
constexpr double kParallelScale = 1.1;

/// ISIS's LunarLambert::PhotoModelAlgorithm with McEwen's L(phase).
double LunarLambert(double mu0, double mu, double phaseDeg, bool mcEwen)
{
  if (mu0 <= 0.0 || mu <= 0.0)
  {
    return 0.0;
  }
  const double a = phaseDeg;
  const double L =
    mcEwen ? std::max(0.0, 1.0 - 0.019 * a + 2.42e-4 * a * a - 1.46e-6 * a * a * a) : 1.0;
  return mu0 * ((1.0 - L) + 2.0 * L / (mu0 + mu));
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

int Encode(double linear)
{
  return static_cast<int>(std::lround(planet_test::DisplayLevel(linear)));
}

struct PhotometryScene : Scene
{
  PhotometryScene()
    : Scene(kSize, kSize, 256)
  {
    SetLayer(
      vtkPlanetMapper::DAY,
      MakeImage(8, 4, 3, [](double, double, unsigned char* p) { p[0] = p[1] = p[2] = 200; }));
    Sun->SetPositional(false);
    LookFrom(0, 0);
    vtkCamera* cam = Renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetParallelScale(kParallelScale);
  }

  /// The sun `phaseDeg` east of the camera's direction, on the equator.
  void SunAtPhase(double phaseDeg) { SunFrom(phaseDeg, 0.0); }

  /// Pixel (i, j) on the sphere: its normal, and whether it is on the disc.
  bool SurfaceNormal(int i, int j, double n[3])
  {
    vtkCamera* cam = Renderer->GetActiveCamera();
    double up[3], dop[3], right[3];
    cam->GetViewUp(up);
    cam->GetDirectionOfProjection(dop);
    vtkMath::Cross(dop, up, right);
    const double x = (i + 0.5 - kSize / 2.0) / (kSize / 2.0) * kParallelScale;
    const double y = (j + 0.5 - kSize / 2.0) / (kSize / 2.0) * kParallelScale;
    const double z2 = 1.0 - x * x - y * y;
    if (z2 <= 0.0)
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      n[k] = x * right[k] + y * up[k] - std::sqrt(z2) * dop[k];
    }
    return true;
  }

  /// The expected level of pixel (i, j) (sRGB of albedo times reflectance).
  int Expected(int i, int j, bool mcEwen)
  {
    double n[3], l[3], v[3];
    if (!SurfaceNormal(i, j, n))
    {
      return -1;
    }
    double pos[3], focal[3];
    Sun->GetPosition(pos);
    Sun->GetFocalPoint(focal);
    for (int k = 0; k < 3; ++k)
    {
      l[k] = pos[k] - focal[k];
    }
    vtkMath::Normalize(l);
    Renderer->GetActiveCamera()->GetDirectionOfProjection(v);
    for (double& c : v)
    {
      c = -c;
    }
    const double phase = std::acos(std::min(1.0, Dot(l, v))) * 180.0 / M_PI;
    const double albedo = planet_test::LinearOfLevel(200);
    return Encode(albedo * LunarLambert(Dot(n, l), Dot(n, v), phase, mcEwen));
  }
};

void ZeroPhase()
{
  PhotometryScene s;
  s.SunAtPhase(0.0);
  auto lambert = s.Capture();
  s.Mapper->SetPhotometryToLommelSeeliger();
  auto lommel = s.Capture();
  // The centre, and a point at 0.9 of the disc's radius.
  const int c = kSize / 2, limb = c + static_cast<int>(0.9 * (kSize / 2.0) / kParallelScale);
  const double lsRatio = double(Pixel(lommel, limb, c)[0]) / Pixel(lommel, c, c)[0];
  const double lRatio = double(Pixel(lambert, limb, c)[0]) / Pixel(lambert, c, c)[0];
  std::cout << "  zero phase, limb / centre: Lommel-Seeliger " << lsRatio << ", Lambert " << lRatio
            << "\n";
  Expect(std::abs(lsRatio - 1.0) <= 0.02, "zero phase, L = 1: the full disc evenly bright (2 %)");
  Expect(lRatio < 0.8, "zero phase, Lambert: the limb darkened");
}

void McEwen(double phaseDeg)
{
  PhotometryScene s;
  s.SunAtPhase(phaseDeg);
  auto lambert = s.Capture();
  s.Mapper->SetPhotometryToLunarLambert();
  auto image = s.Capture();
  int worst = 0, samples = 0;
  for (int j = 20; j < kSize; j += 20)
  {
    for (int i = 20; i < kSize; i += 20)
    {
      double n[3];
      // Away from the silhouette, where a pixel mixes sphere and background.
      if (!s.SurfaceNormal(i, j, n) || !s.SurfaceNormal(i + 3, j + 3, n) ||
          !s.SurfaceNormal(i - 3, j - 3, n) || !s.SurfaceNormal(i + 3, j - 3, n) ||
          !s.SurfaceNormal(i - 3, j + 3, n))
      {
        continue;
      }
      const int want = s.Expected(i, j, true);
      worst = std::max(worst, std::abs(Pixel(image, i, j)[0] - want));
      ++samples;
    }
  }
  std::cout << "  phase " << phaseDeg << ": " << samples << " samples, max difference " << worst
            << " levels from the formula\n";
  Expect(samples > 40 && worst <= 2,
         "Lunar-Lambert at phase " + std::to_string(int(phaseDeg)) +
           ": the formula within 2 levels");
  s.Mapper->SetPhotometryToLambert();
  Expect(MaxDifference(s.Capture(), lambert, 0) == 0, "back to Lambert: today's image");
}
} // namespace

int TestPlanetPhotometry(int, char*[])
{
  ZeroPhase();
  McEwen(30.0);
  McEwen(70.0);
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
