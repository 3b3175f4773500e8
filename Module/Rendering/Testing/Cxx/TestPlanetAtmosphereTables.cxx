// The precomputed atmosphere (vtkPlanetAtmosphere::PRECOMPUTED) on the GPU:
// - its pixels follow the tables on the CPU (PixelWithVolume, the shader's
//   mirror): the disc at phase 60 degrees and the day-side limb, within 3
//   display levels at 99 % of the samples;
// - the day-side limb's glow is blue, and the twilight arc keeps its blue:
//   bluer than single scattering's;
// - a white cloud deck seen through the day-side limb's air stays near white;
// - the night side's limb, far beyond the twilight arc, stays dark;
// - switching the model back to SINGLE_SCATTERING gives the first image
//   again, value for value (the tables add no code to that model's shaders).
#include "PlanetAtmosphereScene.h"
#include "PlanetScatteringTables.h"

#include "vtkImageData.h"
#include "vtkPointData.h"

#include <cstdio>

namespace
{
using planet_test::AtmosphereScene;

/// Mean colour (display levels) of the pixels whose brightest channel is above `floor`.
std::array<double, 3> MeanColour(vtkImageData* image, double floor, int& count)
{
  std::array<double, 3> sum{ 0, 0, 0 };
  count = 0;
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i, p += 3)
  {
    if (std::max(p[0], std::max(p[1], p[2])) > floor)
    {
      for (int k = 0; k < 3; ++k)
      {
        sum[k] += p[k];
      }
      ++count;
    }
  }
  for (double& s : sum)
  {
    s /= std::max(1, count);
  }
  return sum;
}
} // namespace

int TestPlanetAtmosphereTables(int, char*[])
{
  using planet_test::Expect;
  AtmosphereScene s(300, 300, 256);
  s.Actor->GetProperty()->SetColor(0.3, 0.3, 0.3);
  s.Atmosphere->SetExposure(2.0);
  const std::vector<planet_test::AtmosphereView> views = planet_test::ReferenceViews();

  // Single scattering first: the image the switch back must give again.
  s.Camera(views[0].Camera, views[0].Focal, views[0].ViewAngle);
  s.SunTowards(views[0].Sun);
  vtkSmartPointer<vtkImageData> single = s.Capture();

  s.Atmosphere->SetScatteringModelToPrecomputed();
  s.Atmosphere->SetGroundAlbedo(0.3); // the grey ground's, for the CPU's ground term
  const planetshading::AtmosphereMedium medium = planetshading::MediumOf(s.Atmosphere);
  auto tables = planetshading::SharedScatteringTables(medium, 0.3);
  for (int v = 0; v < 2; ++v)
  {
    s.Camera(views[v].Camera, views[v].Focal, views[v].ViewAngle);
    s.SunTowards(views[v].Sun);
    vtkSmartPointer<vtkImageData> image = s.Capture();
    int tested = 0, within = 0;
    double worst = 0.0;
    for (int y = 5; y < 300; y += 10)
    {
      for (int x = 5; x < 300; x += 10)
      {
        double o[3], d[3], radiance[3];
        s.PixelRay(x, y, o, d);
        planetshading::PixelWithVolume(medium, *tables, o, d, s.SunDirection, radiance);
        for (int k = 0; k < 3; ++k)
        {
          const double want = planet_test::DisplayLevel(s.Atmosphere->GetExposure() * radiance[k]);
          if (want < 10.0 || want > 250.0)
          {
            continue;
          }
          const double error = std::abs(planet_test::Pixel(image, x, y)[k] - want);
          ++tested;
          within += error <= 3.0;
          worst = std::max(worst, error);
        }
      }
    }
    if (v == 1)
    {
      // The sky beside the day-side limb (rays that miss the ground): blue above red.
      double glow[3] = { 0, 0, 0 };
      int sky = 0;
      for (int y = 0; y < 300; y += 2)
      {
        for (int x = 0; x < 300; x += 2)
        {
          double o[3], d[3];
          s.PixelRay(x, y, o, d);
          const double b = vtkMath::Dot(o, d), c = vtkMath::Dot(o, o) - 1.0;
          const unsigned char* p = planet_test::Pixel(image, x, y);
          if ((b * b - c < 0.0 || b > 0.0) && p[2] > 8)
          {
            for (int k = 0; k < 3; ++k)
            {
              glow[k] += p[k];
            }
            ++sky;
          }
        }
      }
      Expect(sky > 100 && glow[2] > glow[0],
        "day-side limb: the sky's summed levels " + std::to_string(glow[0]) + ", " +
          std::to_string(glow[1]) + ", " + std::to_string(glow[2]) + " over " +
          std::to_string(sky) + " pixels (blue above red)");
    }
    Expect(tested > 200 && within >= 0.99 * tested,
      std::string(views[v].Name) + ": GPU within 3 levels of the tables' pixel on the CPU at " +
        std::to_string(within) + " of " + std::to_string(tested) + " samples (worst " +
        std::to_string(worst) + ")");
  }

  // The twilight arc: the sun just behind the planet, the limb's ring.
  {
    const double camera[3] = { 0, -4.4, 0 }, focal[3] = { 0, 0, 0 };
    s.Camera(camera, focal, 30.0);
    const double behind[3] = { 0.0, 1.0, 0.12 };
    s.SunTowards(behind);
    int nTables = 0, nSingle = 0;
    const auto tablesColour = MeanColour(s.Capture(), 8.0, nTables);
    s.Atmosphere->SetScatteringModelToSingleScattering();
    const auto singleColour = MeanColour(s.Capture(), 8.0, nSingle);
    s.Atmosphere->SetScatteringModelToPrecomputed();
    const double blueTables = tablesColour[2] / (tablesColour[0] + tablesColour[1] + tablesColour[2]);
    const double blueSingle = singleColour[2] / (singleColour[0] + singleColour[1] + singleColour[2]);
    Expect(nTables > 50 && blueTables > blueSingle,
      "twilight arc: blue share " + std::to_string(blueTables) + " with the tables (" +
        std::to_string(nTables) + " lit pixels), " + std::to_string(blueSingle) +
        " with single scattering (" + std::to_string(nSingle) + ")");
  }

  // A white cloud deck through the day-side limb's air, and the night side's limb.
  {
    vtkNew<vtkImageData> white;
    white->SetDimensions(8, 4, 1);
    white->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    std::fill_n(static_cast<unsigned char*>(white->GetScalarPointer()), 8 * 4 * 3, 255);
    s.SetLayer(vtkPlanetMapper::CLOUDS, white);
    s.Atmosphere->SetExposure(1.0);
    s.Camera(views[1].Camera, views[1].Focal, views[1].ViewAngle);
    s.SunTowards(views[1].Sun);
    vtkSmartPointer<vtkImageData> limb = s.Capture();
    // The disc's pixels next to the limb (the limb runs vertically at the view's centre).
    int count = 0;
    double ratio = 0.0;
    for (int y = 100; y < 200; y += 10)
    {
      for (int x = 0; x < 300; ++x)
      {
        double o[3], d[3], b, c;
        s.PixelRay(x, y, o, d);
        b = vtkMath::Dot(o, d);
        c = vtkMath::Dot(o, o) - 1.0;
        if (b * b - c > 0.0 && b * b - c < 0.02) // the ground, within 0.14 radii of the silhouette
        {
          const unsigned char* p = planet_test::Pixel(limb, x, y);
          ratio = std::max(ratio, static_cast<double>(std::max(p[0], std::max(p[1], p[2]))) /
                                    std::max(1, static_cast<int>(std::min(p[0], std::min(p[1], p[2])))));
          ++count;
        }
      }
    }
    Expect(count > 20 && ratio < 1.3,
      "white clouds through the day-side limb's air: largest channel ratio " + std::to_string(ratio) +
        " over " + std::to_string(count) + " pixels (under 1.3: near white)");
    s.SetLayer(vtkPlanetMapper::CLOUDS, nullptr);
    // The night side: the sun opposite the camera's side, 60 degrees beyond the terminator.
    const double camera[3] = { 0, -4.4, 0 }, focal[3] = { 0, 0, 0 };
    s.Camera(camera, focal, 30.0);
    const double far[3] = { 0.5, 0.866, 0.0 };
    s.SunTowards(far);
    vtkSmartPointer<vtkImageData> night = s.Capture();
    int brightest = 0;
    for (int y = 0; y < 300; ++y)
    {
      for (int x = 0; x < 150; ++x) // the side away from the sun
      {
        const unsigned char* p = planet_test::Pixel(night, x, y);
        brightest = std::max(brightest, static_cast<int>(std::max(p[0], std::max(p[1], p[2]))));
      }
    }
    Expect(brightest <= 2, "the night side's limb stays dark: brightest value " + std::to_string(brightest));
    s.Atmosphere->SetExposure(2.0);
  }

  // Back to single scattering: the first image, value for value.
  s.Atmosphere->SetScatteringModelToSingleScattering();
  s.Camera(views[0].Camera, views[0].Focal, views[0].ViewAngle);
  s.SunTowards(views[0].Sun);
  vtkSmartPointer<vtkImageData> again = s.Capture();
  int differing = 0;
  const auto* a = static_cast<const unsigned char*>(single->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(again->GetScalarPointer());
  for (vtkIdType i = 0; i < single->GetNumberOfPoints() * 3; ++i)
  {
    differing += a[i] != b[i];
  }
  Expect(differing == 0, "single scattering again: " + std::to_string(differing) + " values differ");
  return planet_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
