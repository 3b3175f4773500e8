//@section VSDecModel
// PlanetShading: the model position of VTK's uploaded point. VTK shifts and
// scales points far from the origin for their size (a piece of a distributed
// planet): vertexMC = (position - shift) * scale then (PlanetVertexModel.h).
uniform vec3 planetVertexShift;
uniform vec3 planetVertexInverseScale;
vec3 planetVertexModel() { return vertexMC.xyz * planetVertexInverseScale + planetVertexShift; }
//@section VSDec
// The surface point in model coordinates, for code that works on the sphere
// itself (spherical texture coordinates, the atmosphere).
out vec3 planetPositionMC;
//@section VSImpl
  planetPositionMC = planetVertexModel();
//@section FSDec
in vec3 planetPositionMC;
