//@section FSSunThroughAir
  // Atmosphere: the sun (light 0) reaches the ground through the air.
  planetLightColor0 *= planetAtmSunTransmittance(normalize(planetPositionMC));
//@section FSComposite
  // Atmosphere: the surface seen through the air, plus the light it scatters.
  {
    vec3 planetAtmO, planetAtmD, planetAtmT;
    planetAtmViewRay(planetPositionMC * planetAtmModelScale, planetAtmO, planetAtmD);
    vec3 planetAtmS = planetAtmScatter(planetAtmO, planetAtmD, 1e30, planetAtmT);
    planetColor = planetAtmDisplay(planetColor * planetAtmT + planetAtmS * planetAtmSunColor);
  }
