/**
 * @class   vtkSunEphemeris
 * @brief   where the sun stands over the Earth at a UTC instant
 *
 * vtkSunEphemeris gives, for a UTC instant, the sun's apparent right
 * ascension and declination, the equation of time, the Earth's rotation
 * (Greenwich mean sidereal time) and from them the subsolar point: the
 * latitude and longitude where the sun is overhead. It places a vtkLight (a
 * directional scene light: the sun is far) so that a planet drawn by
 * vtkPlanetMapper is lit as the Earth was at that instant.
 *
 * The sun: the low-precision solar coordinates of the Astronomical Almanac as
 * the U.S. Naval Observatory publishes them (aa.usno.navy.mil/faq/sun_approx):
 * with D = JD - 2451545.0, g = 357.529 + 0.98560028 D, q = 280.459 +
 * 0.98564736 D, lambda = q + 1.915 sin g + 0.020 sin 2g, epsilon = 23.439 -
 * 0.00000036 D (degrees), RA = atan2(cos epsilon sin lambda, cos lambda),
 * dec = asin(sin epsilon sin lambda), equation of time = q - RA. About 0.01
 * degree from 1950 to 2050, one arcminute within two centuries of 2000.
 *
 * The Earth's rotation: GMST = 24110.54841 + 8640184.812866 T + 0.093104 T^2 -
 * 6.2e-6 T^3 seconds at 0h UT (T in Julian centuries from J2000.0), plus the
 * sidereal rate times the seconds since 0h, as in Cesium and SLALIB. UTC is
 * used for UT1 (they differ by less than 0.9 s, 0.004 degree of rotation).
 * The subsolar point is (dec, RA - GMST), east longitudes positive.
 *
 * The planet's frame: north along +z, and the texture convention of
 * vtkTexturedSphereSource with an equirectangular map: texture u runs east
 * with longitude, u = 0 at TextureLongitudeOrigin (default -180: a map whose
 * left edge is 180 degrees west, as the bundled NASA maps), so longitude L
 * lies at the angle (L - TextureLongitudeOrigin) from +x about +z.
 *
 * Two ways to use it: ApplyToLight() keeps the planet still and moves the
 * sun (the Earth-fixed view, as PlanetViewer does); ApplyToPlanet() with
 * GetSunDirectionInertial() turns the planet by the sidereal time under a
 * sun fixed against the stars. Both give the same subsolar point.
 *
 * Pure arithmetic: no OpenGL, usable and testable without a window.
 *
 * @sa vtkPlanetMapper
 */

#ifndef vtkSunEphemeris_h
#define vtkSunEphemeris_h

#include "PlanetShadingAstronomyModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class vtkLight;
class vtkProp3D;

class PLANETSHADINGASTRONOMY_EXPORT vtkSunEphemeris : public vtkObject
{
public:
  static vtkSunEphemeris* New();
  vtkTypeMacro(vtkSunEphemeris, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The instant as a Julian date in UTC (default 2451545.0, 2000-01-01 12:00).
   */
  vtkSetMacro(JulianDate, double);
  vtkGetMacro(JulianDate, double);
  ///@}

  /// The instant from a UTC calendar date and time of day.
  void SetUTC(int year, int month, int day, int hour, int minute, double second);

  /**
   * The instant from an ISO 8601 UTC string, "2026-12-14T12:00:00Z" (the
   * seconds may have a fraction; "Z" or "+00:00" may close it). Returns false,
   * with an error naming what is wrong, and keeps the instant otherwise.
   */
  bool SetUTC(const std::string& iso8601);

  /// The instant as "YYYY-MM-DDTHH:MM:SSZ" (rounded to the second).
  std::string GetUTCString() const;

  /// Moves the instant by `hours` (negative: back).
  void AddHours(double hours);

  ///@{
  /// The sun, apparent geocentric (degrees; right ascension in [0, 360)).
  double GetRightAscension() const;
  double GetDeclination() const;
  ///@}

  /// Apparent minus mean solar time, in minutes (-14 in February, +16 in November).
  double GetEquationOfTime() const;

  /// Greenwich mean sidereal time, in degrees [0, 360).
  double GetGreenwichMeanSiderealTime() const;

  ///@{
  /// Where the sun is overhead: latitude, and longitude east in (-180, 180].
  double GetSubsolarLatitude() const;
  double GetSubsolarLongitude() const;
  ///@}

  ///@{
  /**
   * Longitude (degrees east) at texture u = 0 (default -180). The planet's
   * longitude L lies at the angle L - TextureLongitudeOrigin from +x.
   */
  vtkSetMacro(TextureLongitudeOrigin, double);
  vtkGetMacro(TextureLongitudeOrigin, double);
  ///@}

  ///@{
  /**
   * Unit vector from the planet's centre to the sun, in the planet's model
   * frame. The pointer form (for wrappers: ParaView's SunEphemeris proxy)
   * points into this object and changes with the next call.
   */
  void GetSunDirection(double direction[3]) const;
  double* GetSunDirection() VTK_SIZEHINT(3);
  ///@}

  /**
   * Unit vector to the sun in a frame fixed to the stars: +z north, +x the
   * planet's model +x at sidereal time 0. Use with ApplyToPlanet().
   */
  void GetSunDirectionInertial(double direction[3]) const;

  /**
   * Makes `light` the sun: a directional scene light shining from the sun's
   * direction onto `planet`'s centre, following the planet's current
   * orientation, position and scale (no planet: one at the origin, unturned).
   */
  void ApplyToLight(vtkLight* light, vtkProp3D* planet = nullptr) const;

  /**
   * Turns `planet` about its z axis by the sidereal time, so that a sun
   * placed at GetSunDirectionInertial() lights it as at this instant.
   */
  void ApplyToPlanet(vtkProp3D* planet) const;

  /// Julian date of a UTC calendar instant (proleptic Gregorian calendar).
  static double ToJulianDate(int year, int month, int day, int hour, int minute, double second);

protected:
  vtkSunEphemeris() = default;
  ~vtkSunEphemeris() override = default;

  double JulianDate = 2451545.0;
  double TextureLongitudeOrigin = -180.0;
  double SunDirection[3] = { 0.0, 0.0, 0.0 }; // GetSunDirection()'s result

private:
  vtkSunEphemeris(const vtkSunEphemeris&) = delete;
  void operator=(const vtkSunEphemeris&) = delete;

  /// Mean longitude q and apparent ecliptic longitude lambda, obliquity (degrees).
  void SolarLongitudes(double& q, double& lambda, double& obliquity) const;
};

#endif
