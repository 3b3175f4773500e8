//@section FSImpl
  // Clouds, lit by the geometric normal (diffuse only).
  vec3 planetCloudLight = vec3(0.0);
//@section FSUnlit
  planetCloudLight = vec3(1.0);
//@section FSPerLight
  planetCloudLight += max(dot(planetNg, planetLightVC@N@), 0.0) * planetLightColor@N@;
//@section FSDensityMask
  // The mask first: clear sky (density 0) reads no cloud colour. Derivatives
  // are taken outside the branch (implicit ones are undefined inside it).
  float planetCloudDensity = texture(planetCloudMask, tcoordVCVSOutput).r;
  vec2 planetCloudDx = dFdx(tcoordVCVSOutput);
  vec2 planetCloudDy = dFdy(tcoordVCVSOutput);
  vec4 planetCloud = vec4(0.0);
  if (planetCloudDensity > 0.0)
  {
    planetCloud = textureGrad(planetClouds, tcoordVCVSOutput, planetCloudDx, planetCloudDy);
  }
//@section FSDensityAlpha
  vec4 planetCloud = texture(planetClouds, tcoordVCVSOutput);
  float planetCloudDensity = planetCloud.a;
//@section FSDensityLuminance
  // luminance of the stored (sRGB) values: a grey texture's value is its density
  vec4 planetCloud = texture(planetClouds, tcoordVCVSOutput);
  float planetCloudDensity = dot(planetLinearToSRGB(planetCloud.rgb), vec3(0.2126, 0.7152, 0.0722));
//@section FSComposite
  // Density 1 hides surface and city lights, density 0 leaves them untouched.
  vec3 planetCloudColor = planetCloud.rgb * (ambientColor + diffuseColor * planetCloudLight);
  planetColor = mix(planetColor, planetCloudColor, clamp(planetCloudDensity, 0.0, 1.0));
