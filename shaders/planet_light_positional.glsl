//@section FSPerLight
  // Light @N@: directional, or positional with attenuation and spot cone.
  vec3 planetLightVC@N@ = -lightDirectionVC@N@;
  vec3 planetLightColor@N@ = lightColor@N@;
  if (lightPositional@N@ == 1)
  {
    vec3 toFragment = vertexVC.xyz - lightPositionVC@N@;
    float distanceVC = length(toFragment);
    planetLightVC@N@ = -toFragment / distanceVC;
    float attenuation = 1.0 / (lightAttenuation@N@.x + lightAttenuation@N@.y * distanceVC
      + lightAttenuation@N@.z * distanceVC * distanceVC);
    if (lightConeAngle@N@ < 90.0)
    {
      float coneDot = dot(-planetLightVC@N@, lightDirectionVC@N@);
      attenuation *= coneDot >= cos(radians(lightConeAngle@N@)) ? pow(coneDot, lightExponent@N@) : 0.0;
    }
    planetLightColor@N@ *= attenuation;
  }
//@section VSPerLightDec
uniform vec3 lightDirectionVC@N@;
uniform vec3 lightPositionVC@N@;
uniform int lightPositional@N@;
//@section VSPerLight
  vec3 planetLightVC@N@ = lightPositional@N@ == 1 ?
    lightPositionVC@N@ - vertexVCVSOutput.xyz : -lightDirectionVC@N@;
