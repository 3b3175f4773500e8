//@section FSDec
// PlanetShading overlay lines (vtkPlanetOverlayMapper): lines on the planet's
// sphere, lit by the sun as paint on the ground and/or seen through the air.
// The line's colour is VTK's unlit result (ambient + diffuse colour, display
// values).
//@section FSDecLit
uniform vec3 planetOverlaySunMC;     // unit, towards the sun, model frame
uniform vec3 planetOverlaySunColor;  // the sun light's colour x intensity
uniform float planetOverlayNightLevel; // the share of the colour kept without sun
//@section FSImpl
  // Overlay line: its colour in linear values, then lit and/or seen through the air.
  vec3 planetOverlayColor = planetSRGBToLinear(ambientColor + diffuseColor);
  vec3 planetOverlayNormal = normalize(planetPositionMC);
//@section FSImplLit
  // Lit: a Lambert surface on the sphere's radial normal, like the ground.
  vec3 planetOverlaySun = planetOverlaySunColor;
//@section FSImplSunThroughAir
  planetOverlaySun *= planetAtmSunTransmittance(planetOverlayNormal);
//@section FSImplLitApply
  planetOverlayColor *= planetOverlayNightLevel +
    max(dot(planetOverlayNormal, planetOverlaySunMC), 0.0) * planetOverlaySun;
//@section FSImplAir
  // Seen through the air: dimmed by the view ray's transmittance T, plus the
  // light the air scatters (S).
  vec3 planetAtmO, planetAtmD, planetAtmT;
  planetAtmViewRay(planetPositionMC * planetAtmModelScale, planetAtmO, planetAtmD);
  vec3 planetAtmS = planetAtmScatter(planetAtmO, planetAtmD, 1e30, planetAtmT) * planetAtmSunColor;
//@section FSImplAirLit
  // A lit line goes through the air's exposure and tone curve with S, as the
  // ground under it does.
  planetOverlayColor = planetAtmDisplay(planetOverlayColor * planetAtmT + planetAtmS);
//@section FSImplAirUnlit
  // An unlit line keeps its own colour, dimmed; only S is displayed so.
  planetOverlayColor = planetOverlayColor * planetAtmT + planetAtmDisplay(planetAtmS);
//@section FSOutput
  fragOutput0 = vec4(planetLinearToSRGB(planetOverlayColor), opacity);
