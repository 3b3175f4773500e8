//@section FSDec
// PlanetShading: lighting helpers. Colours are linear here.
// Linear to sRGB. Above the linear toe it uses Ian Taylor's fit with three
// square roots (within 0.0002 of 1.055 c^(1/2.4) - 0.055), which costs less
// than pow() on a software rasteriser.
vec3 planetLinearToSRGB(vec3 c)
{
  c = clamp(c, 0.0, 1.0);
  vec3 s1 = sqrt(c);
  vec3 s2 = sqrt(s1);
  vec3 s3 = sqrt(s2);
  vec3 curve = 0.662002687 * s1 + 0.684122060 * s2 - 0.323583601 * s3 - 0.0225411470 * c;
  return mix(12.92 * c, curve, step(vec3(0.0031308), c));
}

// Blinn-Phong for one light: n, l and v are unit vectors (normal, towards the
// light, towards the eye); the specular term uses the half vector.
void planetBlinnPhong(vec3 n, vec3 l, vec3 v, vec3 lightColor, float power,
  inout vec3 diffuse, inout vec3 specular)
{
  float nl = dot(n, l);
  if (nl > 0.0)
  {
    diffuse += nl * lightColor;
    specular += pow(max(dot(n, normalize(l + v)), 0.0), power) * lightColor;
  }
}
//@section FSDecSRGBToLinear
// sRGB to linear (the exact curve), for colour textures that the GPU does not
// decode: OpenGL's sRGB texture formats are 8-bit only.
vec3 planetSRGBToLinear(vec3 c)
{
  c = clamp(c, 0.0, 1.0);
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}
//@section FSNormal
  // PlanetShading: geometric normal and eye direction, view coordinates.
  vec3 planetNg = normalVCVSOutput;
//@section FSNoNormal
  // PlanetShading, unlit: VTK declares no normal then.
  vec3 planetNg = vec3(0.0, 0.0, 1.0);
//@section FSEye
  vec3 planetV = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vertexVC.xyz);
//@section FSNoEye
  // Unlit: VTK declares no view position (and no specular colour) then.
  vec3 planetV = vec3(0.0, 0.0, 1.0);
//@section FSImpl
  vec3 planetDiffuseLight = vec3(0.0);
  vec3 planetSpecularLight = vec3(0.0);
  // Largest cosine of a light's elevation over the geometric horizon.
  float planetSunFacing = -1.0;
//@section FSUnlit
  // Lighting is off: the colour as it is, and no night side.
  planetDiffuseLight = vec3(1.0);
  planetSunFacing = 1.0;
//@section FSPerLightShade
  planetBlinnPhong(planetN, planetL@N@, planetVs, planetLightColor@N@, specularPower,
    planetDiffuseLight, planetSpecularLight);
//@section FSPerLightSunFacing
  planetSunFacing = max(planetSunFacing, dot(planetNg, planetLightVC@N@));
//@section FSDefaultAlbedo
  vec3 planetAlbedo = vec3(1.0);
//@section FSSurfaceUnlit
  vec3 planetColor = planetAlbedo * (ambientColor + diffuseColor * planetDiffuseLight);
//@section FSSurface
  vec3 planetColor = planetAlbedo * (ambientColor + diffuseColor * planetDiffuseLight)
    + specularColor * planetSpecularLight;
//@section FSOutput
  fragOutput0 = vec4(planetLinearToSRGB(planetColor), opacity);
