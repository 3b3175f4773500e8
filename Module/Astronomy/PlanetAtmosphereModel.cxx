#include "PlanetAtmosphereModel.h"

#include <algorithm>
#include <cmath>

namespace planetshading
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void At(const double o[3], const double d[3], double t, double p[3])
{
  for (int i = 0; i < 3; ++i)
  {
    p[i] = o[i] + t * d[i];
  }
}

/// The position along [t0, t1] of the ray's closest approach to the centre:
/// the densest point, around which the segments are packed.
double ClosestApproach(const double o[3], const double d[3], double t0, double t1)
{
  return std::min(t1, std::max(t0, -Dot(o, d)));
}

/// exp(y^2) erfc(y) for y >= 0, from Boerjesson and Sundberg's (1979)
/// approximation of the Gaussian tail (a = 0.339, b = 5.510; within 0.28 %).
double ScaledErfc(double y)
{
  return 0.79788456 / (0.93218962 * y + 0.339 * std::sqrt(2.0 * y * y + 5.51));
}

/**
 * Column of density exp(-(r - 1) / H) from radius r to infinity along a ray
 * whose cosine with the vertical is mu: H exp(-(r - 1) / H) Ch(r / H, mu),
 * with Chapman's grazing-incidence function in its asymptotic form
 * Ch(x, mu) = sqrt(pi x / 2) exp(y^2) erfc(y), y = mu sqrt(x / 2) (errors of
 * order 1/x: x is about 800 for the Earth's air). Below the horizon: twice
 * the tangent point's horizontal column less the column upwards from r.
 */
double ChapmanColumn(double r, double mu, double h)
{
  auto upwards = [h](double radius, double cosine)
  {
    const double x = radius / h;
    return h * std::exp(-(radius - 1.0) / h) * std::sqrt(Pi * x / 2.0) *
      ScaledErfc(cosine * std::sqrt(x / 2.0));
  };
  if (mu >= 0.0)
  {
    return upwards(r, mu);
  }
  const double rt = r * std::sqrt(std::max(0.0, 1.0 - mu * mu));
  // Deep below the horizon the column is huge: capped, the light is 0 anyway.
  const double tangent =
    2.0 * h * std::exp(std::min(80.0, -(rt - 1.0) / h)) * std::sqrt(Pi * rt / (2.0 * h));
  return tangent - upwards(r, -mu);
}

/// What both integrators start from: the ray's part in the air and the
/// phase functions' values for its angle with the sun.
struct RayStart
{
  double T0, T1, Tc, PhaseR, PhaseM;
};

void Extinction(const AtmosphereMedium& m, double rayleighColumn, double mieColumn, double tau[3])
{
  for (int i = 0; i < 3; ++i)
  {
    tau[i] = m.RayleighScattering[i] * rayleighColumn + m.MieExtinction * mieColumn;
  }
}
} // namespace

//------------------------------------------------------------------------------
bool SphereRoots(const double o[3], const double d[3], double r, double& near, double& far)
{
  const double b = Dot(o, d);
  const double c = Dot(o, o) - r * r;
  const double disc = b * b - c;
  if (disc < 0.0)
  {
    return false;
  }
  const double s = std::sqrt(disc);
  near = -b - s;
  far = -b + s;
  return true;
}

Warp::Warp(double t0, double t1, double tc, int n)
  : Tc(tc)
  , W0(-std::sqrt(tc - t0))
  , Dw((std::sqrt(t1 - tc) + std::sqrt(tc - t0)) / n)
{
}

double Warp::T(int i) const
{
  const double w = this->W0 + i * this->Dw;
  return this->Tc + w * std::abs(w);
}

//------------------------------------------------------------------------------
double SegmentDensity(double rhoA, double rhoB, double ha, double hb, double h)
{
  const double dh = hb - ha;
  return std::abs(dh) > 1e-3 * h ? (rhoA - rhoB) * h / dh : 0.5 * (rhoA + rhoB);
}

void OpticalDepthMarched(const AtmosphereMedium& m, const double p[3], const double w[3], double t1,
                         int steps, double tau[3])
{
  tau[0] = tau[1] = tau[2] = 0.0;
  if (t1 <= 0.0)
  {
    return;
  }
  const Warp warp(0.0, t1, std::min(t1, std::max(0.0, -Dot(p, w))), steps);
  for (int i = 0; i < steps; ++i)
  {
    const double a = warp.T(i), b = warp.T(i + 1);
    double q[3];
    At(p, w, 0.5 * (a + b), q);
    double sigma[3];
    ExtinctionOf(m, DensitiesAt(m, std::sqrt(Dot(q, q)) - 1.0), sigma);
    for (int k = 0; k < 3; ++k)
    {
      tau[k] += sigma[k] * (b - a);
    }
  }
}

//------------------------------------------------------------------------------
AtmosphereDensities DensitiesAt(const AtmosphereMedium& m, double h)
{
  AtmosphereDensities rho;
  rho.Rayleigh = std::exp(-h / m.RayleighHeight);
  rho.Mie = std::exp(-h / m.MieHeight);
  rho.Ozone = std::max(0.0, 1.0 - std::abs(h - m.OzoneCenter) / m.OzoneHalfWidth);
  return rho;
}

void ExtinctionOf(const AtmosphereMedium& m, const AtmosphereDensities& rho, double sigma[3])
{
  for (int k = 0; k < 3; ++k)
  {
    sigma[k] = m.RayleighScattering[k] * rho.Rayleigh + m.MieExtinction * rho.Mie +
      m.OzoneAbsorption[k] * rho.Ozone;
  }
}

//------------------------------------------------------------------------------
double RayleighPhase(double c)
{
  return 3.0 / (16.0 * Pi) * (1.0 + c * c);
}

double MiePhase(double c, double g)
{
  const double g2 = g * g;
  return 3.0 / (8.0 * Pi) * (1.0 - g2) * (1.0 + c * c) /
    ((2.0 + g2) * std::pow(1.0 + g2 - 2.0 * g * c, 1.5));
}

//------------------------------------------------------------------------------
bool AtmosphereInterval(const AtmosphereMedium& m, const double o[3], const double d[3],
                        double tMax, double& t0, double& t1)
{
  double near, far;
  if (!SphereRoots(o, d, m.Top, near, far) || far <= 0.0)
  {
    return false;
  }
  t0 = std::max(0.0, near);
  t1 = std::min(far, tMax);
  double groundNear, groundFar;
  if (SphereRoots(o, d, 1.0, groundNear, groundFar) && groundNear > 0.0)
  {
    t1 = std::min(t1, groundNear);
  }
  return t1 > t0;
}

//------------------------------------------------------------------------------
namespace
{
bool StartRay(const AtmosphereMedium& m, const double o[3], const double d[3], double tMax,
              const double sun[3], RayStart& r)
{
  if (!AtmosphereInterval(m, o, d, tMax, r.T0, r.T1))
  {
    return false;
  }
  r.Tc = ClosestApproach(o, d, r.T0, r.T1);
  const double c = Dot(d, sun);
  r.PhaseR = RayleighPhase(c);
  r.PhaseM = MiePhase(c, m.MieAsymmetry);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
void SunTransmittanceReference(const AtmosphereMedium& m, const double p[3], const double sun[3],
                               int steps, double t[3])
{
  double near, far;
  if (SphereRoots(p, sun, 1.0 - 1e-9, near, far) && far > 0.0)
  {
    t[0] = t[1] = t[2] = 0.0; // the planet's shadow
    return;
  }
  double top0, top1;
  if (!SphereRoots(p, sun, m.Top, top0, top1) || top1 <= 0.0)
  {
    t[0] = t[1] = t[2] = 1.0;
    return;
  }
  const double s1 = top1;
  const Warp warp(0.0, s1, ClosestApproach(p, sun, 0.0, s1), steps);
  double rayleigh = 0.0, mie = 0.0;
  for (int i = 0; i < steps; ++i)
  {
    const double a = warp.T(i), b = warp.T(i + 1);
    double q[3];
    At(p, sun, 0.5 * (a + b), q);
    const double h = std::sqrt(Dot(q, q)) - 1.0;
    rayleigh += std::exp(-h / m.RayleighHeight) * (b - a);
    mie += std::exp(-h / m.MieHeight) * (b - a);
  }
  double tau[3];
  Extinction(m, rayleigh, mie, tau);
  for (int i = 0; i < 3; ++i)
  {
    t[i] = std::exp(-tau[i]);
  }
}

//------------------------------------------------------------------------------
void SunTransmittanceChapman(const AtmosphereMedium& m, const double p[3], const double sun[3],
                             double t[3])
{
  const double r = std::sqrt(Dot(p, p));
  const double mu = Dot(p, sun) / r;
  double tau[3];
  Extinction(m, ChapmanColumn(r, mu, m.RayleighHeight), ChapmanColumn(r, mu, m.MieHeight), tau);
  for (int i = 0; i < 3; ++i)
  {
    t[i] = std::exp(-tau[i]);
  }
}

//------------------------------------------------------------------------------
AtmosphereSample Reference(const AtmosphereMedium& m, const double o[3], const double d[3],
                           double tMax, const double sun[3], int viewSteps, int sunSteps)
{
  AtmosphereSample out;
  RayStart r;
  if (!StartRay(m, o, d, tMax, sun, r))
  {
    return out;
  }
  const double pr = r.PhaseR, pm = r.PhaseM;
  const Warp warp(r.T0, r.T1, r.Tc, viewSteps);
  double* tv = out.Transmittance;
  for (int i = 0; i < viewSteps; ++i)
  {
    const double a = warp.T(i), b = warp.T(i + 1), dt = b - a;
    double p[3];
    At(o, d, 0.5 * (a + b), p);
    const double h = std::sqrt(Dot(p, p)) - 1.0;
    const double rhoR = std::exp(-h / m.RayleighHeight), rhoM = std::exp(-h / m.MieHeight);
    double ts[3], tau[3];
    SunTransmittanceReference(m, p, sun, sunSteps, ts);
    Extinction(m, rhoR * dt, rhoM * dt, tau);
    for (int k = 0; k < 3; ++k)
    {
      // Midpoint of the step, seen through half of its own extinction.
      const double scattering = m.RayleighScattering[k] * rhoR * pr + m.MieScattering * rhoM * pm;
      out.Inscattered[k] += tv[k] * std::exp(-0.5 * tau[k]) * scattering * ts[k] * dt;
      tv[k] *= std::exp(-tau[k]);
    }
  }
  for (double& s : out.Inscattered)
  {
    s *= Pi;
  }
  return out;
}

//------------------------------------------------------------------------------
AtmosphereSample LikeShader(const AtmosphereMedium& m, const double o[3], const double d[3],
                            double tMax, const double sun[3], int segments)
{
  AtmosphereSample out;
  RayStart r;
  if (!StartRay(m, o, d, tMax, sun, r))
  {
    return out;
  }
  const double pr = r.PhaseR, pm = r.PhaseM;
  const Warp warp(r.T0, r.T1, r.Tc, segments);
  // The values at a segment boundary: height, densities, sun transmittance.
  struct Boundary
  {
    double T, H, RhoR, RhoM, Sun[3];
  };
  auto boundary = [&](double t)
  {
    Boundary b;
    b.T = t;
    double p[3];
    At(o, d, t, p);
    b.H = std::sqrt(Dot(p, p)) - 1.0;
    b.RhoR = std::exp(-b.H / m.RayleighHeight);
    b.RhoM = std::exp(-b.H / m.MieHeight);
    SunTransmittanceChapman(m, p, sun, b.Sun);
    return b;
  };
  Boundary prev = boundary(warp.T(0));
  double* tv = out.Transmittance;
  for (int i = 1; i <= segments; ++i)
  {
    const Boundary next = boundary(warp.T(i));
    const double dt = next.T - prev.T;
    const double colR = dt * SegmentDensity(prev.RhoR, next.RhoR, prev.H, next.H, m.RayleighHeight);
    const double colM = dt * SegmentDensity(prev.RhoM, next.RhoM, prev.H, next.H, m.MieHeight);
    double tau[3];
    Extinction(m, colR, colM, tau);
    for (int k = 0; k < 3; ++k)
    {
      // Scattering spread evenly over the segment's optical depth.
      const double scattered = m.RayleighScattering[k] * pr * colR + m.MieScattering * pm * colM;
      const double seen = tau[k] > 1e-6 ? (1.0 - std::exp(-tau[k])) / tau[k] : 1.0;
      out.Inscattered[k] += tv[k] * scattered * seen * 0.5 * (prev.Sun[k] + next.Sun[k]);
      tv[k] *= std::exp(-tau[k]);
    }
    prev = next;
  }
  for (double& s : out.Inscattered)
  {
    s *= Pi;
  }
  return out;
}
} // namespace planetshading
