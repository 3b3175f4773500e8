//@section FSSunThroughAir
  // Atmosphere: the sun (light @N@) reaches the ground through the air.
  planetLightColor@N@ *= planetAtmSunTransmittance(normalize(planetPositionMC));
//@section FSComposite
  // Atmosphere: the surface seen through the air, plus the light it scatters.
  {
    vec3 planetAtmO, planetAtmD, planetAtmT;
    planetAtmViewRay(planetPositionMC * planetAtmModelScale, planetAtmO, planetAtmD);
    vec3 planetAtmS = planetAtmScatter(planetAtmO, planetAtmD, 1e30, planetAtmT);
    planetColor = planetAtmDisplay(planetColor * planetAtmT + planetAtmS * planetAtmSunColor);
  }
