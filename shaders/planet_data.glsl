//@section FSDec
// The data layer's opacity over the day colour (vtkPlanetMapper::SetDataOpacity).
uniform float planetDataOpacity;
//@section FSTake
  // The data layer: the colour VTK mapped the scalars to through the mapper's
  // lookup table (a colour map's values are display values: decoded here to
  // linear light, so that a fully lit datum shows the table's colour), and
  // its alpha (0 where the table made a value transparent). VTK's material
  // colours are the property's again for the surface under it.
  vec3 planetDataColor = planetSRGBToLinear(diffuseIntensity > 0.0
      ? diffuseColor / diffuseIntensity
      : ambientColor / max(ambientIntensity, 1e-6));
  float planetDataAlpha = planetDataOpacity *
    clamp(opacityUniform > 0.0 ? opacity / opacityUniform : 0.0, 0.0, 1.0);
  ambientColor = ambientIntensity * ambientColorUniform;
  diffuseColor = diffuseIntensity * diffuseColorUniform;
  opacity = opacityUniform;
//@section FSBelowClouds
  // Below the clouds: the data takes the day colour's place, lit as the surface.
  planetAlbedo = mix(planetAlbedo, planetDataColor, planetDataAlpha);
//@section FSAboveClouds
  // Above the clouds: the data over everything drawn so far, lit by the sun
  // as the surface is (no cloud shadow on it), then seen through the air.
  planetColor = mix(planetColor,
    planetDataColor * (ambientColor + diffuseColor * planetDiffuseLight), planetDataAlpha);
