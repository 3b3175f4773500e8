//@section FSPerLight
  // Headlight: at the camera, shining along the view direction.
  vec3 planetLightVC@N@ = vec3(0.0, 0.0, 1.0);
  vec3 planetLightColor@N@ = lightColor@N@;
//@section VSPerLight
  vec3 planetLightVC@N@ = vec3(0.0, 0.0, 1.0);
