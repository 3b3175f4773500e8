// vtkSunEphemeris against published almanac values, typed in with their
// sources, and round trips through the light and the planet's rotation.
#include "vtkSunEphemeris.h"

#include "vtkActor.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <string>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

/// Difference of two angles in degrees, wrapped to [0, 180].
double AngleDifference(double a, double b)
{
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

/// Geographic latitude and longitude (degrees) of a model-frame direction,
/// with the texture's longitude origin.
void LatLon(const double d[3], double origin, double& lat, double& lon)
{
  lat = std::asin(d[2] / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])) * 180.0 / M_PI;
  lon = std::atan2(d[1], d[0]) * 180.0 / M_PI + origin;
}

void AlmanacValues()
{
  vtkNew<vtkSunEphemeris> sun;
  // Julian dates: J2000.0 and the Unix epoch, by definition.
  sun->SetUTC(2000, 1, 1, 12, 0, 0.0);
  Expect(sun->GetJulianDate() == 2451545.0, "2000-01-01 12:00 UTC is JD 2451545.0");
  Expect(vtkSunEphemeris::ToJulianDate(1970, 1, 1, 0, 0, 0.0) == 2440587.5,
         "1970-01-01 00:00 UTC is JD 2440587.5");

  // USNO, "Earth's Seasons": the 2024 June solstice at 2024-06-20 20:51 UTC,
  // the March equinox at 2024-03-20 03:06 UTC. At the solstice the sun stands
  // over the Tropic of Cancer, 23 deg 26' 10" (23.4361) in 2024.
  sun->SetUTC("2024-06-20T20:51:00Z");
  const double solstice = sun->GetDeclination();
  std::cout << "  2024 June solstice: declination " << solstice << "\n";
  Expect(std::abs(solstice - 23.4361) < 0.05, "June solstice 2024: declination 23.436 (0.05)");
  sun->AddHours(24.0);
  const double dayAfter = sun->GetDeclination();
  sun->AddHours(-48.0);
  Expect(dayAfter < solstice && sun->GetDeclination() < solstice,
         "... the largest declination of the days around it");
  sun->SetUTC("2024-03-20T03:06:00Z");
  std::cout << "  2024 March equinox: declination " << sun->GetDeclination() << "\n";
  Expect(std::abs(sun->GetDeclination()) < 0.05, "March equinox 2024: declination 0 (0.05)");

  // Equation of time at 12:00 UT, Royal Greenwich Observatory values for 2001
  // (geoastro.de/SME/details/eqt.htm): -14 min 20 s near 12 February,
  // +16 min 24 s near 4 November; zero near 15 April, 14 June, 1 September and
  // 25 December (Oxford Dictionary of Astronomy). The tables round and the
  // extreme dates are near, hence 20 s and 45 s.
  struct EoT
  {
    int Month, Day;
    double Minutes, Tolerance;
  };
  const EoT table[] = { { 2, 12, -(14 + 20 / 60.0), 20 / 60.0 },
                        { 11, 4, 16 + 24 / 60.0, 20 / 60.0 },
                        { 4, 15, 0.0, 0.75 },
                        { 6, 14, 0.0, 0.75 },
                        { 9, 1, 0.0, 0.75 },
                        { 12, 25, 0.0, 0.75 } };
  for (const EoT& e : table)
  {
    sun->SetUTC(2001, e.Month, e.Day, 12, 0, 0.0);
    const double eot = sun->GetEquationOfTime();
    std::cout << "  2001-" << e.Month << "-" << e.Day << ": equation of time " << eot << " min\n";
    Expect(std::abs(eot - e.Minutes) <= e.Tolerance,
           "equation of time on 2001-" + std::to_string(e.Month) + "-" + std::to_string(e.Day));
  }

  // The 1996 Air Almanac: the sun's Greenwich hour angle on 1996-09-18 at
  // 07:20 UT is 291 deg 28.8' (quoted by G. Talge, NavList, 1996-08-28), so
  // the subsolar longitude is -291.48 = 68.52 east.
  sun->SetUTC(1996, 9, 18, 7, 20, 0.0);
  const double lon = sun->GetSubsolarLongitude();
  std::cout << "  1996-09-18 07:20 UT: subsolar longitude " << lon << "\n";
  Expect(AngleDifference(lon, 360.0 - (291.0 + 28.8 / 60.0)) < 0.05,
         "subsolar point on 1996-09-18 07:20 UT: the Air Almanac's (0.05)");

  // The two routes to the subsolar longitude agree: RA - GMST, and the
  // equation of time, lon = -15 (UT - 12 + EoT / 60).
  for (const char* instant : { "2024-06-20T20:51:00Z", "2026-12-14T12:00:00Z" })
  {
    sun->SetUTC(instant);
    const double ut = std::fmod(sun->GetJulianDate() - 0.5, 1.0) * 24.0;
    const double fromEoT = -15.0 * (ut - 12.0 + sun->GetEquationOfTime() / 60.0);
    Expect(AngleDifference(sun->GetSubsolarLongitude(), fromEoT) < 0.01,
           std::string(instant) + ": RA - GMST and the equation of time agree (0.01)");
  }
}

void RoundTrips()
{
  vtkNew<vtkSunEphemeris> sun;
  sun->SetUTC("2026-12-14T12:00:00Z");
  const double lat = sun->GetSubsolarLatitude(), lon = sun->GetSubsolarLongitude();
  // A turned, moved and scaled planet: the light, brought back into the
  // planet's model frame, points at the subsolar point.
  vtkNew<vtkActor> planet;
  planet->SetOrientation(10, 20, 30);
  planet->SetPosition(5, -3, 2);
  planet->SetScale(2.5);
  vtkNew<vtkLight> light;
  sun->ApplyToLight(light, planet);
  double pos[3], focal[3];
  light->GetPosition(pos);
  light->GetFocalPoint(focal);
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(planet->GetMatrix(), inverse);
  const double p[4] = { pos[0], pos[1], pos[2], 1.0 }, f[4] = { focal[0], focal[1], focal[2], 1.0 };
  double pm[4], fm[4];
  inverse->MultiplyPoint(p, pm);
  inverse->MultiplyPoint(f, fm);
  const double d[3] = { pm[0] - fm[0], pm[1] - fm[1], pm[2] - fm[2] };
  double lightLat, lightLon;
  LatLon(d, sun->GetTextureLongitudeOrigin(), lightLat, lightLon);
  Expect(!light->GetPositional() && light->LightTypeIsSceneLight() &&
           std::abs(fm[0]) + std::abs(fm[1]) + std::abs(fm[2]) < 1e-9,
         "the light: directional, a scene light, aimed at the planet's centre");
  Expect(std::abs(lightLat - lat) < 1e-9 && AngleDifference(lightLon, lon) < 1e-9,
         "the light in the planet's frame points at the subsolar point");
  double direction[3];
  sun->GetSunDirection(direction);
  const double* pointer = sun->GetSunDirection(); // the wrappers' form
  LatLon(pointer, sun->GetTextureLongitudeOrigin(), lightLat, lightLon);
  Expect(pointer[0] == direction[0] && pointer[1] == direction[1] && pointer[2] == direction[2] &&
           std::abs(lightLat - lat) < 1e-9 && AngleDifference(lightLon, lon) < 1e-9,
         "GetSunDirection() (for wrappers) = GetSunDirection(double[3])");

  // A planet turned by the sidereal time under the sun fixed to the stars:
  // the same point under the sun.
  vtkNew<vtkActor> turning;
  sun->ApplyToPlanet(turning);
  double inertial[3];
  sun->GetSunDirectionInertial(inertial);
  vtkNew<vtkMatrix4x4> back;
  vtkMatrix4x4::Invert(turning->GetMatrix(), back);
  const double in[4] = { inertial[0], inertial[1], inertial[2], 0.0 };
  double model[4];
  back->MultiplyPoint(in, model);
  double turnedLat, turnedLon;
  LatLon(model, sun->GetTextureLongitudeOrigin(), turnedLat, turnedLon);
  Expect(std::abs(turnedLat - lat) < 1e-9 && AngleDifference(turnedLon, lon) < 1e-6,
         "planet turned by GMST, sun fixed to the stars: the same subsolar point");
}

void Strings()
{
  vtkNew<vtkSunEphemeris> sun;
  Expect(sun->SetUTC(std::string("2026-12-14T12:00:00Z")) &&
           sun->GetUTCString() == "2026-12-14T12:00:00Z",
         "an ISO 8601 UTC string round trip");
  Expect(sun->SetUTC(std::string("2024-02-29T23:59:30.5+00:00")) &&
           sun->GetUTCString() == "2024-02-29T23:59:31Z",
         "a leap day, fractional seconds and +00:00");
  vtkNew<vtkTest::ErrorObserver> errors;
  sun->AddObserver(vtkCommand::ErrorEvent, errors);
  const double kept = sun->GetJulianDate();
  struct Bad
  {
    const char* Text;
    const char* Why;
  };
  for (const Bad& b : { Bad{ "2026-02-29T00:00:00Z", "no such date" },
                        Bad{ "2026-12-14 12:00", "not of the form" },
                        Bad{ "2026-12-14T12:00:00+01:00", "must be UTC" },
                        Bad{ "2026-12-14T24:00:00Z", "no such time of day" } })
  {
    errors->Clear();
    const bool accepted = sun->SetUTC(std::string(b.Text));
    Expect(!accepted && errors->GetErrorMessage().find(b.Why) != std::string::npos &&
             sun->GetJulianDate() == kept,
           std::string("\"") + b.Text + "\": refused (" + b.Why + "), the instant kept");
  }
}
} // namespace

int TestSunEphemeris(int, char*[])
{
  AlmanacValues();
  RoundTrips();
  Strings();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
