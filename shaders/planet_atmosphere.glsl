//@section FSDec
// Atmosphere: the parameters, the view ray and the display, shared by its two
// models (FSDecSingle here, planet_atmosphere_tables.glsl). Lengths in planet
// radii (the planet is the unit sphere about the model origin), coefficients
// per planet radius, radiance for a sun of irradiance 1 in the mapper's
// display units.
uniform float planetAtmTop;            // radius of the top
uniform vec3 planetAtmRayleigh;        // scattering = extinction
uniform float planetAtmRayleighHeight; // scale height
uniform float planetAtmMie;            // scattering
uniform float planetAtmMieExtinction;
uniform float planetAtmMieHeight;
uniform float planetAtmMieG;           // Cornette-Shanks asymmetry
uniform int planetAtmSamples;          // view segments
uniform vec3 planetAtmSunMC;           // unit, towards the sun, model frame
uniform vec3 planetAtmSunColor;        // the sun light's colour x intensity
uniform vec3 planetAtmCameraMC;        // camera position in planet radii
uniform vec3 planetAtmViewDirectionMC; // direction of projection (parallel cameras)
uniform float planetAtmModelScale;     // 1 / the planet's radius in model units
uniform float planetAtmExposure;
uniform int planetAtmToneCurve;        // 0 clamp, 1 exponential

// Mean density over a segment with end heights ha, hb: the log-mean.
float planetAtmSegmentDensity(float rhoA, float rhoB, float ha, float hb, float h)
{
  float dh = hb - ha;
  return abs(dh) > 1e-3 * h ? (rhoA - rhoB) * h / dh : 0.5 * (rhoA + rhoB);
}

// The part [t0, t1] of the ray o + t d (unit d) inside the top, before the
// ground and tMax; false when it is empty. `ground`: the ray meets the ground.
bool planetAtmInterval(vec3 o, vec3 d, float tMax, out float t0, out float t1, out bool ground)
{
  float b = dot(o, d);
  float oo = dot(o, o);
  float disc = b * b - (oo - planetAtmTop * planetAtmTop);
  t0 = 0.0;
  t1 = 0.0;
  ground = false;
  if (disc <= 0.0)
  {
    return false;
  }
  float root = sqrt(disc);
  t0 = max(0.0, -b - root);
  t1 = min(-b + root, tMax);
  float groundDisc = b * b - (oo - 1.0);
  ground = groundDisc > 0.0 && -b - sqrt(groundDisc) > 0.0;
  if (ground)
  {
    t1 = min(t1, -b - sqrt(groundDisc));
  }
  return t1 > t0;
}

// Rayleigh's and Cornette-Shanks' phase functions for the scattering angle's cosine c.
vec2 planetAtmPhases(float c)
{
  float g2 = planetAtmMieG * planetAtmMieG;
  return vec2(0.05968310 * (1.0 + c * c), 0.11936621 * (1.0 - g2) * (1.0 + c * c) /
    ((2.0 + g2) * pow(1.0 + g2 - 2.0 * planetAtmMieG * c, 1.5)));
}

// The view ray through model point p (planet radii): origin and direction.
void planetAtmViewRay(vec3 p, out vec3 o, out vec3 d)
{
  if (cameraParallel == 1)
  {
    d = planetAtmViewDirectionMC;
    o = p - (2.0 * planetAtmTop + 2.0 * length(p)) * d;
  }
  else
  {
    o = planetAtmCameraMC;
    d = normalize(p - o);
  }
}

// Exposure and the tone curve, on linear radiance.
vec3 planetAtmDisplay(vec3 radiance)
{
  vec3 x = planetAtmExposure * radiance;
  return planetAtmToneCurve == 1 ? 1.0 - exp(-x) : x;
}
//@section FSDecSingle
// Single scattering in an exponential atmosphere (Rayleigh per channel, grey
// Mie), the algorithm of vtkPlanetAtmosphere::Shader(), mirrored step for step
// on the CPU (Module/Astronomy/PlanetAtmosphereModel.cxx) where it is measured
// against a reference integrator.
// exp(y^2) erfc(y), y >= 0 (Boerjesson and Sundberg 1979; within 0.28 %).
float planetAtmScaledErfc(float y)
{
  return 0.79788456 / (0.93218962 * y + 0.339 * sqrt(2.0 * y * y + 5.51));
}

// Column of exp(-(r - 1) / h) from radius r to infinity at cosine mu with the
// vertical, for a point whose density rho = exp(-(r - 1) / h) is known:
// Chapman's function, asymptotic form sqrt(pi x / 2) exp(y^2) erfc(y),
// x = r / h, y = mu sqrt(x / 2); below the horizon twice the tangent point's
// horizontal column less the upward column (the planet's shadow). sqrtR is
// sqrt(r); the per-species constants are a = sqrt(pi h / 2), k = sqrt(1 / (2 h)).
float planetAtmColumn(float r, float sqrtR, float mu, float h, float a, float k, float rho)
{
  float upward = a * rho * sqrtR * planetAtmScaledErfc(abs(mu) * k * sqrtR);
  if (mu >= 0.0)
  {
    return upward;
  }
  float rt = r * sqrt(max(0.0, 1.0 - mu * mu));
  return 2.0 * a * exp(min(80.0, -(rt - 1.0) / h)) * sqrt(rt) - upward;
}

// Transmittance to the sun from a point at radius r, densities rhoR and rhoM,
// the sun at cosine mu with its vertical.
vec3 planetAtmSunTransmittanceAt(float r, float mu, float rhoR, float rhoM)
{
  float hR = planetAtmRayleighHeight, hM = planetAtmMieHeight;
  float sqrtR = sqrt(r);
  return exp(-(planetAtmRayleigh * planetAtmColumn(r, sqrtR, mu, hR, sqrt(1.5707963 * hR),
    sqrt(0.5 / hR), rhoR) + planetAtmMieExtinction * planetAtmColumn(r, sqrtR, mu, hM,
    sqrt(1.5707963 * hM), sqrt(0.5 / hM), rhoM)));
}

// Transmittance from p (planet radii) to the sun.
vec3 planetAtmSunTransmittance(vec3 p)
{
  float r = length(p);
  return planetAtmSunTransmittanceAt(r, dot(p, planetAtmSunMC) / r,
    exp(-(r - 1.0) / planetAtmRayleighHeight), exp(-(r - 1.0) / planetAtmMieHeight));
}

// In-scattered light and transmittance along o + t d (unit d), t in
// [0, tMax], ended by the ground. Segments t = tc + w |w|, w uniform: short
// at the lowest point tc, where the density changes fastest.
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
  // Boundary values: position along the ray, height, densities, sun light.
  float tA = t0;
  vec3 pA = o + tA * d;
  float hA = length(pA) - 1.0;
  float rhoRA = exp(-hA / planetAtmRayleighHeight);
  float rhoMA = exp(-hA / planetAtmMieHeight);
  vec3 sunA = planetAtmSunTransmittanceAt(hA + 1.0, dot(pA, planetAtmSunMC) / (hA + 1.0), rhoRA, rhoMA);
  for (int i = 1; i <= planetAtmSamples; ++i)
  {
    float w = w0 + float(i) * dw;
    float tB = i == planetAtmSamples ? t1 : tc + w * abs(w);
    vec3 pB = o + tB * d;
    float rB = length(pB);
    float hB = rB - 1.0;
    float rhoRB = exp(-hB / planetAtmRayleighHeight);
    float rhoMB = exp(-hB / planetAtmMieHeight);
    vec3 sunB = planetAtmSunTransmittanceAt(rB, dot(pB, planetAtmSunMC) / rB, rhoRB, rhoMB);
    float dt = tB - tA;
    float colR = dt * planetAtmSegmentDensity(rhoRA, rhoRB, hA, hB, planetAtmRayleighHeight);
    float colM = dt * planetAtmSegmentDensity(rhoMA, rhoMB, hA, hB, planetAtmMieHeight);
    vec3 tau = planetAtmRayleigh * colR + planetAtmMieExtinction * colM;
    vec3 scattered = planetAtmRayleigh * (phaseR * colR) + vec3(planetAtmMie * phaseM * colM);
    // the scattering spread over the segment's optical depth
    vec3 segmentT = exp(-tau);
    vec3 seen = mix(vec3(1.0), (1.0 - segmentT) / max(tau, vec3(1e-6)), step(vec3(1e-6), tau));
    inscattered += transmittance * scattered * seen * 0.5 * (sunA + sunB);
    transmittance *= segmentT;
    tA = tB;
    hA = hB;
    rhoRA = rhoRB;
    rhoMA = rhoMB;
    sunA = sunB;
  }
  return 3.14159265 * inscattered;
}
