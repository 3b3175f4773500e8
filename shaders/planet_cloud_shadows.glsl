//@section VSDec
// Cloud shadows: the surface under a cloud is darkened by the density found
// where the ray from the surface point towards the sun crosses the cloud
// shell at height h (relative to the radius): exact ray-shell intersection,
// s = -cos(theta) + sqrt(cos^2(theta) + 2 h + h^2) on the unit sphere, which
// stays finite at the terminator (the flat h tan(theta) does not).
// The offset from the surface point's texture coordinates to the shadow
// caster's is computed per vertex and interpolated: it varies slowly over the
// surface (at most sqrt(2 h), 0.047 radians on the Earth, at the terminator),
// and its atan and asin per fragment cost as much as the texture read itself
// on a software rasteriser (docs/surface-realism.md). Within about sqrt(2 h)
// of a pole the interpolated longitude offset is not exact.
uniform mat3 planetViewToModel;        // view directions to model directions
uniform float planetCloudShadowHeight; // cloud height / planet radius

// The texture-coordinate offset (u east, v north: any origin of u works)
// from the unit surface point p to where the ray towards the unit light
// direction l meets the cloud shell: the longitude and latitude differences,
// with sin(dLat) = sin(lat_q) cos(lat_p) - cos(lat_q) sin(lat_p).
vec2 planetCloudShadowOffset(vec3 p, vec3 l)
{
  float c = dot(p, l);
  float h = planetCloudShadowHeight;
  vec3 q = normalize(p + (-c + sqrt(c * c + 2.0 * h + h * h)) * l);
  float dLon = atan(p.x * q.y - p.y * q.x, p.x * q.x + p.y * q.y);
  float dLat = asin(clamp(q.z * sqrt(max(1.0 - p.z * p.z, 0.0)) -
    p.z * sqrt(max(1.0 - q.z * q.z, 0.0)), -1.0, 1.0));
  return vec2(dLon * 0.15915494, dLat * 0.31830989);
}
//@section VSPerLightDec
out vec2 planetShadowOffset@N@;
//@section VSPerLight
  planetShadowOffset@N@ = planetCloudShadowOffset(normalize(planetVertexModel()),
    normalize(planetViewToModel * planetLightVC@N@));
//@section FSDec
// Cloud shadows (planet_cloud_shadows.glsl's VSDec says how). Declared before
// VTK's samplers and texture coordinates: those are passed in.
uniform float planetCloudShadowStrength;
//@section FSPerLightDec
in vec2 planetShadowOffset@N@;
//@section FSDensityMap
// the density as a one-channel texture of its own (PlanetDensityMap.h)
float planetShadowDensity(sampler2D map, vec2 uv) { return texture(map, uv).r; }
//@section FSDensityMask
float planetShadowDensity(sampler2D mask, vec2 uv) { return texture(mask, uv).r; }
//@section FSDensityAlpha
float planetShadowDensity(sampler2D clouds, vec2 uv) { return texture(clouds, uv).a; }
//@section FSDensityLuminance
// luminance of the stored (sRGB) values, as the cloud layer's own density
float planetShadowDensity(sampler2D clouds, vec2 uv)
{
  return dot(planetLinearToSRGB(texture(clouds, uv).rgb), vec3(0.2126, 0.7152, 0.0722));
}
//@section FSDensityLuminanceUndecoded
// a cloud texture that is not 8-bit holds its stored values as they are
float planetShadowDensity(sampler2D clouds, vec2 uv)
{
  return dot(texture(clouds, uv).rgb, vec3(0.2126, 0.7152, 0.0722));
}
//@section FSPerLightShadowFromMask
  // Cloud shadow on light @N@, for the surface only (restored for the clouds).
  vec3 planetUnshadowed@N@ = planetLightColor@N@;
  planetLightColor@N@ *= 1.0 - planetCloudShadowStrength * clamp(planetShadowDensity(
    planetCloudMask, planetTexCoord + planetShadowOffset@N@), 0.0, 1.0);
//@section FSPerLightShadowFromMap
  // Cloud shadow on light @N@, for the surface only (restored for the clouds).
  vec3 planetUnshadowed@N@ = planetLightColor@N@;
  planetLightColor@N@ *= 1.0 - planetCloudShadowStrength * clamp(planetShadowDensity(
    planetShadowMap, planetTexCoord + planetShadowOffset@N@), 0.0, 1.0);
//@section FSPerLightShadowFromClouds
  // Cloud shadow on light @N@, for the surface only (restored for the clouds).
  vec3 planetUnshadowed@N@ = planetLightColor@N@;
  planetLightColor@N@ *= 1.0 - planetCloudShadowStrength * clamp(planetShadowDensity(
    planetClouds, planetTexCoord + planetShadowOffset@N@), 0.0, 1.0);
//@section FSPerLightShadowFromNight
  // Cloud shadow on light @N@ from the night texture's alpha (the mapper packs
  // the density there), in the city lights' own read: where light @N@ is above
  // the geometric horizon the surface needs the shadow and no city lights
  // (they are off on the lit side); elsewhere the city lights and no shadow
  // (light @N@ adds nothing there, without a normal map). So one read serves
  // both: at the shadow caster on the lit side, at the point itself beyond.
  // (The jump between the two makes the read's mip level coarser where a
  // 2x2 pixel block straddles the terminator, whose pixels get almost no
  // light: docs/surface-realism.md.)
  vec4 planetNightTexel = texture(planetNight, planetTexCoord +
    (dot(planetNg, planetLightVC@N@) > 0.0 ? planetShadowOffset@N@ : vec2(0.0)));
  vec3 planetUnshadowed@N@ = planetLightColor@N@;
  planetLightColor@N@ *= 1.0 - planetCloudShadowStrength * planetNightTexel.a;
//@section FSPerLightShadowFromNightAlpha
  // Cloud shadow on light @N@, from the night texture's alpha.
  vec3 planetUnshadowed@N@ = planetLightColor@N@;
  planetLightColor@N@ *= 1.0 - planetCloudShadowStrength *
    texture(planetNight, planetTexCoord + planetShadowOffset@N@).a;
//@section FSPerLightRestore
  planetLightColor@N@ = planetUnshadowed@N@;
//@section FSDensityTiledMask
// the density from a tiled mask (planet_tiles.glsl), which FSDec declares
float planetShadowDensity(vec2 uv) { return @T@Texture(uv).r; }
//@section FSDensityTiledAlpha
float planetShadowDensity(vec2 uv) { return @T@Texture(uv).a; }
//@section FSDensityTiledLuminance
float planetShadowDensity(vec2 uv)
{
  return dot(planetLinearToSRGB(@T@Texture(uv).rgb), vec3(0.2126, 0.7152, 0.0722));
}
//@section FSPerLightShadowFromTiles
  // Cloud shadow on light @N@, for the surface only (restored for the clouds).
  vec3 planetUnshadowed@N@ = planetLightColor@N@;
  planetLightColor@N@ *= 1.0 - planetCloudShadowStrength * clamp(planetShadowDensity(
    planetTexCoord + planetShadowOffset@N@), 0.0, 1.0);
