#include "vtkPlanetOverlayMapper.h"

#include "PlanetAtmosphereTextures.h"
#include "PlanetAtmosphereUniforms.h"
#include "PlanetShaderTags.h"
#include "PlanetVertexModel.h"

#include "vtkActor.h"
#include "vtkLight.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetShaderComposer.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"

vtkStandardNewMacro(vtkPlanetOverlayMapper);


//------------------------------------------------------------------------------
vtkPlanetOverlayMapper::vtkPlanetOverlayMapper()
  : AirTables(new planetshading::AtmosphereTextures)
{
  this->SetRelativeCoincidentTopologyLineOffsetParameters(-2, -4);
}

//------------------------------------------------------------------------------
vtkPlanetOverlayMapper::~vtkPlanetOverlayMapper() = default;

//------------------------------------------------------------------------------
void vtkPlanetOverlayMapper::SetAtmosphere(vtkPlanetAtmosphere* atmosphere)
{
  if (this->Atmosphere != atmosphere)
  {
    this->Atmosphere = atmosphere;
    this->Modified();
  }
}

vtkPlanetAtmosphere* vtkPlanetOverlayMapper::GetAtmosphere() const
{
  return this->Atmosphere;
}

void vtkPlanetOverlayMapper::SetSunLight(vtkLight* light)
{
  if (this->SunLight != light)
  {
    this->SunLight = light;
    this->ReportedNoSun = false;
    this->Modified();
  }
}

vtkLight* vtkPlanetOverlayMapper::GetSunLight() const
{
  return this->SunLight;
}

//------------------------------------------------------------------------------
void vtkPlanetOverlayMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  this->AirTables->Activate(this->Atmosphere,
                            static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow()));
  this->Superclass::RenderPiece(ren, act);
  this->AirTables->Deactivate();
}

bool vtkPlanetOverlayMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                     vtkActor* act)
{
  return this->AirTables->ModelChanged(this->Atmosphere) ||
    this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
}

void vtkPlanetOverlayMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->AirTables->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkPlanetOverlayMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
                                                 vtkRenderer* ren, vtkActor* act)
{
  const bool lit = this->Lit;
  const bool air = this->Atmosphere != nullptr;
  const bool tables = this->AirTables->BuildFor(this->Atmosphere);
  if (!lit && !air)
  {
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    return;
  }
  vtkShader* vs = shaders[vtkShader::Vertex];
  vtkShader* fs = shaders[vtkShader::Fragment];
  // Declarations before VTK's (ours come first at its light uniforms); the
  // colour after VTK's unlit result.
  using planetshading::InsertBeforeTag;
  const std::string declarations =
    vtkPlanetShaderComposer::GetOverlayFragmentDeclarations(lit, air, tables);
  bool ok = InsertBeforeTag(fs, "//VTK::Light::Dec", declarations) &&
    InsertBeforeTag(vs, "//VTK::Light::Dec",
                    vtkPlanetShaderComposer::GetOverlayVertexDeclarations(lit, air));
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  ok = ok &&
    InsertBeforeTag(fs, "//VTK::Light::Impl",
                    vtkPlanetShaderComposer::GetOverlayFragmentImplementation(lit, air)) &&
    InsertBeforeTag(vs, "//VTK::Light::Impl",
                    vtkPlanetShaderComposer::GetOverlayVertexImplementation(lit, air));
  if (!ok)
  {
    vtkErrorMacro("VTK's shader templates lack the //VTK::Light tags: the lines are drawn unlit.");
  }
}

//------------------------------------------------------------------------------
void vtkPlanetOverlayMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                       vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  planetshading::SetAtmosphereUniforms(program, this->Atmosphere, ren, act, this->SunLight);
  this->AirTables->SetUniforms(program);
  planetshading::SetVertexModelUniforms(program, this->VBOs);
  if (!program->IsUniformUsed("planetOverlaySunMC"))
  {
    return;
  }
  double sun[3] = { 0, 0, 1 }, colour[3] = { 0, 0, 0 };
  if (!vtkPlanetAtmosphere::GetSun(ren, act, sun, colour, this->SunLight) && !this->ReportedNoSun)
  {
    vtkWarningMacro("Lit overlay lines, but no light is on: they are drawn at their NightLevel.");
    this->ReportedNoSun = true;
  }
  const float s[3] = { static_cast<float>(sun[0]), static_cast<float>(sun[1]),
                       static_cast<float>(sun[2]) };
  const float c[3] = { static_cast<float>(colour[0]), static_cast<float>(colour[1]),
                       static_cast<float>(colour[2]) };
  program->SetUniform3f("planetOverlaySunMC", s);
  program->SetUniform3f("planetOverlaySunColor", c);
  program->SetUniformf("planetOverlayNightLevel", static_cast<float>(this->NightLevel));
}

//------------------------------------------------------------------------------
void vtkPlanetOverlayMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lit: " << (this->Lit ? "On" : "Off") << "\n";
  os << indent << "NightLevel: " << this->NightLevel << "\n";
  os << indent << "Atmosphere: " << (this->Atmosphere ? "" : "(none)") << "\n";
  if (this->Atmosphere)
  {
    this->Atmosphere->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "SunLight: " << this->SunLight.GetPointer() << "\n";
}
