//@section FSDec
uniform float planetNightGain;
uniform float planetTwilightWidth;
//@section FSImpl
  // City lights: emissive where every light is below the geometric horizon,
  // fading in over a twilight band of planetTwilightWidth (in the cosine of
  // the sun's elevation) that ends at the terminator: never on the lit side.
  float planetNightWeight = 1.0 - smoothstep(-planetTwilightWidth, 0.0, planetSunFacing);
//@section FSRead
  // (Always read: skipping the lit side in a branch saved nothing on llvmpipe,
  // whose shading runs many pixels at once.)
  vec3 planetNightLights = texture(planetNight, planetTexCoord).rgb;
//@section FSReadWithShadow
  // read with light 0's cloud shadow (planet_cloud_shadows.glsl, FSPerLightShadowFromNight)
  vec3 planetNightLights = planetNightTexel.rgb;
//@section FSReadWithDay
  // read with the day colour (planet_day.glsl, FSImplDayNight)
  vec3 planetNightLights = planetDayNightTexel.rgb;
//@section FSDecode
  planetNightLights = planetSRGBToLinear(planetNightLights); // texture not 8-bit
//@section FSComposite
  planetColor += planetNightGain * planetNightWeight * planetNightLights;
