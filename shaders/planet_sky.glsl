//@section FSDec
// The sky shell: the air around the planet against what lies behind it. The
// shell's back faces are drawn (they exist whether the camera is outside or
// inside it, and the planet hides them where it is in front); each pixel
// integrates its whole view ray. Output for blending: colour = S and
// alpha = 1 - T (the mean over the channels), premultiplied (blend ONE,
// ONE_MINUS_SRC_ALPHA), or divided by alpha where VTK's pass premultiplies
// itself (depth peeling).
uniform int planetSkyPremultiplied;
//@section FSImpl
  // The sky shell (this replaces VTK's lighting result).
  if (gl_FrontFacing)
  {
    discard;
  }
  vec3 planetSkyO, planetSkyD, planetSkyT;
  planetAtmViewRay(planetPositionMC * planetAtmModelScale, planetSkyO, planetSkyD);
  vec3 planetSkyS = planetAtmDisplay(
    planetAtmScatter(planetSkyO, planetSkyD, 1e30, planetSkyT) * planetAtmSunColor);
  float planetSkyAlpha = clamp(1.0 - dot(planetSkyT, vec3(1.0 / 3.0)), 0.0, 1.0);
  vec3 planetSkyColor = planetLinearToSRGB(planetSkyS);
  fragOutput0 = planetSkyPremultiplied == 1 ? vec4(planetSkyColor, planetSkyAlpha)
    : vec4(planetSkyColor / max(planetSkyAlpha, 1e-6), planetSkyAlpha);
