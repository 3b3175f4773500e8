#include "PlanetScatteringTables.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <utility>

namespace planetshading
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// A texel centre's coordinate i of n as the unit range's x, and back
/// (Bruneton's half-texel mapping: x = 0 and 1 fall on the first and last
/// texels' centres).
double UnitOfTexel(int i, int n)
{
  return static_cast<double>(i) / (n - 1);
}

double TexelCoordinate(double x, int n)
{
  return 0.5 / n + std::min(1.0, std::max(0.0, x)) * (1.0 - 1.0 / n);
}

/// Bilinear read of an RGB table (rows of `height`, `width` columns) at
/// texture coordinates (u, v), clamped to the edge.
void Bilinear(const std::vector<float>& table, int width, int height, double u, double v,
              double out[3])
{
  const double x = std::min(width - 1.0, std::max(0.0, u * width - 0.5));
  const double y = std::min(height - 1.0, std::max(0.0, v * height - 0.5));
  const int x0 = std::min(width - 2, static_cast<int>(x)), y0 = std::min(height - 2, static_cast<int>(y));
  const double fx = x - x0, fy = y - y0;
  for (int k = 0; k < 3; ++k)
  {
    auto at = [&](int i, int j) { return static_cast<double>(table[3 * (j * width + i) + k]); };
    out[k] = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
      fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
  }
}

double DistanceToTop(double top, double r, double mu)
{
  return -r * mu + std::sqrt(std::max(0.0, r * r * (mu * mu - 1.0) + top * top));
}

/// Bruneton 2017's (x_mu, x_r) of the transmittance table, and its inverse.
void TransmittanceUnits(double top, double r, double mu, double& xMu, double& xR)
{
  const double h = std::sqrt(top * top - 1.0);
  const double rho = std::sqrt(std::max(0.0, r * r - 1.0));
  const double d = DistanceToTop(top, r, mu), dMin = top - r, dMax = rho + h;
  xMu = dMax > dMin ? (d - dMin) / (dMax - dMin) : 0.0;
  xR = rho / h;
}

void TransmittanceRMu(double top, double xMu, double xR, double& r, double& mu)
{
  const double h = std::sqrt(top * top - 1.0);
  const double rho = h * xR;
  r = std::sqrt(rho * rho + 1.0);
  const double dMin = top - r, dMax = rho + h, d = dMin + xMu * (dMax - dMin);
  mu = d == 0.0 ? 1.0 : (h * h - rho * rho - d * d) / (2.0 * r * d);
  mu = std::min(1.0, std::max(-1.0, mu));
}

/// r and mu_s of a multiple-scattering or irradiance texel (linear in both).
void LinearRMuS(double top, int i, int width, int j, int height, double& r, double& muS)
{
  muS = 2.0 * UnitOfTexel(i, width) - 1.0;
  r = 1.0 + UnitOfTexel(j, height) * (top - 1.0);
  r = std::min(top - 1e-9, std::max(1.0 + 1e-9, r));
}

void Store(std::vector<float>& table, std::size_t texel, const double v[3])
{
  for (int k = 0; k < 3; ++k)
  {
    table[3 * texel + k] = static_cast<float>(v[k]);
  }
}

/// Mean radiance of the once-scattered light and the transfer f_ms at a
/// point of radius r with the sun at mu_s (Hillaire 2020, section 5.5), from
/// `directions` (a stratified sphere) of `steps` each; the result Psi.
void MultipleTexel(const AtmosphereMedium& m, const ScatteringTables& t, double albedo, double r,
                   double muS, double psi[3])
{
  const int rings = static_cast<int>(std::sqrt(static_cast<double>(t.MultipleDirections)));
  const int n = rings * rings;
  const double x[3] = { 0, 0, r };
  const double sun[3] = { std::sqrt(std::max(0.0, 1.0 - muS * muS)), 0, muS };
  const double isotropic = 1.0 / (4.0 * Pi);
  double secondOrder[3] = { 0, 0, 0 }, transfer[3] = { 0, 0, 0 };
  for (int a = 0; a < rings; ++a)
  {
    for (int b = 0; b < rings; ++b)
    {
      const double c = 1.0 - 2.0 * (a + 0.5) / rings, phi = 2.0 * Pi * (b + 0.5) / rings;
      const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
      const double w[3] = { s * std::cos(phi), s * std::sin(phi), c };
      double near, far;
      const bool ground = SphereRoots(x, w, 1.0, near, far) && near > 0.0;
      SphereRoots(x, w, t.Top, near, far);
      double groundNear = 0.0, groundFar = 0.0;
      if (ground)
      {
        SphereRoots(x, w, 1.0, groundNear, groundFar);
      }
      const double end = ground ? groundNear : far;
      const Warp warp(0.0, end, std::min(end, std::max(0.0, -Dot(x, w))), t.MultipleSteps);
      double tau[3] = { 0, 0, 0 };
      for (int i = 0; i < t.MultipleSteps; ++i)
      {
        const double t0 = warp.T(i), t1 = warp.T(i + 1), dt = t1 - t0, tm = 0.5 * (t0 + t1);
        const double q[3] = { x[0] + tm * w[0], x[1] + tm * w[1], x[2] + tm * w[2] };
        const double rq = std::sqrt(Dot(q, q));
        const AtmosphereDensities rho = DensitiesAt(m, rq - 1.0);
        double sigma[3], sunT[3];
        ExtinctionOf(m, rho, sigma);
        TableSunTransmittance(t, rq, Dot(q, sun) / rq, sunT);
        for (int k = 0; k < 3; ++k)
        {
          const double scattering = m.RayleighScattering[k] * rho.Rayleigh + m.MieScattering * rho.Mie;
          const double seen = std::exp(-(tau[k] + 0.5 * sigma[k] * dt));
          secondOrder[k] += seen * scattering * isotropic * sunT[k] * dt / n;
          transfer[k] += seen * scattering * isotropic * dt * (4.0 * Pi / n);
          tau[k] += sigma[k] * dt;
        }
      }
      if (ground)
      {
        const double g[3] = { x[0] + end * w[0], x[1] + end * w[1], x[2] + end * w[2] };
        const double rg = std::sqrt(Dot(g, g)), mu0 = Dot(g, sun) / rg;
        double sunT[3];
        TableSunTransmittance(t, rg, mu0, sunT);
        for (int k = 0; k < 3; ++k)
        {
          secondOrder[k] += std::exp(-tau[k]) * albedo / Pi * std::max(0.0, mu0) * sunT[k] / n;
        }
      }
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    psi[k] = secondOrder[k] / (1.0 - std::min(0.999, transfer[k]));
  }
}

double UnitOfTexture(double u, int n)
{
  return (u - 0.5 / n) / (1.0 - 1.0 / n);
}

double DistanceToTopOf(const ScatteringTables& t, double r, double mu)
{
  return -r * mu + std::sqrt(std::max(0.0, r * r * (mu * mu - 1.0) + t.Top * t.Top));
}

/// Bruneton 2017's 4D texture coordinates (u_nu, u_mu_s, u_mu, u_r) of (r, mu, mu_s, nu).
void VolumeUvwz(const ScatteringTables& t, double r, double mu, double muS, double nu, bool ground,
                double uvwz[4])
{
  const double h = std::sqrt(t.Top * t.Top - 1.0);
  const double rho = std::sqrt(std::max(0.0, r * r - 1.0));
  uvwz[3] = TexelCoordinate(rho / h, t.VolumeR);
  const double rmu = r * mu, disc = rmu * rmu - r * r + 1.0;
  if (ground)
  {
    const double d = -rmu - std::sqrt(std::max(0.0, disc)), dMin = r - 1.0, dMax = rho;
    uvwz[2] = 0.5 - 0.5 * TexelCoordinate(dMax == dMin ? 0.0 : (d - dMin) / (dMax - dMin), t.VolumeMu / 2);
  }
  else
  {
    const double d = -rmu + std::sqrt(std::max(0.0, disc + h * h)), dMin = t.Top - r, dMax = rho + h;
    uvwz[2] = 0.5 + 0.5 * TexelCoordinate((d - dMin) / (dMax - dMin), t.VolumeMu / 2);
  }
  const double dMin = t.Top - 1.0, dMax = h;
  const double a = (DistanceToTopOf(t, 1.0, muS) - dMin) / (dMax - dMin);
  const double big = (DistanceToTopOf(t, 1.0, t.MuSMin) - dMin) / (dMax - dMin);
  uvwz[1] = TexelCoordinate(std::max(1.0 - a / big, 0.0) / (1.0 + a), t.VolumeMuS);
  uvwz[0] = 0.5 * (nu + 1.0);
}

/// The inverse, for the texel (x, y, z) of the 3D layout.
void VolumeParameters(const ScatteringTables& t, int x, int y, int z, double& r, double& mu,
                      double& muS, double& nu, bool& ground)
{
  const double uNu = static_cast<double>(x / t.VolumeMuS) / (t.VolumeNu - 1);
  const double uMuS = (x % t.VolumeMuS + 0.5) / t.VolumeMuS;
  const double uMu = (y + 0.5) / t.VolumeMu, uR = (z + 0.5) / t.VolumeR;
  const double h = std::sqrt(t.Top * t.Top - 1.0);
  const double rho = h * UnitOfTexture(uR, t.VolumeR);
  r = std::sqrt(rho * rho + 1.0);
  if (uMu < 0.5)
  {
    const double dMin = r - 1.0, dMax = rho;
    const double d = dMin + (dMax - dMin) * UnitOfTexture(1.0 - 2.0 * uMu, t.VolumeMu / 2);
    mu = d == 0.0 ? -1.0 : std::min(1.0, std::max(-1.0, -(rho * rho + d * d) / (2.0 * r * d)));
    ground = true;
  }
  else
  {
    const double dMin = t.Top - r, dMax = rho + h;
    const double d = dMin + (dMax - dMin) * UnitOfTexture(2.0 * uMu - 1.0, t.VolumeMu / 2);
    mu = d == 0.0 ? 1.0 : std::min(1.0, std::max(-1.0, (h * h - rho * rho - d * d) / (2.0 * r * d)));
    ground = false;
  }
  const double xMuS = UnitOfTexture(uMuS, t.VolumeMuS);
  const double dMin = t.Top - 1.0, dMax = h;
  const double big = (DistanceToTopOf(t, 1.0, t.MuSMin) - dMin) / (dMax - dMin);
  const double a = (big - xMuS * big) / (1.0 + xMuS * big);
  const double d = dMin + std::min(a, big) * (dMax - dMin);
  muS = d == 0.0 ? 1.0 : std::min(1.0, std::max(-1.0, (h * h - d * d) / (2.0 * d)));
  nu = std::min(1.0, std::max(-1.0, 2.0 * uNu - 1.0));
  const double spread = std::sqrt(std::max(0.0, (1.0 - mu * mu) * (1.0 - muS * muS)));
  nu = std::min(mu * muS + spread, std::max(mu * muS - spread, nu));
}

/// Trilinear read of an RGB volume (width x height x depth) at texture coordinates.
void Trilinear(const std::vector<float>& v, int width, int height, int depth, double u, double w,
               double z, double out[3])
{
  const double fx = std::min(width - 1.0, std::max(0.0, u * width - 0.5));
  const double fy = std::min(height - 1.0, std::max(0.0, w * height - 0.5));
  const double fz = std::min(depth - 1.0, std::max(0.0, z * depth - 0.5));
  const int x0 = std::min(width - 2, static_cast<int>(fx)), y0 = std::min(height - 2, static_cast<int>(fy)),
            z0 = std::min(depth - 2, static_cast<int>(fz));
  const double ax = fx - x0, ay = fy - y0, az = fz - z0;
  for (int k = 0; k < 3; ++k)
  {
    double sum = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
      const double weight = (dx ? ax : 1 - ax) * (dy ? ay : 1 - ay) * (dz ? az : 1 - az);
      sum += weight * v[3 * ((static_cast<std::size_t>(z0 + dz) * height + y0 + dy) * width + x0 + dx) + k];
    }
    out[k] = sum;
  }
}

/// The 4D read: two trilinear reads a nu step apart, blended (Bruneton's GetScattering).
void VolumeRead(const ScatteringTables& t, const std::vector<float>& volume, const double uvwz[4],
                double out[3])
{
  const double x = uvwz[0] * (t.VolumeNu - 1), x0 = std::min(t.VolumeNu - 2.0, std::floor(x));
  const double blend = x - x0, width = t.VolumeNu * t.VolumeMuS;
  double a[3], b[3];
  Trilinear(volume, static_cast<int>(width), t.VolumeMu, t.VolumeR, (x0 + uvwz[1]) / t.VolumeNu,
            uvwz[2], uvwz[3], a);
  Trilinear(volume, static_cast<int>(width), t.VolumeMu, t.VolumeR, (x0 + 1.0 + uvwz[1]) / t.VolumeNu,
            uvwz[2], uvwz[3], b);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = (1.0 - blend) * a[k] + blend * b[k];
  }
}

/// One texel of the volume: the light scattered towards (0, 0, r) along its ray.
void VolumeTexel(const AtmosphereMedium& m, const ScatteringTables& t, double r, double mu,
                 double muS, double nu, bool ground, double rayleigh[3], double mie[3])
{
  const double sinMu = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const double x[3] = { 0, 0, r }, d[3] = { sinMu, 0, mu };
  const double sx = sinMu > 1e-9 ? (nu - mu * muS) / sinMu : 0.0;
  const double sun[3] = { sx, std::sqrt(std::max(0.0, 1.0 - sx * sx - muS * muS)), muS };
  const double end = ground ? -r * mu - std::sqrt(std::max(0.0, r * r * (mu * mu - 1.0) + 1.0))
                            : DistanceToTopOf(t, r, mu);
  const double phaseR = RayleighPhase(nu);
  double topX[3];
  TableTransmittance(t, r, ground ? -mu : mu, topX);
  std::fill(rayleigh, rayleigh + 3, 0.0);
  std::fill(mie, mie + 3, 0.0);
  const Warp warp(0.0, end, std::min(end, std::max(0.0, -r * mu)), t.VolumeSteps);
  for (int i = 0; i < t.VolumeSteps; ++i)
  {
    const double a = warp.T(i), b = warp.T(i + 1), tm = 0.5 * (a + b), dt = b - a;
    const double q[3] = { x[0] + tm * d[0], x[1] + tm * d[1], x[2] + tm * d[2] };
    const double rq = std::sqrt(Dot(q, q)), muQ = Dot(q, d) / rq, muSQ = Dot(q, sun) / rq;
    const AtmosphereDensities rho = DensitiesAt(m, rq - 1.0);
    double topQ[3], sunT[3], psi[3];
    TableTransmittance(t, rq, ground ? -muQ : muQ, topQ);
    TableSunTransmittance(t, rq, muSQ, sunT);
    TableMultiple(t, rq, muSQ, psi);
    for (int k = 0; k < 3; ++k)
    {
      const double seen = std::min(1.0, ground ? topQ[k] / std::max(1e-30, topX[k])
                                               : topX[k] / std::max(1e-30, topQ[k]));
      const double sR = m.RayleighScattering[k] * rho.Rayleigh, sM = m.MieScattering * rho.Mie;
      rayleigh[k] += seen * (sR * phaseR * sunT[k] + (sR + sM) * psi[k]) * dt;
      mie[k] += seen * sM * sunT[k] * dt;
    }
  }
}

/// Where the ray meets the ground, the Lambert ground of the tables' albedo
/// lit by the sun and the sky, seen through the view ray's transmittance tv.
void AddGround(const ScatteringTables& t, const double o[3], const double d[3],
               const double sun[3], const double tv[3], double radiance[3]);
} // namespace

//------------------------------------------------------------------------------
void TableTransmittance(const ScatteringTables& t, double r, double mu, double out[3])
{
  double xMu, xR;
  TransmittanceUnits(t.Top, r, mu, xMu, xR);
  Bilinear(t.Transmittance, t.TransmittanceMu, t.TransmittanceR,
           TexelCoordinate(xMu, t.TransmittanceMu), TexelCoordinate(xR, t.TransmittanceR), out);
}

void TableSunTransmittance(const ScatteringTables& t, double r, double muS, double out[3])
{
  const double horizon = -std::sqrt(std::max(0.0, 1.0 - 1.0 / (r * r)));
  if (muS < horizon)
  {
    out[0] = out[1] = out[2] = 0.0; // the planet's shadow
    return;
  }
  TableTransmittance(t, r, muS, out);
}

void TableMultiple(const ScatteringTables& t, double r, double muS, double out[3])
{
  Bilinear(t.Multiple, t.MultipleMuS, t.MultipleR, TexelCoordinate(0.5 * muS + 0.5, t.MultipleMuS),
           TexelCoordinate((r - 1.0) / (t.Top - 1.0), t.MultipleR), out);
}

void TableIrradiance(const ScatteringTables& t, double r, double muS, double out[3])
{
  Bilinear(t.Irradiance, t.IrradianceMuS, t.IrradianceR,
           TexelCoordinate(0.5 * muS + 0.5, t.IrradianceMuS),
           TexelCoordinate((r - 1.0) / (t.Top - 1.0), t.IrradianceR), out);
}

//------------------------------------------------------------------------------
void BuildScatteringTables(const AtmosphereMedium& m, double albedo, ScatteringTables& t)
{
  t.Top = m.Top;
  t.Albedo = albedo;
  // Transmittance: 500 steps per texel, as Bruneton's.
  t.Transmittance.assign(3 * t.TransmittanceMu * t.TransmittanceR, 0.0f);
  vtkSMPTools::For(0, t.TransmittanceR, [&](vtkIdType j0, vtkIdType j1) {
    for (vtkIdType j = j0; j < j1; ++j)
    {
      for (int i = 0; i < t.TransmittanceMu; ++i)
      {
        double r, mu;
        TransmittanceRMu(t.Top, UnitOfTexel(i, t.TransmittanceMu),
                         UnitOfTexel(static_cast<int>(j), t.TransmittanceR), r, mu);
        const double p[3] = { 0, 0, r }, w[3] = { std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0, mu };
        double tau[3], value[3];
        OpticalDepthMarched(m, p, w, DistanceToTop(t.Top, r, mu), 500, tau);
        for (int k = 0; k < 3; ++k)
        {
          value[k] = std::exp(-tau[k]);
        }
        Store(t.Transmittance, j * t.TransmittanceMu + i, value);
      }
    }
  });
  // Multiple scattering, from the transmittance.
  t.Multiple.assign(3 * t.MultipleMuS * t.MultipleR, 0.0f);
  vtkSMPTools::For(0, t.MultipleR, [&](vtkIdType j0, vtkIdType j1) {
    for (vtkIdType j = j0; j < j1; ++j)
    {
      for (int i = 0; i < t.MultipleMuS; ++i)
      {
        double r, muS, psi[3];
        LinearRMuS(t.Top, i, t.MultipleMuS, static_cast<int>(j), t.MultipleR, r, muS);
        MultipleTexel(m, t, albedo, r, muS, psi);
        Store(t.Multiple, j * t.MultipleMuS + i, psi);
      }
    }
  });
  // The sky's irradiance on a horizontal surface: E = pi x the mean radiance
  // over cosine-weighted directions (display radiance is pi L already).
  t.Irradiance.assign(3 * t.IrradianceMuS * t.IrradianceR, 0.0f);
  vtkSMPTools::For(0, t.IrradianceR, [&](vtkIdType j0, vtkIdType j1) {
    constexpr int rings = 8, turns = 16;
    for (vtkIdType j = j0; j < j1; ++j)
    {
      for (int i = 0; i < t.IrradianceMuS; ++i)
      {
        double r, muS;
        LinearRMuS(t.Top, i, t.IrradianceMuS, static_cast<int>(j), t.IrradianceR, r, muS);
        const double x[3] = { 0, 0, r };
        const double sun[3] = { std::sqrt(std::max(0.0, 1.0 - muS * muS)), 0, muS };
        double e[3] = { 0, 0, 0 };
        for (int a = 0; a < rings; ++a)
        {
          for (int b = 0; b < turns; ++b)
          {
            const double c = std::sqrt((a + 0.5) / rings), phi = 2.0 * Pi * (b + 0.5) / turns;
            const double s = std::sqrt(1.0 - c * c);
            const double w[3] = { s * std::cos(phi), s * std::sin(phi), c };
            double radiance[3];
            MarchWithTables(m, t, x, w, sun, 24, radiance);
            for (int k = 0; k < 3; ++k)
            {
              e[k] += radiance[k] / (rings * turns);
            }
          }
        }
        Store(t.Irradiance, j * t.IrradianceMuS + i, e);
      }
    }
  });
  if (!t.BuildVolume)
  {
    t.InScattering.clear();
    t.MieScattering.clear();
    return;
  }
  const int width = t.VolumeNu * t.VolumeMuS;
  const std::size_t texels = static_cast<std::size_t>(width) * t.VolumeMu * t.VolumeR;
  t.InScattering.assign(3 * texels, 0.0f);
  t.MieScattering.assign(3 * texels, 0.0f);
  vtkSMPTools::For(0, static_cast<vtkIdType>(t.VolumeR) * t.VolumeMu, [&](vtkIdType a, vtkIdType b) {
    for (vtkIdType row = a; row < b; ++row)
    {
      const int z = static_cast<int>(row / t.VolumeMu), y = static_cast<int>(row % t.VolumeMu);
      for (int x = 0; x < width; ++x)
      {
        double r, mu, muS, nu, rayleigh[3], mie[3];
        bool ground;
        VolumeParameters(t, x, y, z, r, mu, muS, nu, ground);
        VolumeTexel(m, t, r, mu, muS, nu, ground, rayleigh, mie);
        const std::size_t texel = static_cast<std::size_t>(row) * width + x;
        Store(t.InScattering, texel, rayleigh);
        Store(t.MieScattering, texel, mie);
      }
    }
  });
}

//------------------------------------------------------------------------------
void SegmentTransmittance(const ScatteringTables& t, const double a[3], const double b[3],
                          const double d[3], bool ground, double out[3])
{
  const double ra = std::sqrt(Dot(a, a)), rb = std::sqrt(Dot(b, b));
  const double muA = Dot(a, d) / ra, muB = Dot(b, d) / rb;
  double ta[3], tb[3];
  if (ground)
  {
    // Towards the ground: the same segment seen upwards, from b back to a.
    TableTransmittance(t, rb, -muB, tb);
    TableTransmittance(t, ra, -muA, ta);
    for (int k = 0; k < 3; ++k)
    {
      out[k] = std::min(1.0, tb[k] / std::max(1e-30, ta[k]));
    }
    return;
  }
  TableTransmittance(t, ra, muA, ta);
  TableTransmittance(t, rb, muB, tb);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = std::min(1.0, ta[k] / std::max(1e-30, tb[k]));
  }
}

//------------------------------------------------------------------------------
namespace
{
void AddGround(const ScatteringTables& t, const double o[3], const double d[3],
               const double sun[3], const double tv[3], double radiance[3])
{
  double near, far;
  if (!SphereRoots(o, d, 1.0, near, far) || near <= 0.0)
  {
    return;
  }
  const double g[3] = { o[0] + near * d[0], o[1] + near * d[1], o[2] + near * d[2] };
  const double rg = std::sqrt(Dot(g, g)), mu0 = Dot(g, sun) / rg;
  double sunT[3], sky[3];
  TableSunTransmittance(t, rg, mu0, sunT);
  TableIrradiance(t, rg, mu0, sky);
  for (int k = 0; k < 3; ++k)
  {
    radiance[k] += tv[k] * t.Albedo * (std::max(0.0, mu0) * sunT[k] + sky[k]);
  }
}
} // namespace

//------------------------------------------------------------------------------
void VolumeInScattering(const AtmosphereMedium& m, const ScatteringTables& t, const double o[3],
                        const double d[3], const double sun[3], double radiance[3],
                        double transmittance[3])
{
  std::fill(radiance, radiance + 3, 0.0);
  std::fill(transmittance, transmittance + 3, 1.0);
  double r = std::sqrt(Dot(o, o)), rmu = Dot(o, d);
  const double disc = rmu * rmu - r * r + t.Top * t.Top;
  if (disc < 0.0)
  {
    return; // the ray misses the air
  }
  const double toTop = -rmu - std::sqrt(disc);
  double x[3] = { o[0], o[1], o[2] };
  if (toTop > 0.0)
  {
    // From space: start where the ray enters the air.
    for (int k = 0; k < 3; ++k)
    {
      x[k] += toTop * d[k];
    }
    r = t.Top;
    rmu += toTop;
  }
  else if (r > t.Top)
  {
    return; // leaving the air
  }
  const double mu = rmu / r, muS = Dot(x, sun) / r, nu = Dot(d, sun);
  const bool ground = mu < 0.0 && r * r * (mu * mu - 1.0) + 1.0 >= 0.0;
  double uvwz[4], rayleigh[3], mie[3];
  VolumeUvwz(t, r, mu, muS, nu, ground, uvwz);
  VolumeRead(t, t.InScattering, uvwz, rayleigh);
  VolumeRead(t, t.MieScattering, uvwz, mie);
  // Bruneton's guard: Mie's peak fades out as the sun sets at the ray's start.
  const double fade = std::min(1.0, std::max(0.0, muS / 0.01));
  const double mieFade = fade * fade * (3.0 - 2.0 * fade);
  const double phaseM = MiePhase(nu, m.MieAsymmetry);
  double topX[3];
  TableTransmittance(t, r, ground ? -mu : mu, topX);
  double topG[3] = { 1, 1, 1 };
  if (ground)
  {
    const double dg = -rmu - std::sqrt(std::max(0.0, rmu * rmu - r * r + 1.0));
    const double g[3] = { x[0] + dg * d[0], x[1] + dg * d[1], x[2] + dg * d[2] };
    const double rg = std::sqrt(Dot(g, g));
    TableTransmittance(t, rg, -Dot(g, d) / rg, topG);
  }
  for (int k = 0; k < 3; ++k)
  {
    radiance[k] = Pi * (rayleigh[k] + mie[k] * phaseM * mieFade);
    transmittance[k] = ground ? std::min(1.0, topG[k] / std::max(1e-30, topX[k])) : topX[k];
  }
}

void PixelWithVolume(const AtmosphereMedium& m, const ScatteringTables& t, const double o[3],
                     const double d[3], const double sun[3], double radiance[3])
{
  double tv[3];
  VolumeInScattering(m, t, o, d, sun, radiance, tv);
  AddGround(t, o, d, sun, tv, radiance);
}

//------------------------------------------------------------------------------
std::shared_ptr<const ScatteringTables> SharedScatteringTables(const AtmosphereMedium& m,
                                                               double albedo)
{
  static std::mutex lock;
  static std::vector<std::pair<std::vector<double>, std::shared_ptr<const ScatteringTables>>> kept;
  // The parameters as a key: every field of the medium, and the albedo.
  std::vector<double> key = { m.Top, m.RayleighHeight, m.MieScattering, m.MieExtinction,
                              m.MieHeight, m.MieAsymmetry, m.OzoneCenter, m.OzoneHalfWidth, albedo };
  key.insert(key.end(), m.RayleighScattering, m.RayleighScattering + 3);
  key.insert(key.end(), m.OzoneAbsorption, m.OzoneAbsorption + 3);
  std::lock_guard<std::mutex> guard(lock);
  for (const auto& k : kept)
  {
    if (k.first == key)
    {
      return k.second;
    }
  }
  auto tables = std::make_shared<ScatteringTables>();
  BuildScatteringTables(m, albedo, *tables);
  kept.emplace_back(key, tables);
  if (kept.size() > 4)
  {
    kept.erase(kept.begin());
  }
  return tables;
}

//------------------------------------------------------------------------------
void MarchWithTables(const AtmosphereMedium& m, const ScatteringTables& t, const double o[3],
                     const double d[3], const double sun[3], int segments, double radiance[3],
                     double transmittance[3])
{
  double tv[3] = { 1, 1, 1 };
  radiance[0] = radiance[1] = radiance[2] = 0.0;
  double t0, t1;
  if (AtmosphereInterval(m, o, d, 1e30, t0, t1))
  {
    const double c = Dot(d, sun);
    const double pr = RayleighPhase(c), pm = MiePhase(c, m.MieAsymmetry);
    const Warp warp(t0, t1, std::min(t1, std::max(t0, -Dot(o, d))), segments);
    double groundNear, groundFar;
    const bool ground = SphereRoots(o, d, 1.0, groundNear, groundFar) && groundNear > 0.0;
    struct Boundary
    {
      double T, H, P[3], Sun[3], Psi[3];
      AtmosphereDensities Rho;
    };
    auto boundary = [&](double s)
    {
      Boundary b;
      b.T = s;
      double* p = b.P;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = o[k] + s * d[k];
      }
      const double r = std::sqrt(Dot(p, p)), muS = Dot(p, sun) / r;
      b.H = r - 1.0;
      b.Rho = DensitiesAt(m, b.H);
      TableSunTransmittance(t, r, muS, b.Sun);
      TableMultiple(t, r, muS, b.Psi);
      return b;
    };
    Boundary prev = boundary(warp.T(0));
    for (int i = 1; i <= segments; ++i)
    {
      const Boundary next = boundary(warp.T(i));
      const double dt = next.T - prev.T;
      const double colR =
        dt * SegmentDensity(prev.Rho.Rayleigh, next.Rho.Rayleigh, prev.H, next.H, m.RayleighHeight);
      const double colM = dt * SegmentDensity(prev.Rho.Mie, next.Rho.Mie, prev.H, next.H, m.MieHeight);
      double segment[3];
      SegmentTransmittance(t, prev.P, next.P, d, ground, segment);
      for (int k = 0; k < 3; ++k)
      {
        const double tau = -std::log(std::max(1e-30, segment[k]));
        const double seen = tau > 1e-6 ? (1.0 - std::exp(-tau)) / tau : 1.0;
        const double single = (m.RayleighScattering[k] * pr * colR + m.MieScattering * pm * colM) *
          0.5 * (prev.Sun[k] + next.Sun[k]);
        const double multiple = (m.RayleighScattering[k] * colR + m.MieScattering * colM) * 0.5 *
          (prev.Psi[k] + next.Psi[k]);
        radiance[k] += tv[k] * seen * (single + multiple) * Pi;
        tv[k] *= segment[k];
      }
      prev = next;
    }
  }
  if (!t.Irradiance.empty())
  {
    AddGround(t, o, d, sun, tv, radiance);
  }
  if (transmittance)
  {
    std::copy(tv, tv + 3, transmittance);
  }
}
} // namespace planetshading
