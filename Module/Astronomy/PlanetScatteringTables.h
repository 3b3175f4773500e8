// Precomputed tables of the atmosphere's light (a private unit of the module,
// no OpenGL), built on the CPU in double precision with vtkSMPTools and
// stored as floats for upload:
// - Transmittance T(r, mu) to the top of the air (Bruneton 2017's
//   parameterisation of r and mu, so that rays to the horizon get the most
//   texels);
// - Multiple scattering Psi(r, mu_s): the mean radiance of the light that has
//   scattered at least once, all orders, arriving at a point (Hillaire 2020's
//   isotropic approximation: the second order from a sphere of directions,
//   the higher ones as the geometric series 1 / (1 - f_ms)), the Lambert
//   ground's reflection included;
// - Irradiance E(r, mu_s) of a horizontal surface from the sky (not the sun),
//   from the sky's radiance marched with the two tables above;
// - the in-scattering volume (Bruneton's 4D table of all orders, below).
// PixelWithVolume() is the shader's mirror (shaders/planet_atmosphere_tables.glsl):
// a pixel's light from one read of the volume. MarchWithTables() marches a
// view ray through the 2D tables instead (single scattering with the table's
// sun transmittance, plus sigma_s Psi, plus the ground lit by the sun and the
// sky): it makes the irradiance table, and AtmosphereBenchmark measures it as
// the alternative to the volume.
//
// Units as PlanetAtmosphereModel.h (planet radii; display radiance pi L for
// a sun of irradiance 1).
#ifndef PlanetScatteringTables_h
#define PlanetScatteringTables_h

#include "PlanetAtmosphereModel.h"

#include <memory>
#include <vector>

namespace planetshading
{
struct ScatteringTables
{
  int TransmittanceMu = 256, TransmittanceR = 64;
  int MultipleMuS = 32, MultipleR = 32;
  int IrradianceMuS = 64, IrradianceR = 16;
  int MultipleDirections = 64; ///< sphere directions per multiple-scattering texel
  int MultipleSteps = 20;      ///< steps along each of them
  /// RGB texels, rows of r (from the ground up), columns of mu or mu_s.
  std::vector<float> Transmittance, Multiple, Irradiance;
  /**
   * The in-scattering volume (Bruneton 2008/2017): for a point (r, mu) and a
   * sun (mu_s, nu), the light scattered towards the point along its ray to
   * the air's boundary (the top, or the ground). Rayleigh's single scattering
   * with its phase and all higher orders (sigma_s Psi) in InScattering, Mie's
   * single scattering without its phase in MieScattering (its forward peak
   * is too sharp for VolumeNu samples), both RGB, as a 3D texture of
   * VolumeNu x VolumeMuS columns, VolumeMu rows and VolumeR slices; empty
   * unless BuildVolume. A pixel whose ray ends on the ground or the top
   * (every pixel of the planet and of its sky) then needs one read of each
   * instead of a march. The sizes are a quarter of Bruneton's defaults in r
   * and mu_s and half in mu, so that all the tables build in under a second;
   * AtmosphereBenchmark prints their error against the reference of all
   * orders and the build time.
   */
  bool BuildVolume = true;
  int VolumeR = 16, VolumeMu = 64, VolumeMuS = 16, VolumeNu = 8;
  int VolumeSteps = 16;   ///< steps along each texel's ray
  double MuSMin = -0.5;   ///< no light below this sun (120 degrees from the zenith, as Bruneton's)
  std::vector<float> InScattering, MieScattering;
  double Top = 1.0; ///< the air's top radius they were made for
  double Albedo = 0.0;
};

/// Builds the three tables for medium `m` and a ground of `albedo`.
void BuildScatteringTables(const AtmosphereMedium& m, double albedo, ScatteringTables& tables);

/**
 * The tables for medium `m` and `albedo`, built once and shared by every
 * caller asking for the same parameters (the few most recent sets are kept;
 * thread-safe).
 */
std::shared_ptr<const ScatteringTables> SharedScatteringTables(const AtmosphereMedium& m,
                                                               double albedo);

/// Bilinear reads of the tables, as a shader's texture reads.
void TableTransmittance(const ScatteringTables& t, double r, double mu, double out[3]);
void TableMultiple(const ScatteringTables& t, double r, double muS, double out[3]);
void TableIrradiance(const ScatteringTables& t, double r, double muS, double out[3]);

/// The transmittance from p (radius r) to the sun at cosine muS from the
/// vertical: the table's, 0 where the planet is in the way.
void TableSunTransmittance(const ScatteringTables& t, double r, double muS, double out[3]);

/**
 * The light scattered towards o along d by the air between o and the point
 * at distance tEnd (the ground or the top: tEnd < 0), from the volume's two
 * reads (S(x) - T S(p)); display radiance, without the ground's own light.
 */
void VolumeInScattering(const AtmosphereMedium& m, const ScatteringTables& t, const double o[3],
                        const double d[3], const double sun[3], double radiance[3],
                        double transmittance[3]);

/// What pixel (o, d) shows with the volume (the ground as MarchWithTables'): the shader's mirror.
void PixelWithVolume(const AtmosphereMedium& m, const ScatteringTables& t, const double o[3],
                     const double d[3], const double sun[3], double radiance[3]);


/**
 * The transmittance between points a and b of a ray along d, from the table
 * (Bruneton's ratio T(a)/T(b) to the top; for a ray that meets the ground,
 * the ratio of the reversed rays'): the ozone layer and all, exactly as the
 * table has it, with no segment rule.
 */
void SegmentTransmittance(const ScatteringTables& t, const double a[3], const double b[3],
                          const double d[3], bool ground, double out[3]);

/**
 * What pixel (o, d) shows with the tables, `segments` segments along the
 * view ray (as LikeShader's): the air's light of all orders and, where the
 * ray meets the ground, the ground of the tables' albedo lit by the sun and
 * the sky, seen through the air. `radiance` in display units.
 */
void MarchWithTables(const AtmosphereMedium& m, const ScatteringTables& t, const double o[3],
                     const double d[3], const double sun[3], int segments, double radiance[3],
                     double transmittance[3] = nullptr);
} // namespace planetshading

#endif
