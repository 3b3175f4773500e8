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
  double near, far;
  if (SphereRoots(o, d, 1.0, near, far) && near > 0.0 && !t.Irradiance.empty())
  {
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
  if (transmittance)
  {
    std::copy(tv, tv + 3, transmittance);
  }
}
} // namespace planetshading
