//@section FSMesh
  // Texture coordinates: the mesh's.
  vec2 planetTexCoord = tcoordVCVSOutput;
//@section FSDecShifted
// The map's u at the model's +x (vtkPlanetMapper::SetSphericalLongitudeAtX).
uniform float planetUAtX;
//@section FSSpherical
  // Texture coordinates from the surface direction in model space,
  // equirectangular as on vtkTexturedSphereSource: u = longitude from +x
  // towards +y over 2 pi, v = 0.5 + latitude / pi (1 at +z). u has two forms
  // that the repeating textures read alike: one in [0, 1), cut at +x, and one
  // in (-0.5, 0.5], cut at -x. A pixel quad that the first form cuts (its u
  // jumps by about 1 inside the quad) takes the second (Tarini 2012), so no
  // quad straddles a jump: no wrong mip level, no seam line. The threshold
  // of 0.5 keeps every other quad on the first form, whatever the rounding.
  vec3 planetDirMC = normalize(planetPositionMC);
  float planetUCentred = length(planetDirMC.xy) > 0.0 ?
    atan(planetDirMC.y, planetDirMC.x) * 0.15915494 : 0.0;
  float planetUWrapped = fract(planetUCentred);
  vec2 planetTexCoord = vec2(fwidth(planetUWrapped) > 0.5 ? planetUCentred : planetUWrapped,
    0.5 + asin(clamp(planetDirMC.z, -1.0, 1.0)) * 0.31830989);
//@section FSSphericalShifted
  // As FSSpherical, with the map's u turned by planetUAtX: the first form cut
  // where u is whole, the second half a turn away from it.
  vec3 planetDirMC = normalize(planetPositionMC);
  float planetU = (length(planetDirMC.xy) > 0.0 ?
    atan(planetDirMC.y, planetDirMC.x) * 0.15915494 : 0.0) + planetUAtX;
  float planetUWrapped = fract(planetU);
  float planetUCentred = fract(planetU + 0.5) - 0.5;
  vec2 planetTexCoord = vec2(fwidth(planetUWrapped) > 0.5 ? planetUCentred : planetUWrapped,
    0.5 + asin(clamp(planetDirMC.z, -1.0, 1.0)) * 0.31830989);
//@section FSSphericalRefined
  // With tiled layers a map may have 100000 texels around, and GLSL's asin
  // and atan are approximations (on Mesa llvmpipe about 1e-4 radians off at
  // 20 degrees of latitude: half a texel of a 32768-texel map). One Newton
  // step with sin and cos, which are exact to float precision, refines both.
  {
    vec2 planetAround = length(planetDirMC.xy) > 0.0 ? normalize(planetDirMC.xy) : vec2(1.0, 0.0);
    float planetLon0 = atan(planetDirMC.y, planetDirMC.x);
    planetTexCoord.x += (planetAround.y * cos(planetLon0) - planetAround.x * sin(planetLon0)) *
      0.15915494;
    float planetLat0 = asin(clamp(planetDirMC.z, -1.0, 1.0));
    float planetCosLat = cos(planetLat0);
    planetTexCoord.y += planetCosLat > 0.01 ?
      (planetDirMC.z - sin(planetLat0)) / planetCosLat * 0.31830989 : 0.0;
  }
