//@section FSDec
// Atmosphere, precomputed model (vtkPlanetAtmosphere::PRECOMPUTED): tables
// made on the CPU (PlanetScatteringTables.h, whose PixelWithVolume() is this
// code's mirror): the transmittance to the top (Bruneton 2017's
// parameterisation), the sky's irradiance on the ground, and the
// in-scattering volume of all orders (Bruneton's 4D table in a 3D texture,
// Hillaire 2020's multiple scattering in it), so a view ray's light is one
// read of the volume instead of a march. Ozone is in the tables.
uniform sampler2D planetAtmTransmittanceTable; // rows of r, columns of mu
uniform sampler2D planetAtmIrradianceTable;    // rows of r, columns of mu_s
uniform sampler3D planetAtmInScatteringVolume; // Rayleigh (with its phase) and all higher orders
uniform sampler3D planetAtmMieVolume;          // Mie's single scattering, without its phase
uniform vec4 planetAtmVolumeSize;              // texels in nu, mu_s, mu, r
uniform float planetAtmMuSMin;                 // no light below this sun

// x in [0, 1] onto n texels' centres.
float planetAtmTexel(float x, float n)
{
  return 0.5 / n + clamp(x, 0.0, 1.0) * (1.0 - 1.0 / n);
}

vec3 planetAtmTableTransmittance(float r, float mu)
{
  float h = sqrt(planetAtmTop * planetAtmTop - 1.0);
  float rho = sqrt(max(0.0, r * r - 1.0));
  float d = -r * mu + sqrt(max(0.0, r * r * (mu * mu - 1.0) + planetAtmTop * planetAtmTop));
  float dMin = planetAtmTop - r;
  float dMax = rho + h;
  float xMu = dMax > dMin ? (d - dMin) / (dMax - dMin) : 0.0;
  vec2 n = vec2(textureSize(planetAtmTransmittanceTable, 0));
  return texture(planetAtmTransmittanceTable,
    vec2(planetAtmTexel(xMu, n.x), planetAtmTexel(rho / h, n.y))).rgb;
}

// A table of r (linear from the ground to the top) and mu_s.
vec3 planetAtmTableOfSun(sampler2D table, float r, float muS)
{
  vec2 n = vec2(textureSize(table, 0));
  return texture(table, vec2(planetAtmTexel(0.5 * muS + 0.5, n.x),
    planetAtmTexel((r - 1.0) / (planetAtmTop - 1.0), n.y))).rgb;
}

// Transmittance to the sun at cosine muS from the vertical: 0 in the planet's shadow.
vec3 planetAtmTableSun(float r, float muS)
{
  return muS < -sqrt(max(0.0, 1.0 - 1.0 / (r * r))) ? vec3(0.0)
                                                    : planetAtmTableTransmittance(r, muS);
}

// Transmittance from p (planet radii) to the sun.
vec3 planetAtmSunTransmittance(vec3 p)
{
  float r = length(p);
  return planetAtmTableSun(r, dot(p, planetAtmSunMC) / r);
}

// The sky's irradiance (not the sun's) on the ground at p, for a sun of irradiance 1.
vec3 planetAtmSkyIrradiance(vec3 p)
{
  float r = length(p);
  return planetAtmTableOfSun(planetAtmIrradianceTable, r, dot(p, planetAtmSunMC) / r);
}

// Bruneton 2017's 4D coordinates (u_nu, u_mu_s, u_mu, u_r) of a point at
// radius r looking at cosine mu from its vertical, the sun at mu_s, nu.
vec4 planetAtmVolumeUvwz(float r, float mu, float muS, float nu, bool ground)
{
  float h = sqrt(planetAtmTop * planetAtmTop - 1.0);
  float rho = sqrt(max(0.0, r * r - 1.0));
  float uR = planetAtmTexel(rho / h, planetAtmVolumeSize.w);
  float rmu = r * mu;
  float disc = rmu * rmu - r * r + 1.0;
  float uMu;
  float halfMu = 0.5 * planetAtmVolumeSize.z;
  if (ground)
  {
    float d = -rmu - sqrt(max(0.0, disc));
    float dMin = r - 1.0;
    float dMax = rho;
    uMu = 0.5 - 0.5 * planetAtmTexel(dMax == dMin ? 0.0 : (d - dMin) / (dMax - dMin), halfMu);
  }
  else
  {
    float d = -rmu + sqrt(max(0.0, disc + h * h));
    float dMin = planetAtmTop - r;
    float dMax = rho + h;
    uMu = 0.5 + 0.5 * planetAtmTexel((d - dMin) / (dMax - dMin), halfMu);
  }
  float dMin = planetAtmTop - 1.0;
  float dMax = h;
  float top2 = planetAtmTop * planetAtmTop;
  float a = (-muS + sqrt(max(0.0, muS * muS - 1.0 + top2)) - dMin) / (dMax - dMin);
  float big = (-planetAtmMuSMin + sqrt(max(0.0, planetAtmMuSMin * planetAtmMuSMin - 1.0 + top2)) -
    dMin) / (dMax - dMin);
  float uMuS = planetAtmTexel(max(1.0 - a / big, 0.0) / (1.0 + a), planetAtmVolumeSize.y);
  return vec4(0.5 * (nu + 1.0), uMuS, uMu, uR);
}

// The 4D read: two trilinear reads a nu step apart, blended.
vec3 planetAtmVolumeRead(sampler3D volume, vec4 uvwz)
{
  float x = uvwz.x * (planetAtmVolumeSize.x - 1.0);
  float x0 = min(planetAtmVolumeSize.x - 2.0, floor(x));
  float blend = x - x0;
  vec3 a = texture(volume, vec3((x0 + uvwz.y) / planetAtmVolumeSize.x, uvwz.z, uvwz.w)).rgb;
  vec3 b = texture(volume, vec3((x0 + 1.0 + uvwz.y) / planetAtmVolumeSize.x, uvwz.z, uvwz.w)).rgb;
  return mix(a, b, blend);
}

// In-scattered light of all orders and transmittance along o + t d (unit d)
// to the ground or the top of the air (tMax is not used: every caller's ray
// ends there), from one read of the volume.
vec3 planetAtmScatter(vec3 o, vec3 d, float tMax, out vec3 transmittance)
{
  transmittance = vec3(1.0);
  float r = length(o);
  float rmu = dot(o, d);
  float disc = rmu * rmu - r * r + planetAtmTop * planetAtmTop;
  if (disc < 0.0)
  {
    return vec3(0.0); // the ray misses the air
  }
  float toTop = -rmu - sqrt(disc);
  vec3 x = o;
  if (toTop > 0.0)
  {
    // From space: start where the ray enters the air.
    x = o + toTop * d;
    r = planetAtmTop;
    rmu += toTop;
  }
  else if (r > planetAtmTop)
  {
    return vec3(0.0); // leaving the air
  }
  float mu = rmu / r;
  float muS = dot(x, planetAtmSunMC) / r;
  float nu = dot(d, planetAtmSunMC);
  bool ground = mu < 0.0 && r * r * (mu * mu - 1.0) + 1.0 >= 0.0;
  vec4 uvwz = planetAtmVolumeUvwz(r, mu, muS, nu, ground);
  vec3 rayleigh = planetAtmVolumeRead(planetAtmInScatteringVolume, uvwz);
  vec3 mie = planetAtmVolumeRead(planetAtmMieVolume, uvwz);
  // Bruneton's guard: Mie's peak fades out as the sun sets at the ray's start.
  mie *= smoothstep(0.0, 0.01, muS);
  vec3 topX = planetAtmTableTransmittance(r, ground ? -mu : mu);
  if (ground)
  {
    vec3 g = x + (-rmu - sqrt(max(0.0, rmu * rmu - r * r + 1.0))) * d;
    float rg = length(g);
    transmittance = min(planetAtmTableTransmittance(rg, -dot(g, d) / rg) / max(topX, vec3(1e-30)),
                        vec3(1.0));
  }
  else
  {
    transmittance = topX;
  }
  return 3.14159265 * (rayleigh + mie * planetAtmPhases(nu).y);
}
//@section FSSkyLight
  // The sky's light on the ground (the precomputed model), besides the sun's.
  planetDiffuseLight += planetAtmSkyIrradiance(normalize(planetPositionMC)) * planetAtmSunColor;
//@section FSSkyLightClouds
  planetCloudLight += planetAtmSkyIrradiance(normalize(planetPositionMC)) * planetAtmSunColor;
