#include "PlanetAtmosphereUniforms.h"

#include "PlanetAtmosphereModel.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

namespace planetshading
{
namespace
{
void Upload3(vtkShaderProgram* program, const char* name, const double v[3])
{
  const float f[3] = { static_cast<float>(v[0]), static_cast<float>(v[1]),
                       static_cast<float>(v[2]) };
  program->SetUniform3f(name, f);
}

/// The camera's position (planet radii) and direction of projection (unit) in
/// the actor's model frame.
void CameraInModel(vtkRenderer* renderer, vtkActor* actor, double modelRadius, double position[3],
                   double direction[3])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> worldToModel;
  vtkMatrix4x4::Invert(actor->GetMatrix(), worldToModel);
  double p[4] = { 0, 0, 0, 1 }, d[4] = { 0, 0, 0, 0 }, pm[4], dm[4];
  camera->GetPosition(p);
  camera->GetDirectionOfProjection(d);
  worldToModel->MultiplyPoint(p, pm);
  worldToModel->MultiplyPoint(d, dm);
  for (int i = 0; i < 3; ++i)
  {
    position[i] = pm[i] / (pm[3] * modelRadius);
    direction[i] = dm[i];
  }
  vtkMath::Normalize(direction);
}
} // namespace

//------------------------------------------------------------------------------
void SetAtmosphereUniforms(vtkShaderProgram* program, vtkPlanetAtmosphere* atmosphere,
                           vtkRenderer* renderer, vtkActor* actor, vtkLight* sunLight)
{
  if (!atmosphere || !program->IsUniformUsed("planetAtmTop"))
  {
    return;
  }
  const AtmosphereMedium m = MediumOf(atmosphere);
  program->SetUniformf("planetAtmTop", static_cast<float>(m.Top));
  Upload3(program, "planetAtmRayleigh", m.RayleighScattering);
  program->SetUniformf("planetAtmRayleighHeight", static_cast<float>(m.RayleighHeight));
  program->SetUniformf("planetAtmMie", static_cast<float>(m.MieScattering));
  program->SetUniformf("planetAtmMieExtinction", static_cast<float>(m.MieExtinction));
  program->SetUniformf("planetAtmMieHeight", static_cast<float>(m.MieHeight));
  program->SetUniformf("planetAtmMieG", static_cast<float>(m.MieAsymmetry));
  program->SetUniformi("planetAtmSamples", atmosphere->GetViewSamples());
  program->SetUniformf("planetAtmModelScale",
                       static_cast<float>(1.0 / atmosphere->GetModelRadius()));
  program->SetUniformf("planetAtmExposure", static_cast<float>(atmosphere->GetExposure()));
  program->SetUniformi("planetAtmToneCurve", atmosphere->GetToneCurve());

  double sun[3] = { 0, 0, 1 }, colour[3] = { 0, 0, 0 };
  vtkPlanetAtmosphere::GetSun(renderer, actor, sun, colour, sunLight);
  Upload3(program, "planetAtmSunMC", sun);
  Upload3(program, "planetAtmSunColor", colour);
  double camera[3], direction[3];
  CameraInModel(renderer, actor, atmosphere->GetModelRadius(), camera, direction);
  Upload3(program, "planetAtmCameraMC", camera);
  Upload3(program, "planetAtmViewDirectionMC", direction);
}
} // namespace planetshading
