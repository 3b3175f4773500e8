// The atmosphere's light of all scattering orders, by brute force on the CPU
// in double precision (a private unit of the module, no OpenGL, no tables):
// the reference that precomputed multiple scattering is measured against.
//
// Single scattering is integrated along the view ray in many steps, the sun's
// transmittance marched at each (the planet's shadow hard). The higher orders
// come from a Monte Carlo path tracer at points along the view ray: paths
// leave each point in directions drawn from the phase functions and are
// followed by delta tracking through the exponential Rayleigh and Mie layers
// and the ozone layer, with the sun's light gathered at every scattering
// event and every bounce off the Lambert ground (next-event estimation), and
// Russian roulette after a few events. The ground under the view ray is lit
// by the sun and the sky (its irradiance from paths in cosine-weighted
// directions). The paths are split into batches whose spread gives the
// estimate's standard error: the reference reports its own convergence.
//
// Units as PlanetAtmosphereModel.h: planet radii, coefficients per planet
// radius, radiance in display units (pi L for a sun of irradiance 1, so a
// white Lambert ground under a zenith sun is 1 without air).
#ifndef PlanetMultipleScattering_h
#define PlanetMultipleScattering_h

#include "PlanetAtmosphereModel.h"

#include <cstdint>

namespace planetshading
{
struct MultipleScatteringOptions
{
  int ViewSteps = 512;      ///< single scattering: steps along the view ray
  int SunSteps = 96;        ///< steps of each march towards the sun
  int MultipleSteps = 48;   ///< points along the view ray where the higher orders are traced
  int Paths = 96;           ///< paths per point and channel
  int GroundPaths = 512;    ///< paths per channel for the sky's light on the ground
  int Batches = 8;          ///< the paths' batches, for the standard error
  std::uint64_t Seed = 1;
};

struct MultipleScatteringSample
{
  double Radiance[3] = { 0, 0, 0 };      ///< all orders, and the ground where the ray meets it
  double Single[3] = { 0, 0, 0 };        ///< the air's single scattering alone
  double StandardError[3] = { 0, 0, 0 }; ///< of Radiance, from the batches' spread
  double Transmittance[3] = { 1, 1, 1 }; ///< along the view ray
  bool Ground = false;                   ///< whether the ray ends on the ground
};

/**
 * The light reaching o along the unit direction d from the air (all orders)
 * and from a Lambert ground of `albedo` where the ray meets it, sun along
 * the unit vector `sun`.
 */
MultipleScatteringSample ReferenceMultiple(const AtmosphereMedium& m, double albedo,
                                           const double o[3], const double d[3],
                                           const double sun[3],
                                           const MultipleScatteringOptions& options = {});

/// The transmittance from p to the sun, marched in `steps` (ozone included; 0 in the planet's shadow).
void SunTransmittanceMarched(const AtmosphereMedium& m, const double p[3], const double sun[3],
                             int steps, double t[3]);
} // namespace planetshading

#endif
