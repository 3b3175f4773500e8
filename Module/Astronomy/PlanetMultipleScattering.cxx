#include "PlanetMultipleScattering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace planetshading
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

using Vec = std::array<double, 3>;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec At(const double o[3], const double d[3], double t)
{
  return { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2] };
}

double Height(const Vec& p)
{
  return std::sqrt(Dot(p.data(), p.data())) - 1.0;
}

/// Where the ray p + t w leaves the air (t > 0): the top, or the ground first.
double Exit(const AtmosphereMedium& m, const Vec& p, const Vec& w, bool& ground)
{
  double near, far;
  ground = SphereRoots(p.data(), w.data(), 1.0, near, far) && far > 0.0 && near > 1e-12;
  if (ground)
  {
    return near;
  }
  return SphereRoots(p.data(), w.data(), m.Top, near, far) ? std::max(0.0, far) : 0.0;
}

void OpticalDepth(const AtmosphereMedium& m, const Vec& p, const Vec& w, double t1, int steps,
                  double tau[3])
{
  OpticalDepthMarched(m, p.data(), w.data(), t1, steps, tau);
}

/// A unit vector at cosine mu from `axis`, turned by phi about it.
Vec AboutAxis(const Vec& axis, double mu, double phi)
{
  const Vec helper = std::abs(axis[0]) < 0.9 ? Vec{ 1, 0, 0 } : Vec{ 0, 1, 0 };
  Vec u = { axis[1] * helper[2] - axis[2] * helper[1], axis[2] * helper[0] - axis[0] * helper[2],
            axis[0] * helper[1] - axis[1] * helper[0] };
  const double n = std::sqrt(Dot(u.data(), u.data()));
  for (double& c : u)
  {
    c /= n;
  }
  const Vec v = { axis[1] * u[2] - axis[2] * u[1], axis[2] * u[0] - axis[0] * u[2],
                  axis[0] * u[1] - axis[1] * u[0] };
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  Vec out;
  for (int k = 0; k < 3; ++k)
  {
    out[k] = mu * axis[k] + s * (std::cos(phi) * u[k] + std::sin(phi) * v[k]);
  }
  return out;
}

/// Rayleigh's phase inverted: the cosine whose CDF is u (Cardano's root of mu^3 + 3 mu = 8u - 4).
double SampleRayleigh(double u)
{
  const double q = 8.0 * u - 4.0;
  const double s = std::sqrt(0.25 * q * q + 1.0);
  return std::cbrt(0.5 * q + s) + std::cbrt(0.5 * q - s);
}

/// Henyey-Greenstein's cosine for u (the proposal for Cornette-Shanks' phase).
double SampleHenyeyGreenstein(double u, double g)
{
  if (std::abs(g) < 1e-6)
  {
    return 2.0 * u - 1.0;
  }
  const double f = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
  return std::max(-1.0, std::min(1.0, (1.0 + g * g - f * f) / (2.0 * g)));
}

double HenyeyGreenstein(double c, double g)
{
  return (1.0 - g * g) / (4.0 * Pi * std::pow(1.0 + g * g - 2.0 * g * c, 1.5));
}

/// One channel's path tracer.
struct Tracer
{
  const AtmosphereMedium& M;
  double Albedo;
  Vec Sun;
  int Channel, SunSteps;
  std::mt19937_64& Random;
  std::uniform_real_distribution<double> Uniform{ 0.0, 1.0 };

  double U() { return this->Uniform(this->Random); }

  double SunTransmittance(const Vec& p)
  {
    double t[3];
    SunTransmittanceMarched(this->M, p.data(), this->Sun.data(), this->SunSteps, t);
    return t[this->Channel];
  }

  /// The scattering coefficients of this channel at p.
  void Scattering(const Vec& p, double& rayleigh, double& mie, double& extinction)
  {
    const AtmosphereDensities rho = DensitiesAt(this->M, Height(p));
    double sigma[3];
    ExtinctionOf(this->M, rho, sigma);
    rayleigh = this->M.RayleighScattering[this->Channel] * rho.Rayleigh;
    mie = this->M.MieScattering * rho.Mie;
    extinction = sigma[this->Channel];
  }

  /// A direction for light scattered at p into -w (the path arrives along w),
  /// drawn from the mixture of the phase functions; `weight` is the mixture
  /// over the proposal's density (1 but for Mie's proposal).
  Vec ScatterDirection(const Vec& w, double rayleigh, double mie, double& weight)
  {
    const double pr = rayleigh / (rayleigh + mie), g = this->M.MieAsymmetry;
    const double mu = this->U() < pr ? SampleRayleigh(this->U()) : SampleHenyeyGreenstein(this->U(), g);
    const Vec next = AboutAxis(w, mu, 2.0 * Pi * this->U());
    const double mixture = pr * RayleighPhase(mu) + (1.0 - pr) * MiePhase(mu, g);
    const double proposal = pr * RayleighPhase(mu) + (1.0 - pr) * HenyeyGreenstein(mu, g);
    weight = mixture / proposal;
    return next;
  }

  /// Display radiance arriving at p from direction w: light that has
  /// scattered (or reflected off the ground) at least once on the way.
  double Radiance(Vec p, Vec w)
  {
    double sigmaMax[3];
    ExtinctionOf(this->M, { 1.0, 1.0, 1.0 }, sigmaMax); // the densities' maxima: a majorant
    const double majorant = std::max(1e-300, sigmaMax[this->Channel]);
    double throughput = 1.0, radiance = 0.0;
    for (int event = 0; event < 256; ++event)
    {
      bool ground = false;
      const double exit = Exit(this->M, p, w, ground);
      // Delta tracking to the next real collision, or the exit.
      double t = 0.0, rayleigh = 0.0, mie = 0.0, extinction = 0.0;
      bool collided = false;
      while (true)
      {
        t -= std::log(1.0 - this->U()) / majorant;
        if (!(t < exit)) // also an empty medium's infinite flight
        {
          break;
        }
        this->Scattering(At(p.data(), w.data(), t), rayleigh, mie, extinction);
        if (this->U() * majorant < extinction)
        {
          collided = true;
          break;
        }
      }
      if (!collided && !ground)
      {
        break; // out into space
      }
      if (!collided)
      {
        // The Lambert ground: the sun's light, then the sky's, in a
        // cosine-weighted direction (albedo/pi x E, in display units albedo x E).
        p = At(p.data(), w.data(), exit);
        const double r = std::sqrt(Dot(p.data(), p.data()));
        const Vec n = { p[0] / r, p[1] / r, p[2] / r };
        const double mu0 = Dot(n.data(), this->Sun.data());
        if (mu0 > 0.0)
        {
          radiance += throughput * this->Albedo * mu0 * this->SunTransmittance(p);
        }
        throughput *= this->Albedo;
        w = AboutAxis(n, std::sqrt(this->U()), 2.0 * Pi * this->U());
        for (int k = 0; k < 3; ++k)
        {
          p[k] = n[k] * (1.0 + 1e-9);
        }
      }
      else
      {
        p = At(p.data(), w.data(), t);
        throughput *= (rayleigh + mie) / extinction;
        const double c = Dot(w.data(), this->Sun.data());
        const double phase =
          (rayleigh * RayleighPhase(c) + mie * MiePhase(c, this->M.MieAsymmetry)) / (rayleigh + mie);
        radiance += throughput * Pi * phase * this->SunTransmittance(p);
        double weight = 1.0;
        w = this->ScatterDirection(w, rayleigh, mie, weight);
        throughput *= weight;
      }
      if (event >= 3)
      {
        const double survive = std::min(1.0, throughput);
        if (this->U() >= survive)
        {
          break;
        }
        throughput /= survive;
      }
    }
    return radiance;
  }
};
} // namespace

//------------------------------------------------------------------------------
void SunTransmittanceMarched(const AtmosphereMedium& m, const double p[3], const double sun[3],
                             int steps, double t[3])
{
  double near, far;
  if (SphereRoots(p, sun, 1.0 - 1e-9, near, far) && far > 0.0)
  {
    t[0] = t[1] = t[2] = 0.0; // the planet's shadow
    return;
  }
  const Vec q = { p[0], p[1], p[2] }, s = { sun[0], sun[1], sun[2] };
  const double top = SphereRoots(p, sun, m.Top, near, far) ? std::max(0.0, far) : 0.0;
  double tau[3];
  OpticalDepth(m, q, s, top, steps, tau);
  for (int k = 0; k < 3; ++k)
  {
    t[k] = std::exp(-tau[k]);
  }
}

//------------------------------------------------------------------------------
MultipleScatteringSample ReferenceMultiple(const AtmosphereMedium& m, double albedo,
                                           const double o[3], const double d[3],
                                           const double sun[3],
                                           const MultipleScatteringOptions& options)
{
  MultipleScatteringSample out;
  double t0, t1;
  if (!AtmosphereInterval(m, o, d, 1e30, t0, t1))
  {
    return out;
  }
  double groundNear, groundFar;
  out.Ground = SphereRoots(o, d, 1.0, groundNear, groundFar) && groundNear > 0.0;
  const double tc = std::min(t1, std::max(t0, -Dot(o, d)));
  const Vec sunV = { sun[0], sun[1], sun[2] };
  const double cosine = Dot(d, sun);
  const double phaseR = RayleighPhase(cosine), phaseM = MiePhase(cosine, m.MieAsymmetry);

  // Single scattering, and the view ray's transmittance: many midpoint steps.
  {
    const Warp warp(t0, t1, tc, options.ViewSteps);
    double* tv = out.Transmittance;
    for (int i = 0; i < options.ViewSteps; ++i)
    {
      const double a = warp.T(i), b = warp.T(i + 1), dt = b - a;
      const Vec p = At(o, d, 0.5 * (a + b));
      const AtmosphereDensities rho = DensitiesAt(m, Height(p));
      double sigma[3], ts[3];
      ExtinctionOf(m, rho, sigma);
      SunTransmittanceMarched(m, p.data(), sun, options.SunSteps, ts);
      for (int k = 0; k < 3; ++k)
      {
        const double scattering =
          m.RayleighScattering[k] * rho.Rayleigh * phaseR + m.MieScattering * rho.Mie * phaseM;
        out.Single[k] += tv[k] * std::exp(-0.5 * sigma[k] * dt) * scattering * ts[k] * dt * Pi;
        tv[k] *= std::exp(-sigma[k] * dt);
      }
    }
  }

  // The higher orders along the view ray and the ground's light, per batch.
  const int batches = std::max(1, options.Batches);
  std::vector<std::array<double, 3>> batch(batches, std::array<double, 3>{ 0, 0, 0 });
  std::mt19937_64 random(options.Seed);
  const Warp warp(t0, t1, tc, options.MultipleSteps);
  const Vec dV = { d[0], d[1], d[2] };
  for (int k = 0; k < 3; ++k)
  {
    Tracer tracer{ m, albedo, sunV, k, options.SunSteps, random };
    for (int i = 0; i < options.MultipleSteps; ++i)
    {
      const double a = warp.T(i), b = warp.T(i + 1);
      const Vec p = At(o, d, 0.5 * (a + b));
      double toP[3];
      OpticalDepth(m, At(o, d, t0), dV, 0.5 * (a + b) - t0, 64, toP);
      double rayleigh, mie, extinction;
      tracer.Scattering(p, rayleigh, mie, extinction);
      const double weight = std::exp(-toP[k]) * (rayleigh + mie) * (b - a);
      for (int j = 0; j < options.Paths && rayleigh + mie > 0.0; ++j)
      {
        // Light arriving at p against w and scattered into -d (towards o):
        // the path from p goes along w, drawn about d.
        double proposal = 1.0;
        const Vec w = tracer.ScatterDirection(dV, rayleigh, mie, proposal);
        batch[j % batches][k] += weight * proposal * tracer.Radiance(p, w) / options.Paths * batches;
      }
    }
    if (out.Ground)
    {
      const Vec g = At(o, d, groundNear);
      const double r = std::sqrt(Dot(g.data(), g.data()));
      const Vec n = { g[0] / r, g[1] / r, g[2] / r };
      const double mu0 = Dot(n.data(), sun);
      const double direct = mu0 > 0.0 ? mu0 * tracer.SunTransmittance(g) : 0.0;
      const Vec lifted = { n[0] * (1.0 + 1e-9), n[1] * (1.0 + 1e-9), n[2] * (1.0 + 1e-9) };
      for (int j = 0; j < options.GroundPaths; ++j)
      {
        const Vec w = AboutAxis(n, std::sqrt(tracer.U()), 2.0 * Pi * tracer.U());
        batch[j % batches][k] += out.Transmittance[k] * albedo *
          (direct + tracer.Radiance(lifted, w)) / options.GroundPaths * batches;
      }
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    double mean = 0.0, spread = 0.0;
    for (const auto& b : batch)
    {
      mean += b[k] / batches;
    }
    for (const auto& b : batch)
    {
      spread += (b[k] - mean) * (b[k] - mean);
    }
    out.Radiance[k] = out.Single[k] + mean;
    out.StandardError[k] = batches > 1 ? std::sqrt(spread / (batches - 1) / batches) : 0.0;
  }
  return out;
}
} // namespace planetshading
