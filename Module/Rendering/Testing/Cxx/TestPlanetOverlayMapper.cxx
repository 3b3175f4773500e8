// vtkPlanetOverlayMapper: graticule lines over a black planet, sampled where
// their points project, against the colour the CPU predicts for each mode:
// - neither lit nor through the air: VTK's own unlit lines, pixel for pixel;
// - lit: Lambert on the radial normal under the directional sun, NightLevel
//   on the night side;
// - through the air: the line's colour times the view ray's transmittance
//   plus the displayed scattered light (the shaders' algorithm on the CPU,
//   vtkPlanetAtmosphere::Shader);
// - lit and through the air: the sun through the air too, and the air's
//   display on the whole, as for the ground.
// A lit line with no light on warns once.
#include "PlanetAtmosphereScene.h"

#include "vtkPlanetGraticuleSource.h"
#include "vtkPlanetOverlayMapper.h"
#include "vtkPolyDataMapper.h"
#include "vtkTestErrorObserver.h"

#include <array>

namespace
{
constexpr double Colour[3] = { 1.0, 0.55, 0.2 }; // display values
constexpr double NightLevel = 0.3;

double Linear(double display)
{
  return display <= 0.04045 ? display / 12.92 : std::pow((display + 0.055) / 1.055, 2.4);
}

double Displayed(vtkPlanetAtmosphere* air, double radiance)
{
  const double x = air->GetExposure() * radiance;
  return air->GetToneCurve() == vtkPlanetAtmosphere::TONE_EXPONENTIAL ? 1.0 - std::exp(-x) : x;
}

/// The expected display levels of the line point p seen through pixel (x, y).
std::array<double, 3> Expected(planet_test::AtmosphereScene& s, const double p[3], int x, int y,
                               bool lit, bool air)
{
  double n[3] = { p[0], p[1], p[2] };
  vtkMath::Normalize(n);
  const double mu = std::max(0.0, vtkMath::Dot(n, s.SunDirection));
  double sunT[3] = { 1, 1, 1 }, viewS[3] = { 0, 0, 0 }, viewT[3] = { 1, 1, 1 };
  if (air)
  {
    double o[3], d[3];
    s.PixelRay(x, y, o, d);
    s.Atmosphere->Shader(o, d, 1e30, s.SunDirection, s.Atmosphere->GetViewSamples(), viewS, viewT);
    s.Atmosphere->SunTransmittance(n, s.SunDirection, 0, sunT);
  }
  std::array<double, 3> levels{};
  for (int k = 0; k < 3; ++k)
  {
    double c = Linear(Colour[k]);
    if (lit)
    {
      c *= NightLevel + mu * sunT[k];
    }
    if (air)
    {
      c = lit ? Displayed(s.Atmosphere, c * viewT[k] + viewS[k])
              : c * viewT[k] + Displayed(s.Atmosphere, viewS[k]);
    }
    levels[k] = planet_test::DisplayLevel(c);
  }
  return levels;
}

struct Agreement
{
  int Tested = 0, Within = 0, Night = 0;
  double Worst = 0.0;
};

/// Line points facing the camera (away from the limb and the image's edge)
/// whose pixel matches the expectation within `tolerance` levels.
Agreement Compare(planet_test::AtmosphereScene& s, vtkPolyData* lines, vtkImageData* image,
                  bool lit, bool air, double tolerance)
{
  Agreement a;
  double eye[3];
  s.Renderer->GetActiveCamera()->GetPosition(eye);
  int dims[3];
  image->GetDimensions(dims);
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); i += 3)
  {
    double p[3], d[3];
    lines->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      d[c] = eye[c] - p[c];
    }
    vtkMath::Normalize(d);
    double n[3] = { p[0], p[1], p[2] };
    vtkMath::Normalize(n);
    const double sunCosine = vtkMath::Dot(n, s.SunDirection);
    // Facing the camera; off the terminator's band, where a pixel's
    // fragments span both sides.
    if (vtkMath::Dot(n, d) < 0.35 || std::abs(sunCosine) < 0.1)
    {
      continue;
    }
    s.Renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    s.Renderer->WorldToDisplay();
    const double* q = s.Renderer->GetDisplayPoint();
    const int x = static_cast<int>(q[0]), y = static_cast<int>(q[1]);
    if (x < 2 || y < 2 || x >= dims[0] - 2 || y >= dims[1] - 2)
    {
      continue;
    }
    const std::array<double, 3> want = Expected(s, p, x, y, lit, air);
    const unsigned char* got = planet_test::Pixel(image, x, y);
    double error = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      error = std::max(error, std::abs(got[k] - want[k]));
    }
    ++a.Tested;
    a.Night += sunCosine < 0.0;
    a.Within += error <= tolerance;
    a.Worst = std::max(a.Worst, error);
  }
  return a;
}
} // namespace

int TestPlanetOverlayMapper(int, char*[])
{
  using planet_test::Expect;
  planet_test::AtmosphereScene s(300, 300, 128);
  s.Actor->GetProperty()->SetColor(0, 0, 0); // a black planet: only the lines show
  s.Sky->VisibilityOff();
  s.LookFrom(-30, 15, 3.2);
  s.SunAbove(-90, 10); // the terminator across the disc
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();

  vtkNew<vtkPlanetGraticuleSource> graticule;
  graticule->SetSpacing(10.0);
  graticule->SetStep(0.25);
  graticule->Update();
  vtkPolyData* lines = graticule->GetOutput();
  vtkNew<vtkPlanetOverlayMapper> overlay;
  overlay->SetInputConnection(graticule->GetOutputPort());
  overlay->ScalarVisibilityOff();
  overlay->SetNightLevel(NightLevel);
  vtkNew<vtkActor> actor;
  actor->SetMapper(overlay);
  actor->GetProperty()->SetColor(Colour[0], Colour[1], Colour[2]);
  actor->GetProperty()->SetLineWidth(3.0);
  actor->GetProperty()->LightingOff();
  s.Renderer->AddActor(actor);
  s.Mapper->SetAtmosphere(nullptr);

  // Neither lit nor through the air: VTK's own lines, pixel for pixel.
  vtkSmartPointer<vtkImageData> ours = s.Capture();
  vtkNew<vtkPolyDataMapper> plain;
  plain->SetInputConnection(graticule->GetOutputPort());
  plain->ScalarVisibilityOff();
  plain->SetRelativeCoincidentTopologyLineOffsetParameters(-2, -4);
  actor->SetMapper(plain);
  vtkSmartPointer<vtkImageData> vtks = s.Capture();
  actor->SetMapper(overlay);
  int differing = 0, lineValues = 0;
  const auto* a = static_cast<const unsigned char*>(ours->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(vtks->GetScalarPointer());
  for (vtkIdType i = 0; i < ours->GetNumberOfPoints() * 3; ++i)
  {
    differing += a[i] != b[i];
    lineValues += a[i] > 0;
  }
  Expect(differing == 0 && lineValues > 3000,
    "unlit, no air: equals vtkPolyDataMapper's lines: " + std::to_string(differing) +
      " values differ (" + std::to_string(lineValues) + " line values)");

  struct Mode
  {
    const char* Name;
    bool Lit, Air;
  };
  for (const Mode& m : { Mode{ "lit", true, false }, Mode{ "through the air", false, true },
                         Mode{ "lit, through the air", true, true } })
  {
    overlay->SetLit(m.Lit);
    overlay->SetAtmosphere(m.Air ? s.Atmosphere.GetPointer() : nullptr);
    s.Mapper->SetAtmosphere(m.Air ? s.Atmosphere.GetPointer() : nullptr);
    const Agreement g = Compare(s, lines, s.Capture(), m.Lit, m.Air, 4.0);
    const double share = g.Tested ? static_cast<double>(g.Within) / g.Tested : 0.0;
    Expect(g.Tested > 300 && (!m.Lit || g.Night > 50) && share >= 0.99,
      std::string(m.Name) + ": line pixels within 4 levels of the CPU's colour: " +
        std::to_string(g.Within) + " of " + std::to_string(g.Tested) + " (" +
        std::to_string(g.Night) + " on the night side), worst " + std::to_string(g.Worst));
  }

  // The limb's air over an unlit line: what it adds is blue.
  {
    overlay->SetLit(false);
    overlay->SetAtmosphere(s.Atmosphere);
    vtkSmartPointer<vtkImageData> withAir = s.Capture();
    overlay->SetAtmosphere(nullptr);
    vtkSmartPointer<vtkImageData> without = s.Capture();
    double added[3] = { 0, 0, 0 };
    const auto* w = static_cast<const unsigned char*>(withAir->GetScalarPointer());
    const auto* o = static_cast<const unsigned char*>(without->GetScalarPointer());
    for (vtkIdType i = 0; i < withAir->GetNumberOfPoints(); ++i)
    {
      if (o[3 * i] > 200) // a line pixel
      {
        for (int k = 0; k < 3; ++k)
        {
          added[k] += w[3 * i + k] - o[3 * i + k];
        }
      }
    }
    Expect(added[2] > 0.0 && added[2] > added[0],
      "the air over unlit lines adds more blue than red: " + std::to_string(added[2]) + " vs " +
        std::to_string(added[0]) + " levels in all");
  }

  // Lit with no light on: one warning, and the lines at their night level.
  {
    overlay->SetLit(true);
    overlay->SetAtmosphere(nullptr);
    s.Mapper->SetAtmosphere(nullptr);
    s.Sun->SwitchOff();
    s.Renderer->AutomaticLightCreationOff(); // else VTK adds a headlight
    vtkNew<vtkTest::ErrorObserver> warnings;
    overlay->AddObserver(vtkCommand::WarningEvent, warnings);
    s.Capture();
    s.Capture();
    const std::string text = warnings->GetWarningMessage();
    int count = 0;
    for (std::size_t at = text.find("no light is on"); at != std::string::npos;
         at = text.find("no light is on", at + 1))
    {
      ++count;
    }
    Expect(count == 1, "lit with no light on: one warning over two renders, got " +
        std::to_string(count) + ": " + text);
    s.Sun->SwitchOn();
  }
  return planet_test::Failures() == 0 ? 0 : 1;
}
