#include "vtkPlanetRepresentation.h"

#include "vtkCompositePlanetMapper.h"
#include "vtkObjectFactory.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetMapper.h"
#include "vtkProperty.h"
#include "vtkTexture.h"

vtkStandardNewMacro(vtkPlanetRepresentation);

//------------------------------------------------------------------------------
vtkPlanetRepresentation::vtkPlanetRepresentation()
{
  // Replace the superclass's mappers (as ParaView's own representation
  // plugins do), then set the pipeline up again around them.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  vtkCompositePlanetMapper* mapper = vtkCompositePlanetMapper::New();
  vtkCompositePlanetMapper* lod = vtkCompositePlanetMapper::New();
  lod->SetPlanetMapper(mapper->GetPlanetMapper()); // one set of settings
  this->Mapper = mapper;
  this->LODMapper = lod;
  this->SetupDefaults();
}

vtkPlanetRepresentation::~vtkPlanetRepresentation() = default;

//------------------------------------------------------------------------------
vtkPlanetMapper* vtkPlanetRepresentation::GetPlanetMapper()
{
  return static_cast<vtkCompositePlanetMapper*>(this->Mapper)->GetPlanetMapper();
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::SetLayer(int layer, vtkTexture* texture)
{
  vtkPlanetMapper::SetLayerTexture(this->Property, layer, texture);
  this->Modified();
}

void vtkPlanetRepresentation::SetDayTexture(vtkTexture* texture)
{
  this->SetLayer(vtkPlanetMapper::DAY, texture);
}

void vtkPlanetRepresentation::SetNightTexture(vtkTexture* texture)
{
  this->SetLayer(vtkPlanetMapper::NIGHT, texture);
}

void vtkPlanetRepresentation::SetCloudTexture(vtkTexture* texture)
{
  this->SetLayer(vtkPlanetMapper::CLOUDS, texture);
}

void vtkPlanetRepresentation::SetCloudMaskTexture(vtkTexture* texture)
{
  this->SetLayer(vtkPlanetMapper::CLOUD_MASK, texture);
}

void vtkPlanetRepresentation::SetNormalMapTexture(vtkTexture* texture)
{
  this->SetLayer(vtkPlanetMapper::NORMAL_MAP, texture);
}

void vtkPlanetRepresentation::SetWaterMaskTexture(vtkTexture* texture)
{
  this->SetLayer(vtkPlanetMapper::SPECULAR_MASK, texture);
}

//------------------------------------------------------------------------------
// The settings are uniforms of the mappers: Modified() only asks for a render.
void vtkPlanetRepresentation::SetNightLightGain(double gain)
{
  this->GetPlanetMapper()->SetNightLightGain(gain);
  this->Modified();
}

void vtkPlanetRepresentation::SetTwilightWidth(double width)
{
  this->GetPlanetMapper()->SetTwilightWidth(width);
  this->Modified();
}

void vtkPlanetRepresentation::SetNormalMapStrength(double strength)
{
  this->GetPlanetMapper()->SetNormalMapStrength(strength);
  this->Modified();
}

void vtkPlanetRepresentation::SetNormalMapGreenUp(int up)
{
  this->GetPlanetMapper()->SetNormalMapGreenUp(up != 0);
  this->Modified();
}

void vtkPlanetRepresentation::SetGlintColor(double r, double g, double b)
{
  this->GetPlanetMapper()->SetGlintColor(r, g, b);
  this->Modified();
}

void vtkPlanetRepresentation::SetGlintPower(double power)
{
  this->GetPlanetMapper()->SetGlintPower(power);
  this->Modified();
}

void vtkPlanetRepresentation::SetGlintFromDayAlpha(int fromAlpha)
{
  this->GetPlanetMapper()->SetGlintFromDayAlpha(fromAlpha != 0);
  this->Modified();
}

void vtkPlanetRepresentation::SetCloudShadowStrength(double strength)
{
  this->GetPlanetMapper()->SetCloudShadowStrength(strength);
  this->Modified();
}

void vtkPlanetRepresentation::SetCloudHeight(double height)
{
  this->GetPlanetMapper()->SetCloudHeight(height);
  this->Modified();
}

void vtkPlanetRepresentation::SetPlanetRadius(double radius)
{
  this->GetPlanetMapper()->SetPlanetRadius(radius);
  this->Modified();
}

void vtkPlanetRepresentation::SetPhotometry(int model)
{
  this->GetPlanetMapper()->SetPhotometry(model);
  this->Modified();
}

void vtkPlanetRepresentation::SetSphericalTextureCoordinates(int spherical)
{
  this->GetPlanetMapper()->SetSphericalTextureCoordinates(spherical != 0);
  this->Modified();
}

void vtkPlanetRepresentation::SetPackLayers(int pack)
{
  this->GetPlanetMapper()->SetPackLayers(pack != 0);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::SetAtmosphere(int preset)
{
  this->AtmospherePreset = preset;
  // The presets set the physics only: the model radius and exposure stay.
  if (preset == MARS_ATMOSPHERE)
  {
    this->Air->SetMarsPreset();
  }
  else
  {
    this->Air->SetEarthPreset();
  }
  this->GetPlanetMapper()->SetAtmosphere(preset == NO_ATMOSPHERE ? nullptr : this->Air.Get());
  this->Modified();
}

void vtkPlanetRepresentation::SetAtmosphereModelRadius(double radius)
{
  this->Air->SetModelRadius(radius);
  this->Modified();
}

void vtkPlanetRepresentation::SetAtmosphereExposure(double exposure)
{
  this->Air->SetExposure(exposure);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* presets[] = { "none", "Earth", "Mars" };
  os << indent << "Atmosphere: " << presets[this->AtmospherePreset] << "\n";
  os << indent << "PlanetMapper (settings):\n";
  this->GetPlanetMapper()->PrintSelf(os, indent.GetNextIndent());
}
