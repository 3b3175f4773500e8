// vtkPlanetAtmosphere without OpenGL: the reference integrator converges, the
// shaders' sun transmittance (Chapman's function) and view integration
// against it, the physics it must reproduce (one air mass, phase functions
// that integrate to 1, a glow that fades before the top, Mars' red-weighted
// air) and the sun taken from a renderer's lights.
#include "PlanetTestScene.h" // for DisplayLevel

#include "vtkActor.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

struct Ray
{
  double O[3], D[3];
};

/// Rays along +y from y = -4.4 at impact parameters b (planet radii) around
/// the disc: limb rays from the ground to the top and rays onto the disc.
std::vector<Ray> TestRays()
{
  std::vector<Ray> rays;
  for (int k = 0; k < 8; ++k)
  {
    const double phi = k * 2.0 * vtkMath::Pi() / 8;
    for (double b : { 0.0, 0.5, 0.9, 0.98, 0.999, 1.0005, 1.002, 1.004, 1.008, 1.012 })
    {
      rays.push_back({ { b * std::cos(phi), -4.4, b * std::sin(phi) }, { 0, 1, 0 } });
    }
  }
  return rays;
}

double Rel(double a, double b)
{
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}
} // namespace

int TestPlanetAtmosphereModel(int, char*[])
{
  vtkNew<vtkPlanetAtmosphere> atmosphere; // the Earth preset by default
  const double s60 = std::sin(vtkMath::RadiansFromDegrees(60.0));
  const double sun[3] = { s60, -0.5, 0.0 }; // phase angle 60 degrees
  const std::vector<Ray> rays = TestRays();

  // 1. The reference converges: doubling its steps changes nothing that matters.
  double change = 0.0;
  std::vector<std::array<double, 3>> reference;
  for (const Ray& r : rays)
  {
    double s[3], t[3], s2[3], t2[3];
    atmosphere->Reference(r.O, r.D, 1e30, sun, 2000, 200, s, t);
    atmosphere->Reference(r.O, r.D, 1e30, sun, 4000, 400, s2, t2);
    for (int k = 0; k < 3; ++k)
    {
      if (s2[k] > 1e-3)
      {
        change = std::max(change, Rel(s[k], s2[k]));
      }
    }
    reference.push_back({ s2[0], s2[1], s2[2] });
  }
  std::printf("reference, 2000x200 steps against 4000x400: max relative change %.2e\n", change);
  Expect(change < 1e-4, "the reference integrator has converged (< 1e-4)");

  // 2. The shaders' sun transmittance (Chapman) against a 2000-step march.
  double chapman = 0.0;
  for (double h : { 0.0, 1e3, 5e3, 20e3, 60e3 })
  {
    for (double mu : { 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.0 })
    {
      const double r = 1.0 + h / atmosphere->GetPlanetRadius();
      const double p[3] = { r, 0, 0 }, s[3] = { mu, std::sqrt(1.0 - mu * mu), 0 };
      double marched[3], approximated[3];
      atmosphere->SunTransmittance(p, s, 2000, marched);
      atmosphere->SunTransmittance(p, s, 0, approximated);
      for (int k = 0; k < 3; ++k)
      {
        chapman = std::max(chapman, std::abs(marched[k] - approximated[k]));
      }
    }
  }
  std::printf("sun transmittance, Chapman against the march: max difference %.4f\n", chapman);
  Expect(chapman < 0.01, "Chapman's function is within 0.01 of the marched transmittance");

  // 3. The shaders' algorithm against the reference: error falls with the
  //    segments, and the default meets the 3 % target on these rays.
  double previous = 1e9;
  bool falls = true;
  for (int segments : { 4, 8, 12, 16, 32 })
  {
    double sum2 = 0.0, worst = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
      double s[3], t[3];
      atmosphere->Shader(rays[i].O, rays[i].D, 1e30, sun, segments, s, t);
      for (int k = 0; k < 3; ++k)
      {
        if (reference[i][k] > 0.01)
        {
          const double e = Rel(s[k], reference[i][k]);
          sum2 += e * e;
          worst = std::max(worst, e);
          ++n;
        }
      }
    }
    const double rms = std::sqrt(sum2 / n);
    std::printf("%2d segments: relative RMS %.4f, max %.4f (%d values)\n", segments, rms, worst, n);
    falls = falls && rms < previous;
    previous = rms;
    if (segments == atmosphere->GetViewSamples())
    {
      Expect(rms <= 0.03, "the default segments meet 3 % RMS against the reference");
    }
  }
  Expect(falls, "the error falls as segments are added");

  // 4. One air mass: the vertical transmittance is exp(-beta H (1 - e^(-top/H)))
  //    per species, about 24 % less blue at sea level.
  {
    const double o[3] = { 0, 0, 1.0 }, up[3] = { 0, 0, 1 };
    double s[3], t[3];
    atmosphere->Reference(o, up, 1e30, up, 4000, 10, s, t);
    const double top = atmosphere->GetAtmosphereHeight();
    auto column = [top](double beta, double h) { return beta * h * (1.0 - std::exp(-top / h)); };
    bool exact = true;
    for (int k = 0; k < 3; ++k)
    {
      const double expected = std::exp(
        -column(atmosphere->GetRayleighScattering()[k], atmosphere->GetRayleighScaleHeight()) -
        column(atmosphere->GetMieExtinction(), atmosphere->GetMieScaleHeight()));
      exact = exact && Rel(t[k], expected) < 1e-5;
    }
    std::printf("one air mass: T = %.4f %.4f %.4f\n", t[0], t[1], t[2]);
    Expect(exact, "vertical transmittance = the analytic column (1e-5)");
    Expect(t[2] > 0.74 && t[2] < 0.78 && t[0] > t[1] && t[1] > t[2], "blue loses about 24 %");
  }

  // 5. The phase functions integrate to 1 over the sphere.
  {
    double rayleigh = 0.0, mie = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i)
    {
      const double c = -1.0 + (i + 0.5) * 2.0 / n, dOmega = 2.0 * vtkMath::Pi() * 2.0 / n;
      rayleigh += vtkPlanetAtmosphere::RayleighPhase(c) * dOmega;
      mie += vtkPlanetAtmosphere::MiePhase(c, atmosphere->GetMieAsymmetry()) * dOmega;
    }
    std::printf("phase integrals: Rayleigh %.6f, Mie (g %.2f) %.6f\n", rayleigh,
                atmosphere->GetMieAsymmetry(), mie);
    Expect(std::abs(rayleigh - 1.0) < 1e-6 && std::abs(mie - 1.0) < 1e-3,
           "both phase functions integrate to 1");
  }

  // 6. The glow fades before the top: a ray grazing the top edge scatters
  //    less than one display level at the default exposure, Earth and Mars.
  for (int preset = 0; preset < 2; ++preset)
  {
    vtkNew<vtkPlanetAtmosphere> a;
    if (preset == 1)
    {
      a->SetMarsPreset();
    }
    const double top = a->GetTopRadius();
    const double o[3] = { 0.999 * top, -4.4, 0 }, d[3] = { 0, 1, 0 };
    const double sideSun[3] = { 1, 0, 0 };
    double s[3], t[3];
    a->Reference(o, d, 1e30, sideSun, 2000, 200, s, t);
    const double level = planet_test::DisplayLevel(std::max({ s[0], s[1], s[2] }));
    std::printf("%s: glow at 0.999 of the top: %.3f levels\n", preset ? "Mars" : "Earth", level);
    Expect(level < 1.0, std::string(preset ? "Mars" : "Earth") + " glow below 1 level at the top");
  }

  // 7. Mars' air scatters red more than blue (its preset's Rayleigh term).
  {
    vtkNew<vtkPlanetAtmosphere> mars;
    mars->SetMarsPreset();
    const double o[3] = { 1.004, -4.4, 0 }, d[3] = { 0, 1, 0 }, side[3] = { 1, 0, 0 };
    double s[3], t[3];
    mars->Reference(o, d, 1e30, side, 2000, 200, s, t);
    std::printf("Mars limb: S = %.4f %.4f %.4f\n", s[0], s[1], s[2]);
    Expect(s[0] > s[2], "Mars' limb is redder than it is blue");
  }

  // 8. The sun from a renderer: the first light that is on, in model coordinates.
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkLight> off, sunLight, second;
    off->SetSwitch(false);
    off->SetPosition(0, 0, 1);
    sunLight->SetLightTypeToSceneLight();
    sunLight->SetPositional(false);
    sunLight->SetPosition(1, 0, 0);
    sunLight->SetFocalPoint(0, 0, 0);
    sunLight->SetColor(1.0, 0.5, 0.25);
    sunLight->SetIntensity(2.0);
    second->SetPosition(0, 1, 0);
    renderer->AddLight(off);
    renderer->AddLight(sunLight);
    renderer->AddLight(second);
    vtkNew<vtkActor> actor;
    actor->RotateZ(90.0); // model +x is world +y: world +x is model -y
    double direction[3], colour[3];
    const bool found = vtkPlanetAtmosphere::GetSun(renderer, actor, direction, colour);
    std::printf("sun in model coordinates: (%g, %g, %g), colour (%g, %g, %g)\n", direction[0],
                direction[1], direction[2], colour[0], colour[1], colour[2]);
    Expect(found && std::abs(direction[1] + 1.0) < 1e-12 && std::abs(direction[0]) < 1e-12,
           "the first switched-on light, turned into the actor's model frame");
    Expect(colour[0] == 2.0 && colour[1] == 1.0 && colour[2] == 0.5, "colour times intensity");
    sunLight->SetPositional(true);
    sunLight->SetPosition(0, 0, 5); // seen from the model's origin
    vtkPlanetAtmosphere::GetSun(renderer, actor, direction, colour);
    Expect(std::abs(direction[2] - 1.0) < 1e-12,
           "a positional light is seen from the model's origin");
    vtkNew<vtkRenderer> dark;
    Expect(!vtkPlanetAtmosphere::GetSun(dark, actor, direction, colour), "no light: no sun");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
