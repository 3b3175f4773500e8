// The model position of VTK's uploaded points, for the shaders' code that
// works on the planet in model coordinates (a private unit of the module).
//
// VTK shifts and scales the points it uploads when they lie far from the
// origin for their size (vtkOpenGLVertexBufferObject's AUTO_SHIFT_SCALE):
// vertexMC is then (position - shift) * scale, and VTK folds the inverse into
// its own matrices. A piece of a distributed planet is such a case, so
// planet_model_position.glsl's planetVertexModel() undoes it with these
// uniforms (shift 0 and inverse scale 1 when VTK did not shift).
#ifndef PlanetVertexModel_h
#define PlanetVertexModel_h

#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkShaderProgram.h"

#include <vector>

namespace planetshading
{
inline void SetVertexModelUniforms(vtkShaderProgram* program,
                                   vtkOpenGLVertexBufferObjectGroup* vbos)
{
  if (!program->IsUniformUsed("planetVertexInverseScale"))
  {
    return;
  }
  // The inverse scale: a product per vertex instead of a division.
  float shift[3] = { 0.0f, 0.0f, 0.0f }, inverseScale[3] = { 1.0f, 1.0f, 1.0f };
  vtkOpenGLVertexBufferObject* points = vbos ? vbos->GetVBO("vertexMC") : nullptr;
  if (points && points->GetCoordShiftAndScaleEnabled())
  {
    const std::vector<double>& s = points->GetShift();
    const std::vector<double>& k = points->GetScale();
    for (int i = 0; i < 3 && i < static_cast<int>(s.size()) && i < static_cast<int>(k.size()); ++i)
    {
      shift[i] = static_cast<float>(s[i]);
      inverseScale[i] = static_cast<float>(1.0 / k[i]);
    }
  }
  program->SetUniform3f("planetVertexShift", shift);
  program->SetUniform3f("planetVertexInverseScale", inverseScale);
}
} // namespace planetshading

#endif
