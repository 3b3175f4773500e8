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
};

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
