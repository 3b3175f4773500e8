#include "vtkSunEphemeris.h"

#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkProp3D.h"

#include <cmath>
#include <cstdio>
#include <cstring>

vtkStandardNewMacro(vtkSunEphemeris);

namespace
{
constexpr double kJ2000 = 2451545.0;
constexpr double kUnixEpochJulianDate = 2440587.5;
constexpr double kDegree = M_PI / 180.0;

double Wrap360(double degrees)
{
  const double w = std::fmod(degrees, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

/// Wraps to (-180, 180].
double Wrap180(double degrees)
{
  const double w = Wrap360(degrees);
  return w > 180.0 ? w - 360.0 : w;
}

/// Days from 1970-01-01 to a proleptic Gregorian date (H. Hinnant's algorithm).
long long DaysFromCivil(long long y, int m, int d)
{
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long yoe = y - era * 400;
  const long long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

/// The date of a day count from 1970-01-01 (the inverse of DaysFromCivil).
void CivilFromDays(long long z, long long& y, int& m, int& d)
{
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = yoe + era * 400 + (m <= 2);
}

int DaysInMonth(int year, int month)
{
  static const int days[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : days[month - 1];
}

/// Unit vector at longitude `angle` about +z and latitude `lat` (degrees).
void Direction(double angle, double lat, double out[3])
{
  out[0] = std::cos(lat * kDegree) * std::cos(angle * kDegree);
  out[1] = std::cos(lat * kDegree) * std::sin(angle * kDegree);
  out[2] = std::sin(lat * kDegree);
}
} // namespace

//------------------------------------------------------------------------------
double vtkSunEphemeris::ToJulianDate(int year, int month, int day, int hour, int minute,
                                     double second)
{
  return kUnixEpochJulianDate + static_cast<double>(DaysFromCivil(year, month, day)) +
    (hour * 3600.0 + minute * 60.0 + second) / 86400.0;
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::SetUTC(int year, int month, int day, int hour, int minute, double second)
{
  this->SetJulianDate(ToJulianDate(year, month, day, hour, minute, second));
}

//------------------------------------------------------------------------------
bool vtkSunEphemeris::SetUTC(const std::string& text)
{
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, used = 0;
  double second = 0.0;
  const bool parsed = std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%n", &year, &month, &day,
                                  &hour, &minute, &second, &used) == 6;
  const std::string zone = parsed ? text.substr(used) : std::string();
  std::string problem;
  if (!parsed)
  {
    problem = "not of the form YYYY-MM-DDTHH:MM:SSZ";
  }
  else if (zone != "Z" && zone != "+00:00")
  {
    problem = "the time must be UTC, ending in \"Z\" or \"+00:00\" (found \"" + zone + "\")";
  }
  else if (month < 1 || month > 12 || day < 1 || day > DaysInMonth(year, month))
  {
    problem = "no such date";
  }
  else if (hour > 23 || minute > 59 || second < 0.0 || second >= 61.0)
  {
    problem = "no such time of day";
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot read the UTC instant \"" << text << "\": " << problem << ".");
    return false;
  }
  this->SetUTC(year, month, day, hour, minute, second);
  return true;
}

//------------------------------------------------------------------------------
std::string vtkSunEphemeris::GetUTCString() const
{
  const double days = this->JulianDate - kUnixEpochJulianDate;
  long long seconds = std::llround(days * 86400.0);
  long long day = seconds / 86400;
  seconds -= day * 86400;
  if (seconds < 0)
  {
    seconds += 86400;
    --day;
  }
  long long year;
  int month, dayOfMonth;
  CivilFromDays(day, year, month, dayOfMonth);
  char text[64];
  std::snprintf(text, sizeof(text), "%04lld-%02d-%02dT%02lld:%02lld:%02lldZ", year, month,
                dayOfMonth, seconds / 3600, (seconds / 60) % 60, seconds % 60);
  return text;
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::AddHours(double hours)
{
  this->SetJulianDate(this->JulianDate + hours / 24.0);
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::SolarLongitudes(double& q, double& lambda, double& obliquity) const
{
  const double d = this->JulianDate - kJ2000;
  const double g = Wrap360(357.529 + 0.98560028 * d) * kDegree;
  q = Wrap360(280.459 + 0.98564736 * d);
  lambda = Wrap360(q + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g));
  obliquity = 23.439 - 0.00000036 * d;
}

//------------------------------------------------------------------------------
double vtkSunEphemeris::GetRightAscension() const
{
  double q, lambda, epsilon;
  this->SolarLongitudes(q, lambda, epsilon);
  return Wrap360(std::atan2(std::cos(epsilon * kDegree) * std::sin(lambda * kDegree),
                            std::cos(lambda * kDegree)) /
                 kDegree);
}

//------------------------------------------------------------------------------
double vtkSunEphemeris::GetDeclination() const
{
  double q, lambda, epsilon;
  this->SolarLongitudes(q, lambda, epsilon);
  return std::asin(std::sin(epsilon * kDegree) * std::sin(lambda * kDegree)) / kDegree;
}

//------------------------------------------------------------------------------
double vtkSunEphemeris::GetEquationOfTime() const
{
  double q, lambda, epsilon;
  this->SolarLongitudes(q, lambda, epsilon);
  // Mean minus apparent right ascension, 4 minutes of time per degree.
  return 4.0 * Wrap180(q - this->GetRightAscension());
}

//------------------------------------------------------------------------------
double vtkSunEphemeris::GetGreenwichMeanSiderealTime() const
{
  const double midnight = std::floor(this->JulianDate - 0.5) + 0.5; // 0h UT of the day
  const double t = (midnight - kJ2000) / 36525.0;
  const double atMidnight =
    24110.54841 + 8640184.812866 * t + 0.093104 * t * t - 6.2e-6 * t * t * t; // seconds
  const double sinceMidnight = (this->JulianDate - midnight) * 86400.0;
  const double siderealRate = 7.2921158553e-5; // rad/s
  return Wrap360(atMidnight * (360.0 / 86400.0) + siderealRate * sinceMidnight / kDegree);
}

//------------------------------------------------------------------------------
double vtkSunEphemeris::GetSubsolarLatitude() const
{
  return this->GetDeclination();
}

//------------------------------------------------------------------------------
double vtkSunEphemeris::GetSubsolarLongitude() const
{
  return Wrap180(this->GetRightAscension() - this->GetGreenwichMeanSiderealTime());
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::GetSunDirection(double direction[3]) const
{
  Direction(this->GetSubsolarLongitude() - this->TextureLongitudeOrigin,
            this->GetSubsolarLatitude(), direction);
}

//------------------------------------------------------------------------------
double* vtkSunEphemeris::GetSunDirection()
{
  this->GetSunDirection(this->SunDirection);
  return this->SunDirection;
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::GetSunDirectionInertial(double direction[3]) const
{
  Direction(this->GetRightAscension() - this->TextureLongitudeOrigin, this->GetDeclination(),
            direction);
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::ApplyToPlanet(vtkProp3D* planet) const
{
  if (planet)
  {
    planet->SetOrientation(0.0, 0.0, this->GetGreenwichMeanSiderealTime());
  }
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::ApplyToLight(vtkLight* light, vtkProp3D* planet) const
{
  if (!light)
  {
    return;
  }
  double model[3];
  this->GetSunDirection(model);
  double centre[3] = { 0.0, 0.0, 0.0 };
  double world[3] = { model[0], model[1], model[2] };
  if (planet)
  {
    vtkMatrix4x4* m = planet->GetMatrix();
    const double origin[4] = { 0.0, 0.0, 0.0, 1.0 };
    const double tip[4] = { model[0], model[1], model[2], 1.0 };
    double c[4], t[4];
    m->MultiplyPoint(origin, c);
    m->MultiplyPoint(tip, t);
    double length = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      centre[i] = c[i];
      world[i] = t[i] - c[i];
      length += world[i] * world[i];
    }
    length = std::sqrt(length);
    for (double& w : world)
    {
      w /= length > 0.0 ? length : 1.0;
    }
  }
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetFocalPoint(centre);
  light->SetPosition(centre[0] + world[0], centre[1] + world[1], centre[2] + world[2]);
}

//------------------------------------------------------------------------------
void vtkSunEphemeris::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UTC: " << this->GetUTCString() << " (JD " << this->JulianDate << ")\n";
  os << indent << "RightAscension: " << this->GetRightAscension() << "\n";
  os << indent << "Declination: " << this->GetDeclination() << "\n";
  os << indent << "EquationOfTime: " << this->GetEquationOfTime() << " min\n";
  os << indent << "GreenwichMeanSiderealTime: " << this->GetGreenwichMeanSiderealTime() << "\n";
  os << indent << "Subsolar point: " << this->GetSubsolarLatitude() << ", "
     << this->GetSubsolarLongitude() << "\n";
  os << indent << "TextureLongitudeOrigin: " << this->TextureLongitudeOrigin << "\n";
}
