//@section FSImpl
  // No normal map: light with the interpolated vertex normal, view coordinates.
  vec3 planetN = planetNg;
  vec3 planetVs = planetV;
//@section FSPerLight
  vec3 planetL@N@ = planetLightVC@N@;
