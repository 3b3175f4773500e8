//@section FSImpl
  // Day colour: the surface albedo (sRGB texture, sampled as linear).
  vec3 planetAlbedo = texture(planetDay, planetTexCoord).rgb;
//@section FSImplWithWater
  // Day colour, and the water mask in the alpha (linear in an sRGB texture).
  vec4 planetDaySample = texture(planetDay, planetTexCoord);
  vec3 planetAlbedo = planetDaySample.rgb;
  float planetWater = planetDaySample.a;
//@section FSDecode
  planetAlbedo = planetSRGBToLinear(planetAlbedo); // texture not 8-bit: not decoded by the GPU
//@section FSDecDayNight
// The day colour (layer 0) and the city lights (layer 1) in one array texture.
uniform sampler2DArray planetDayNight;
//@section FSImplDayNight
  // Day colour or city lights, one read (vtkPlanetMapper::SetPackLayers): the
  // night layer where no light is above the geometric horizon. There the day
  // colour gets no light (no ambient term, no normal map), and elsewhere the
  // city lights' weight is 0: each fragment reads the one layer it shows.
  vec4 planetDayNightTexel =
    texture(planetDayNight, vec3(planetTexCoord, planetSunFacing > 0.0 ? 0.0 : 1.0));
  vec3 planetAlbedo = planetDayNightTexel.rgb;
//@section FSWaterFromDayNight
  // The water mask in the day layer's alpha (the glint is 0 where the night layer is read).
  float planetWater = planetDayNightTexel.a;
