//@section FSDec
uniform float planetNightGain;
uniform float planetTwilightWidth;
//@section FSImpl
  // City lights: emissive where every light is below the geometric horizon,
  // fading in over a twilight band of planetTwilightWidth (in the cosine of
  // the sun's elevation) that ends at the terminator: never on the lit side.
  float planetNightWeight = 1.0 - smoothstep(-planetTwilightWidth, 0.0, planetSunFacing);
  // No texture read on the lit side; derivatives are taken outside the branch
  // (implicit ones are undefined in non-uniform control flow).
  vec2 planetNightDx = dFdx(tcoordVCVSOutput);
  vec2 planetNightDy = dFdy(tcoordVCVSOutput);
  if (planetNightWeight > 0.0)
  {
    planetColor += planetNightGain * planetNightWeight *
      textureGrad(planetNight, tcoordVCVSOutput, planetNightDx, planetNightDy).rgb;
  }
