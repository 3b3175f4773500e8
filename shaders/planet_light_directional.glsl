//@section FSPerLight
  // Directional light @N@ (VTK gives the direction it shines in).
  vec3 planetLightVC@N@ = -lightDirectionVC@N@;
  vec3 planetLightColor@N@ = lightColor@N@;
//@section VSPerLightDec
uniform vec3 lightDirectionVC@N@;
//@section VSPerLight
  vec3 planetLightVC@N@ = -lightDirectionVC@N@;
