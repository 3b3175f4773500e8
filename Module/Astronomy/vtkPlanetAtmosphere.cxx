#include "vtkPlanetAtmosphere.h"

#include "PlanetAtmosphereModel.h"

#include "vtkActor.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"

#include <algorithm>

vtkStandardNewMacro(vtkPlanetAtmosphere);

//------------------------------------------------------------------------------
vtkPlanetAtmosphere::vtkPlanetAtmosphere()
{
  this->SetEarthPreset();
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::SetOzoneAbsorption(double red, double green, double blue)
{
  const double asked[3] = { red, green, blue };
  double kept[3];
  for (int i = 0; i < 3; ++i)
  {
    // A negative absorption would make light out of nothing: 0 instead, said once per call.
    kept[i] = std::isfinite(asked[i]) && asked[i] > 0.0 ? std::min(asked[i], 1.0) : 0.0;
  }
  if (kept[0] != red || kept[1] != green || kept[2] != blue)
  {
    vtkWarningMacro("SetOzoneAbsorption(" << red << ", " << green << ", " << blue
                                          << "): each value must lie in [0, 1] per metre; using ("
                                          << kept[0] << ", " << kept[1] << ", " << kept[2] << ").");
  }
  if (std::equal(kept, kept + 3, this->OzoneAbsorption))
  {
    return;
  }
  std::copy(kept, kept + 3, this->OzoneAbsorption);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::SetEarthPreset()
{
  // Bruneton's demo (atmosphere/demo/demo.cc); the top where the glow has faded.
  this->SetPlanetRadius(6371e3);
  this->SetAtmosphereHeight(100e3);
  this->SetRayleighScattering(5.802e-6, 13.558e-6, 33.1e-6);
  this->SetRayleighScaleHeight(8000.0);
  this->SetMieScattering(3.996e-6);
  this->SetMieExtinction(4.44e-6);
  this->SetMieScaleHeight(1200.0);
  this->SetMieAsymmetry(0.8);
  // Bruneton's ozone: 300 Dobson units in the 10-40 km tent, its cross-sections at 680/550/440 nm.
  this->SetOzoneAbsorption(0.650e-6, 1.881e-6, 0.085e-6);
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::SetMarsPreset()
{
  // OpenSpace's Mars asset (radius 3386.19 km; per km: Rayleigh (0.019918,
  // 0.01357, 0.00575) at 680/550/440 nm with H 10.44 km, Mie 0.0536 with H
  // 3.1 km); albedo 0.9 and g 0.65 are this module's choices for the dust.
  this->SetPlanetRadius(3386.19e3);
  this->SetAtmosphereHeight(125e3);
  this->SetRayleighScattering(19.918e-6, 13.57e-6, 5.75e-6);
  this->SetRayleighScaleHeight(10440.0);
  this->SetMieScattering(53.6e-6);
  this->SetMieExtinction(53.6e-6 / 0.9);
  this->SetMieScaleHeight(3100.0);
  this->SetMieAsymmetry(0.65);
  this->SetOzoneAbsorption(0.0, 0.0, 0.0);
}

//------------------------------------------------------------------------------
namespace planetshading
{
AtmosphereMedium MediumOf(const vtkPlanetAtmosphere* a)
{
  auto* atmosphere = const_cast<vtkPlanetAtmosphere*>(a); // VTK's getters are not const
  const double radius = atmosphere->GetPlanetRadius();
  AtmosphereMedium m;
  m.Top = atmosphere->GetTopRadius();
  for (int i = 0; i < 3; ++i)
  {
    m.RayleighScattering[i] = atmosphere->GetRayleighScattering()[i] * radius;
  }
  m.RayleighHeight = atmosphere->GetRayleighScaleHeight() / radius;
  m.MieScattering = atmosphere->GetMieScattering() * radius;
  // Extinction is at least the scattering: absorption is never negative.
  m.MieExtinction =
    std::max(atmosphere->GetMieExtinction(), atmosphere->GetMieScattering()) * radius;
  m.MieHeight = atmosphere->GetMieScaleHeight() / radius;
  m.MieAsymmetry = atmosphere->GetMieAsymmetry();
  for (int i = 0; i < 3; ++i)
  {
    m.OzoneAbsorption[i] = atmosphere->GetOzoneAbsorption()[i] * radius;
  }
  m.OzoneCenter = 25e3 / radius;
  m.OzoneHalfWidth = 15e3 / radius;
  return m;
}
} // namespace planetshading

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::Reference(const double origin[3], const double direction[3], double tMax,
                                    const double sun[3], int viewSteps, int sunSteps,
                                    double inscattered[3], double transmittance[3]) const
{
  const planetshading::AtmosphereSample s =
    planetshading::Reference(planetshading::MediumOf(this), origin, direction, tMax, sun,
                             std::max(1, viewSteps), std::max(1, sunSteps));
  std::copy(s.Inscattered, s.Inscattered + 3, inscattered);
  std::copy(s.Transmittance, s.Transmittance + 3, transmittance);
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::Shader(const double origin[3], const double direction[3], double tMax,
                                 const double sun[3], int segments, double inscattered[3],
                                 double transmittance[3]) const
{
  const planetshading::AtmosphereSample s = planetshading::LikeShader(
    planetshading::MediumOf(this), origin, direction, tMax, sun, std::max(1, segments));
  std::copy(s.Inscattered, s.Inscattered + 3, inscattered);
  std::copy(s.Transmittance, s.Transmittance + 3, transmittance);
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::SunTransmittance(const double p[3], const double sun[3], int steps,
                                           double t[3]) const
{
  const planetshading::AtmosphereMedium m = planetshading::MediumOf(this);
  if (steps > 0)
  {
    planetshading::SunTransmittanceReference(m, p, sun, steps, t);
  }
  else
  {
    planetshading::SunTransmittanceChapman(m, p, sun, t);
  }
}

//------------------------------------------------------------------------------
double vtkPlanetAtmosphere::RayleighPhase(double cosAngle)
{
  return planetshading::RayleighPhase(cosAngle);
}

double vtkPlanetAtmosphere::MiePhase(double cosAngle, double g)
{
  return planetshading::MiePhase(cosAngle, g);
}

//------------------------------------------------------------------------------
bool vtkPlanetAtmosphere::GetSun(vtkRenderer* renderer, vtkActor* actor, double directionMC[3],
                                 double colour[3], vtkLight* chosen)
{
  vtkLightCollection* lights = renderer ? renderer->GetLights() : nullptr;
  vtkLight* sun = chosen && chosen->GetSwitch() ? chosen : nullptr;
  vtkCollectionSimpleIterator it;
  if (lights && !sun)
  {
    lights->InitTraversal(it);
    for (vtkLight* light = lights->GetNextLight(it); light; light = lights->GetNextLight(it))
    {
      if (light->GetSwitch())
      {
        sun = light; // VTK's light 0: the first one that is on
        break;
      }
    }
  }
  if (!sun)
  {
    return false;
  }
  vtkNew<vtkMatrix4x4> worldToModel;
  if (actor)
  {
    vtkMatrix4x4::Invert(actor->GetMatrix(), worldToModel);
  }
  double position[4] = { 0, 0, 0, 1 };
  sun->GetTransformedPosition(position);
  double toSun[4] = { 0, 0, 0, 0 };
  if (sun->GetPositional())
  {
    worldToModel->MultiplyPoint(position, toSun); // seen from the model's origin
    toSun[3] = 0.0;
  }
  else
  {
    double focal[3];
    sun->GetTransformedFocalPoint(focal);
    const double world[4] = { position[0] - focal[0], position[1] - focal[1],
                              position[2] - focal[2], 0.0 };
    worldToModel->MultiplyPoint(world, toSun);
  }
  if (vtkMath::Normalize(toSun) == 0.0)
  {
    return false;
  }
  std::copy(toSun, toSun + 3, directionMC);
  const double* c = sun->GetDiffuseColor();
  for (int i = 0; i < 3; ++i)
  {
    colour[i] = c[i] * sun->GetIntensity();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPlanetAtmosphere::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PlanetRadius: " << this->PlanetRadius << "\n";
  os << indent << "AtmosphereHeight: " << this->AtmosphereHeight << "\n";
  os << indent << "RayleighScattering: (" << this->RayleighScattering[0] << ", "
     << this->RayleighScattering[1] << ", " << this->RayleighScattering[2] << ")\n";
  os << indent << "RayleighScaleHeight: " << this->RayleighScaleHeight << "\n";
  os << indent << "MieScattering: " << this->MieScattering << "\n";
  os << indent << "MieExtinction: " << this->MieExtinction << "\n";
  os << indent << "MieScaleHeight: " << this->MieScaleHeight << "\n";
  os << indent << "MieAsymmetry: " << this->MieAsymmetry << "\n";
  os << indent << "OzoneAbsorption: (" << this->OzoneAbsorption[0] << ", "
     << this->OzoneAbsorption[1] << ", " << this->OzoneAbsorption[2] << ")\n";
  os << indent << "ScatteringModel: "
     << (this->ScatteringModel == PRECOMPUTED ? "precomputed" : "single scattering") << "\n";
  os << indent << "GroundAlbedo: " << this->GroundAlbedo << "\n";
  os << indent << "ModelRadius: " << this->ModelRadius << "\n";
  os << indent << "ModelRadiusFromData: " << (this->ModelRadiusFromData ? "On" : "Off") << "\n";
  os << indent << "ViewSamples: " << this->ViewSamples << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "ToneCurve: " << (this->ToneCurve == TONE_CLAMP ? "clamp" : "exponential")
     << "\n";
}
