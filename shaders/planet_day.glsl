//@section FSImpl
  // Day colour: the surface albedo (sRGB texture, sampled as linear).
  vec3 planetAlbedo = texture(planetDay, tcoordVCVSOutput).rgb;
//@section FSDecode
  planetAlbedo = planetSRGBToLinear(planetAlbedo); // texture not 8-bit: not decoded by the GPU
