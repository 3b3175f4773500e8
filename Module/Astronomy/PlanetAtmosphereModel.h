// Single scattering in an exponential atmosphere, on the CPU in double
// precision (a private unit of the module, no OpenGL).
//
// Two integrators of one model:
// - Reference(): many steps along the view ray and, at every step, a march
//   along the ray towards the sun (hard planet shadow). The truth the shader
//   is measured against.
// - LikeShader(): the algorithm of shaders/planet_atmosphere.glsl, step for
//   step (few segments, Chapman's approximation towards the sun), so that its
//   error can be tabulated without a GPU and the GPU's pixels can be checked
//   against it.
//
// Units: lengths in planet radii (the planet is the unit sphere about the
// origin), coefficients per planet radius. Radiance is given relative to a
// white Lambert surface lit at normal incidence by the same sun (the mapper's
// display units): S = pi * integral of scattering * phase * T_view * T_sun.
#ifndef PlanetAtmosphereModel_h
#define PlanetAtmosphereModel_h

class vtkPlanetAtmosphere;

namespace planetshading
{
struct AtmosphereMedium
{
  double Top = 1.0157;                        ///< radius of the top of the atmosphere
  double RayleighScattering[3] = { 0, 0, 0 }; ///< at the ground, per planet radius
  double RayleighHeight = 0.00126;            ///< scale height
  double MieScattering = 0.0;                 ///< grey, at the ground
  double MieExtinction = 0.0;                 ///< scattering + absorption
  double MieHeight = 0.00019;
  double MieAsymmetry = 0.8; ///< Cornette-Shanks g
  /// Ozone: absorption only, at its densest at OzoneCenter (a height), its
  /// density falling linearly to 0 at OzoneHalfWidth above and below (Bruneton
  /// 2017's tent from 10 to 40 km). 0 (none) unless set.
  double OzoneAbsorption[3] = { 0, 0, 0 };
  double OzoneCenter = 25e3 / 6371e3;
  double OzoneHalfWidth = 15e3 / 6371e3;
};

/// Both roots of |o + t d| = r (unit d); false when the ray misses the sphere.
bool SphereRoots(const double o[3], const double d[3], double r, double& near, double& far);

/**
 * Segment boundaries t(w) = tc + w |w| for w uniform in [-sqrt(tc - t0),
 * sqrt(t1 - tc)], i = 0..n: spacing that grows linearly away from tc (the
 * ray's closest approach to the centre, its densest point), where the
 * density changes slowest in w, for limb and ground rays alike.
 */
struct Warp
{
  double Tc, W0, Dw;
  Warp(double t0, double t1, double tc, int n);
  double T(int i) const;
};

/// Optical depth along p + t w (unit w) for t in [0, t1], in `steps` warped
/// midpoint steps, all three constituents.
void OpticalDepthMarched(const AtmosphereMedium& m, const double p[3], const double w[3], double t1,
                         int steps, double tau[3]);

/// Mean density over a segment whose ends have heights ha, hb and densities
/// rhoA, rhoB of scale height h: the log-mean, exact for an exponential.
double SegmentDensity(double rhoA, double rhoB, double ha, double hb, double h);

/// The densities of the three constituents at height h (planet radii).
struct AtmosphereDensities
{
  double Rayleigh, Mie, Ozone;
};
AtmosphereDensities DensitiesAt(const AtmosphereMedium& m, double h);
/// Extinction (per planet radius, per channel) for those densities.
void ExtinctionOf(const AtmosphereMedium& m, const AtmosphereDensities& rho, double sigma[3]);

struct AtmosphereSample
{
  double Inscattered[3] = { 0, 0, 0 };   ///< S, display units, sun of irradiance 1
  double Transmittance[3] = { 1, 1, 1 }; ///< T along the view ray
};

/// Rayleigh phase 3/(16 pi) (1 + c^2) and Cornette-Shanks' Mie phase.
double RayleighPhase(double cosAngle);
double MiePhase(double cosAngle, double g);

/**
 * The part [t0, t1] of the ray o + t d (unit d) inside the atmosphere and in
 * front of the ground, clipped to [0, tMax]; false when the ray misses it.
 */
bool AtmosphereInterval(const AtmosphereMedium& m, const double o[3], const double d[3],
                        double tMax, double& t0, double& t1);

/// Light scattered towards o along the ray o + t d, t in [0, tMax] (the
/// ground or an object ends it; pass a huge tMax for none), sun along `sun`.
AtmosphereSample Reference(const AtmosphereMedium& m, const double o[3], const double d[3],
                           double tMax, const double sun[3], int viewSteps, int sunSteps);
AtmosphereSample LikeShader(const AtmosphereMedium& m, const double o[3], const double d[3],
                            double tMax, const double sun[3], int segments);

/// Transmittance from point p to the sun: marched (reference), or Chapman's
/// approximation (the shader's).
void SunTransmittanceReference(const AtmosphereMedium& m, const double p[3], const double sun[3],
                               int steps, double t[3]);
void SunTransmittanceChapman(const AtmosphereMedium& m, const double p[3], const double sun[3],
                             double t[3]);
/// The atmosphere's parameters in planet radii.
AtmosphereMedium MediumOf(const vtkPlanetAtmosphere* atmosphere);
} // namespace planetshading

#endif
