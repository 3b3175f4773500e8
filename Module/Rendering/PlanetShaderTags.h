// Code placed before one of VTK's shader template tags, the tag kept for
// VTK's own replacements after it (a private unit of the module, shared by
// the sky shell's and the overlay lines' mappers).
#ifndef PlanetShaderTags_h
#define PlanetShaderTags_h

#include "vtkShader.h"
#include "vtkShaderProgram.h"

#include <string>

namespace planetshading
{
/// Puts `code` before `tag` in the shader's source; false when the tag is missing.
inline bool InsertBeforeTag(vtkShader* shader, const char* tag, const std::string& code)
{
  std::string source = shader->GetSource();
  const bool found = vtkShaderProgram::Substitute(source, tag, code + "\n" + tag, false);
  shader->SetSource(source);
  return found;
}
} // namespace planetshading

#endif
