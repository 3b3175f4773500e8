#include "vtkPlanetAtmosphereMapper.h"

#include "PlanetAtmosphereTextures.h"
#include "PlanetAtmosphereUniforms.h"
#include "PlanetShaderTags.h"
#include "PlanetVertexModel.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkIcosphereSource.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkLight.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetShaderComposer.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPlanetAtmosphereMapper);

namespace
{
// 5,120 triangles; the shell's faces come within 0.1 % of its vertices' radius.
constexpr int ShellSubdivisions = 4;
} // namespace

//------------------------------------------------------------------------------
vtkPlanetAtmosphereMapper::vtkPlanetAtmosphereMapper()
  : AirTables(new planetshading::AtmosphereTextures)
{
  vtkNew<vtkIcosphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetSubdivisions(ShellSubdivisions);
  sphere->Update();
  vtkPolyData* unit = sphere->GetOutput();
  this->UnitShell = unit->GetPoints();
  // The faces' nearest approach to the centre: the smallest centroid radius
  // of a triangle is a close bound for these near-equilateral faces.
  double inner = 1.0;
  vtkCellArray* polys = unit->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    double c[3] = { 0, 0, 0 };
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      this->UnitShell->GetPoint(ids[i], p);
      for (int k = 0; k < 3; ++k)
      {
        c[k] += p[k] / n;
      }
    }
    inner = std::min(inner, std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]));
  }
  this->UnitShellInnerRadius = inner;
  this->Shell->ShallowCopy(unit);
  this->SetInputData(this->Shell);
}

//------------------------------------------------------------------------------
vtkPlanetAtmosphereMapper::~vtkPlanetAtmosphereMapper() = default;

//------------------------------------------------------------------------------
void vtkPlanetAtmosphereMapper::SetAtmosphere(vtkPlanetAtmosphere* atmosphere)
{
  if (this->Atmosphere != atmosphere)
  {
    this->Atmosphere = atmosphere;
    this->ReportedMissingAtmosphere = false;
    this->UpdateShell();
    this->Modified();
  }
}

vtkPlanetAtmosphere* vtkPlanetAtmosphereMapper::GetAtmosphere() const
{
  return this->Atmosphere;
}

void vtkPlanetAtmosphereMapper::SetSunLight(vtkLight* light)
{
  if (this->SunLight != light)
  {
    this->SunLight = light;
    this->Modified();
  }
}

vtkLight* vtkPlanetAtmosphereMapper::GetSunLight() const
{
  return this->SunLight;
}

//------------------------------------------------------------------------------
double vtkPlanetAtmosphereMapper::GetShellRadius()
{
  this->UpdateShell();
  return this->ShellRadius;
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphereMapper::UpdateShell()
{
  if (!this->Atmosphere)
  {
    return;
  }
  // 0.1 % beyond the top, so that every ray through the air meets a face.
  const double radius = 1.001 * this->Atmosphere->GetTopRadius() *
    this->Atmosphere->GetModelRadius() / this->UnitShellInnerRadius;
  if (radius == this->ShellRadius)
  {
    return;
  }
  this->ShellRadius = radius;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(this->UnitShell->GetNumberOfPoints());
  for (vtkIdType i = 0; i < this->UnitShell->GetNumberOfPoints(); ++i)
  {
    double p[3];
    this->UnitShell->GetPoint(i, p);
    points->SetPoint(i, radius * p[0], radius * p[1], radius * p[2]);
  }
  this->Shell->SetPoints(points); // a new MTime: the VBO is rebuilt
}

//------------------------------------------------------------------------------
bool vtkPlanetAtmosphereMapper::PassPremultiplies(vtkActor* act)
{
  vtkInformation* keys = act->GetPropertyKeys();
  return keys && keys->Has(vtkOpenGLRenderPass::RenderPasses());
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphereMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  if (!this->Atmosphere)
  {
    if (!this->ReportedMissingAtmosphere)
    {
      vtkErrorMacro("No vtkPlanetAtmosphere is set (SetAtmosphere): nothing is drawn.");
      this->ReportedMissingAtmosphere = true;
    }
    return;
  }
  this->UpdateShell();
  this->Premultiplied = !PassPremultiplies(act);
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  if (this->Premultiplied)
  {
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  this->AirTables->Activate(this->Atmosphere,
                            static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow()));
  this->Superclass::RenderPiece(ren, act);
  this->AirTables->Deactivate();
}

//------------------------------------------------------------------------------
bool vtkPlanetAtmosphereMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                        vtkActor* act)
{
  return this->AirTables->ModelChanged(this->Atmosphere) ||
    this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
}

void vtkPlanetAtmosphereMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->AirTables->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphereMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
                                                    vtkRenderer* ren, vtkActor* act)
{
  vtkShader* vs = shaders[vtkShader::Vertex];
  vtkShader* fs = shaders[vtkShader::Fragment];
  // Declarations before VTK's (ours come first at its light uniforms).
  const bool tables = this->AirTables->BuildFor(this->Atmosphere);
  using planetshading::InsertBeforeTag;
  bool ok = InsertBeforeTag(fs, "//VTK::Light::Dec",
                            vtkPlanetShaderComposer::GetSkyFragmentDeclarations(tables)) &&
    InsertBeforeTag(vs, "//VTK::Light::Dec", vtkPlanetShaderComposer::GetSkyVertexDeclarations());
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  ok = ok &&
    InsertBeforeTag(fs, "//VTK::Light::Impl",
                    vtkPlanetShaderComposer::GetSkyFragmentImplementation()) &&
    InsertBeforeTag(vs, "//VTK::Light::Impl",
                    vtkPlanetShaderComposer::GetSkyVertexImplementation());
  if (!ok)
  {
    vtkErrorMacro("VTK's shader templates lack the //VTK::Light tags: the sky cannot be drawn.");
  }
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphereMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                          vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  planetshading::SetAtmosphereUniforms(cellBO.Program, this->Atmosphere, ren, act, this->SunLight);
  this->AirTables->SetUniforms(cellBO.Program);
  planetshading::SetVertexModelUniforms(cellBO.Program, this->VBOs);
  cellBO.Program->SetUniformi("planetSkyPremultiplied", this->Premultiplied ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphereMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Atmosphere: " << (this->Atmosphere ? "" : "(none)") << "\n";
  if (this->Atmosphere)
  {
    this->Atmosphere->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "ShellRadius: " << this->ShellRadius << "\n";
  os << indent << "SunLight: " << this->SunLight.GetPointer() << "\n";
}
