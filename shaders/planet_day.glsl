//@section FSImpl
  // Day colour: the surface albedo (sRGB texture, sampled as linear).
  vec3 planetAlbedo = texture(planetDay, tcoordVCVSOutput).rgb;
