//@section FSDec
// The sky shell: the air around the planet against what lies behind it. The
// shell's back faces are drawn (they exist whether the camera is outside or
// inside it, and the planet hides them where it is in front); each pixel
// integrates its whole view ray. Output for blending: colour = S and
// alpha = 1 - T (the mean over the channels), premultiplied (blend ONE,
// ONE_MINUS_SRC_ALPHA), or as S / alpha where VTK's translucent pass
// (order-independent translucency or depth peeling) premultiplies itself and
// clamps the colour to 1 before blending: there alpha is raised to at least
// S's largest channel, so that S arrives whole (over black space, exact) and
// what lies behind is dimmed a little more than T says.
uniform int planetSkyPremultiplied;
//@section FSImpl
  // The sky shell (this replaces VTK's lighting result).
  if (gl_FrontFacing)
  {
    discard;
  }
  vec3 planetSkyO, planetSkyD, planetSkyT;
  planetAtmViewRay(planetPositionMC * planetAtmModelScale, planetSkyO, planetSkyD);
  // Rays that pass deep inside the planet are hidden by it (vtkPlanetMapper
  // draws the air there): nothing to add. A margin of 1 % of the radius keeps
  // the band between a coarse mesh's silhouette and the sphere's.
  vec3 planetSkyLow = planetSkyO - dot(planetSkyO, planetSkyD) * planetSkyD;
  vec3 planetSkyS = vec3(0.0);
  planetSkyT = vec3(1.0);
  if (dot(planetSkyO, planetSkyD) >= 0.0 || dot(planetSkyLow, planetSkyLow) >= 0.98)
  {
    planetSkyS = planetAtmDisplay(
      planetAtmScatter(planetSkyO, planetSkyD, 1e30, planetSkyT) * planetAtmSunColor);
  }
  float planetSkyAlpha = clamp(1.0 - dot(planetSkyT, vec3(1.0 / 3.0)), 0.0, 1.0);
  vec3 planetSkyColor = planetLinearToSRGB(planetSkyS);
  if (planetSkyPremultiplied == 1)
  {
    fragOutput0 = vec4(planetSkyColor, planetSkyAlpha);
  }
  else
  {
    planetSkyAlpha = max(planetSkyAlpha, max(planetSkyColor.r, max(planetSkyColor.g, planetSkyColor.b)));
    fragOutput0 = vec4(planetSkyColor / max(planetSkyAlpha, 1e-6), planetSkyAlpha);
  }
