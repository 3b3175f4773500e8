//@section FSDec
// Atmosphere, precomputed model (vtkPlanetAtmosphere::PRECOMPUTED): the march
// along the view ray reads tables made on the CPU (PlanetScatteringTables.h,
// whose MarchWithTables() is this code's mirror): the transmittance to the
// top (Bruneton 2017's parameterisation), Hillaire 2020's multiple scattering
// of all orders, the sky's irradiance on the ground. The ozone layer is in
// the tables; a segment's transmittance is the ratio of the table's values at
// its ends.
uniform sampler2D planetAtmTransmittanceTable; // rows of r, columns of mu
uniform sampler2D planetAtmMultipleTable;      // rows of r, columns of mu_s
uniform sampler2D planetAtmIrradianceTable;    // rows of r, columns of mu_s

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

// The transmittance from p along d to the top of the air, or, on a ray that
// meets the ground, from the top down the reversed ray to p: a segment's
// transmittance is the ratio of its ends' values (the table holds rays to
// the top only).
vec3 planetAtmToTop(vec3 p, vec3 d, bool ground)
{
  float r = length(p);
  return planetAtmTableTransmittance(r, (ground ? -1.0 : 1.0) * dot(p, d) / r);
}

// In-scattered light of all orders and transmittance along o + t d (unit
// d), t in [0, tMax], ended by the ground; segments as the single model's.
vec3 planetAtmScatter(vec3 o, vec3 d, float tMax, out vec3 transmittance)
{
  transmittance = vec3(1.0);
  float t0, t1;
  bool ground;
  if (!planetAtmInterval(o, d, tMax, t0, t1, ground))
  {
    return vec3(0.0);
  }
  float tc = clamp(-dot(o, d), t0, t1);
  float w0 = -sqrt(tc - t0);
  float dw = (sqrt(t1 - tc) - w0) / float(planetAtmSamples);
  vec2 phases = planetAtmPhases(dot(d, planetAtmSunMC));
  float phaseR = phases.x;
  float phaseM = phases.y;
  vec3 inscattered = vec3(0.0);
  // Boundary values: position, height, densities, sun light, multiple scattering.
  float tA = t0;
  vec3 pA = o + tA * d;
  float rA = length(pA);
  float hA = rA - 1.0;
  float rhoRA = exp(-hA / planetAtmRayleighHeight);
  float rhoMA = exp(-hA / planetAtmMieHeight);
  float muSA = dot(pA, planetAtmSunMC) / rA;
  vec3 sunA = planetAtmTableSun(rA, muSA);
  vec3 psiA = planetAtmTableOfSun(planetAtmMultipleTable, rA, muSA);
  vec3 topA = planetAtmToTop(pA, d, ground);
  for (int i = 1; i <= planetAtmSamples; ++i)
  {
    float w = w0 + float(i) * dw;
    float tB = i == planetAtmSamples ? t1 : tc + w * abs(w);
    vec3 pB = o + tB * d;
    float rB = length(pB);
    float hB = rB - 1.0;
    float rhoRB = exp(-hB / planetAtmRayleighHeight);
    float rhoMB = exp(-hB / planetAtmMieHeight);
    float muSB = dot(pB, planetAtmSunMC) / rB;
    vec3 sunB = planetAtmTableSun(rB, muSB);
    vec3 psiB = planetAtmTableOfSun(planetAtmMultipleTable, rB, muSB);
    vec3 topB = planetAtmToTop(pB, d, ground);
    float dt = tB - tA;
    float colR = dt * planetAtmSegmentDensity(rhoRA, rhoRB, hA, hB, planetAtmRayleighHeight);
    float colM = dt * planetAtmSegmentDensity(rhoMA, rhoMB, hA, hB, planetAtmMieHeight);
    vec3 segmentT = min(ground ? topB / max(topA, vec3(1e-30)) : topA / max(topB, vec3(1e-30)),
                        vec3(1.0));
    vec3 tau = -log(max(segmentT, vec3(1e-30)));
    vec3 single = (planetAtmRayleigh * (phaseR * colR) + vec3(planetAtmMie * phaseM * colM)) *
      0.5 * (sunA + sunB);
    vec3 multiple = (planetAtmRayleigh * colR + vec3(planetAtmMie * colM)) * 0.5 * (psiA + psiB);
    vec3 seen = mix(vec3(1.0), (1.0 - segmentT) / max(tau, vec3(1e-6)), step(vec3(1e-6), tau));
    inscattered += transmittance * seen * (single + multiple);
    transmittance *= segmentT;
    tA = tB;
    topA = topB;
    hA = hB;
    rhoRA = rhoRB;
    rhoMA = rhoMB;
    sunA = sunB;
    psiA = psiB;
  }
  return 3.14159265 * inscattered;
}
//@section FSSkyLight
  // The sky's light on the ground (the precomputed model), besides the sun's.
  planetDiffuseLight += planetAtmSkyIrradiance(normalize(planetPositionMC)) * planetAtmSunColor;
//@section FSSkyLightClouds
  planetCloudLight += planetAtmSkyIrradiance(normalize(planetPositionMC)) * planetAtmSunColor;
