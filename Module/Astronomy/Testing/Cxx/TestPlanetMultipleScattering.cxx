// The multiple-scattering reference (PlanetMultipleScattering) and the
// precomputed tables (PlanetScatteringTables), on the CPU:
// - without air the ground is albedo x mu0 exactly, in both;
// - the reference's single scattering is the single-scattering reference's;
// - two seeds agree within their standard errors;
// - the higher orders' share grows with the air's density (a thin air
//   scatters mostly once);
// - the transmittance table matches a march of the same ray;
// - ozone takes most from the green: the zenith's transmittance from the
//   ground loses more in green than in red and blue of the ozone's share;
// - the tables' pixel of a day-side ground point is within 4 % of the
//   reference (the accuracy AtmosphereBenchmark tabulates for many rays);
// - a negative or NaN ozone absorption is refused with a warning naming it.
#include "PlanetMultipleScattering.h"
#include "PlanetScatteringTables.h"

#include "vtkNew.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace planetshading;

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += !ok;
}

AtmosphereMedium EarthWithOzone()
{
  vtkNew<vtkPlanetAtmosphere> air;
  AtmosphereMedium m = MediumOf(air);
  const double radius = air->GetPlanetRadius();
  const double ozone[3] = { 0.650e-6, 1.881e-6, 0.085e-6 }; // per metre, Bruneton 2017
  for (int k = 0; k < 3; ++k)
  {
    m.OzoneAbsorption[k] = ozone[k] * radius;
  }
  return m;
}

double Worst(const double a[3], const double b[3])
{
  double w = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    w = std::max(w, std::abs(a[k] / b[k] - 1.0));
  }
  return w;
}
} // namespace

int TestPlanetMultipleScattering(int, char*[])
{
  const AtmosphereMedium earth = EarthWithOzone();
  const double s45 = std::sqrt(0.5);
  const double above[3] = { 0, 0, 3 }, down[3] = { 0, 0, -1 }, sun45[3] = { s45, 0, s45 };
  MultipleScatteringOptions quick;
  quick.Paths = 32;
  quick.GroundPaths = 256;

  // No air: the ground alone.
  {
    AtmosphereMedium none = earth;
    for (int k = 0; k < 3; ++k)
    {
      none.RayleighScattering[k] = 0.0;
      none.OzoneAbsorption[k] = 0.0;
    }
    none.MieScattering = none.MieExtinction = 0.0;
    const MultipleScatteringSample s = ReferenceMultiple(none, 0.3, above, down, sun45, quick);
    ScatteringTables tables;
    tables.MultipleDirections = 16;
    BuildScatteringTables(none, 0.3, tables);
    double t[3];
    MarchWithTables(none, tables, above, down, sun45, 12, t);
    const double expected = 0.3 * s45;
    Expect(s.Ground && std::abs(s.Radiance[1] - expected) < 1e-9 && std::abs(t[1] - expected) < 1e-6,
           "no air: the ground is albedo x mu0 (" + std::to_string(s.Radiance[1]) + ", tables " +
             std::to_string(t[1]) + ", expected " + std::to_string(expected) + ")");
  }

  // Single scattering as the single-scattering reference (no ozone there).
  {
    AtmosphereMedium noOzone = earth;
    noOzone.OzoneAbsorption[0] = noOzone.OzoneAbsorption[1] = noOzone.OzoneAbsorption[2] = 0.0;
    const double o[3] = { 0, -3, 0 }, d[3] = { 0, 0.9426, 0.3339 }, sun[3] = { 0.5, 0, 0.866 };
    MultipleScatteringOptions single = quick;
    single.ViewSteps = 2000;
    single.SunSteps = 200;
    const MultipleScatteringSample s = ReferenceMultiple(noOzone, 0.3, o, d, sun, single);
    const AtmosphereSample r = Reference(noOzone, o, d, 1e30, sun, 2000, 200);
    Expect(Worst(s.Single, r.Inscattered) < 1e-3,
           "single scattering as Reference(): worst channel " + std::to_string(Worst(s.Single, r.Inscattered)));
  }

  // Two seeds, within their standard errors.
  {
    MultipleScatteringOptions a = quick, b = quick;
    b.Seed = 7;
    const MultipleScatteringSample sa = ReferenceMultiple(earth, 0.3, above, down, sun45, a);
    const MultipleScatteringSample sb = ReferenceMultiple(earth, 0.3, above, down, sun45, b);
    bool within = true;
    double worst = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double se = std::hypot(sa.StandardError[k], sb.StandardError[k]);
      within = within && se > 0.0 && std::abs(sa.Radiance[k] - sb.Radiance[k]) < 4.0 * se;
      worst = std::max(worst, std::abs(sa.Radiance[k] - sb.Radiance[k]) / se);
    }
    Expect(within, "two seeds agree within 4 standard errors (worst " + std::to_string(worst) + ")");
  }

  // The higher orders' share grows with the density.
  {
    const double o[3] = { 0, 0, 1.000001 }, up[3] = { 0, 0, 1 };
    auto share = [&](double scale)
    {
      AtmosphereMedium m = earth;
      for (int k = 0; k < 3; ++k)
      {
        m.RayleighScattering[k] *= scale;
        m.OzoneAbsorption[k] *= scale;
      }
      m.MieScattering *= scale;
      m.MieExtinction *= scale;
      const MultipleScatteringSample s = ReferenceMultiple(m, 0.0, o, up, sun45, quick);
      return 1.0 - s.Single[2] / s.Radiance[2];
    };
    const double thin = share(0.05), normal = share(1.0);
    Expect(thin > 0.0 && thin < 0.25 * normal,
           "the zenith sky's higher orders (blue): " + std::to_string(thin) + " of the light in a " +
             "twentieth of the air, " + std::to_string(normal) + " in the Earth's");
  }

  ScatteringTables tables;
  BuildScatteringTables(earth, 0.3, tables);
  // The transmittance table against a march.
  {
    double worst = 0.0;
    for (double r : { 1.0, 1.002, 1.008 })
    {
      for (double mu : { 1.0, 0.3, 0.05, -0.02 })
      {
        const double p[3] = { 0, 0, r }, w[3] = { std::sqrt(1.0 - mu * mu), 0, mu };
        double marched[3], read[3];
        SunTransmittanceMarched(earth, p, w, 500, marched);
        TableTransmittance(tables, r, mu, read);
        if (marched[1] > 0.05)
        {
          worst = std::max(worst, Worst(read, marched));
        }
      }
    }
    Expect(worst < 0.01, "the transmittance table within 1 % of a march: " + std::to_string(worst));
  }
  // Ozone: the zenith from the ground.
  {
    AtmosphereMedium noOzone = earth;
    noOzone.OzoneAbsorption[0] = noOzone.OzoneAbsorption[1] = noOzone.OzoneAbsorption[2] = 0.0;
    const double p[3] = { 0, 0, 1 }, up[3] = { 0, 0, 1 };
    double with[3], without[3];
    SunTransmittanceMarched(earth, p, up, 500, with);
    SunTransmittanceMarched(noOzone, p, up, 500, without);
    const double loss[3] = { 1 - with[0] / without[0], 1 - with[1] / without[1], 1 - with[2] / without[2] };
    Expect(loss[1] > loss[0] && loss[0] > loss[2] && loss[1] > 0.02 && loss[1] < 0.05,
           "ozone at the zenith takes " + std::to_string(loss[0]) + ", " + std::to_string(loss[1]) +
             ", " + std::to_string(loss[2]) + " (R, G, B)");
  }
  // The tables' day-side ground pixel against the reference.
  {
    double t[3];
    MarchWithTables(earth, tables, above, down, sun45, 12, t);
    const MultipleScatteringSample s = ReferenceMultiple(earth, 0.3, above, down, sun45);
    Expect(Worst(t, s.Radiance) < 0.04,
           "the tables' nadir pixel (sun at 45 degrees) within 4 % of the reference: " +
             std::to_string(Worst(t, s.Radiance)));
  }
  // Bad ozone: a warning naming the values, and 0 kept.
  {
    vtkNew<vtkPlanetAtmosphere> air;
    vtkNew<vtkTest::ErrorObserver> warnings;
    air->AddObserver(vtkCommand::WarningEvent, warnings);
    air->SetOzoneAbsorption(-1e-6, std::nan(""), 2e-6);
    const double* kept = air->GetOzoneAbsorption();
    Expect(warnings->GetWarning() &&
             warnings->GetWarningMessage().find("SetOzoneAbsorption(-1e-06") != std::string::npos &&
             kept[0] == 0.0 && kept[1] == 0.0 && kept[2] == 2e-6,
           "bad ozone refused: " + warnings->GetWarningMessage());
  }
  return failures == 0 ? 0 : 1;
}
