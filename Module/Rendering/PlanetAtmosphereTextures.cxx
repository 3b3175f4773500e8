#include "PlanetAtmosphereTextures.h"

#include "PlanetScatteringTables.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

namespace planetshading
{
namespace
{
const char* const Samplers[4] = { "planetAtmTransmittanceTable", "planetAtmIrradianceTable",
                                  "planetAtmInScatteringVolume", "planetAtmMieVolume" };
}

AtmosphereTextures::AtmosphereTextures() = default;
AtmosphereTextures::~AtmosphereTextures() = default;

bool AtmosphereTextures::UsesTables(vtkPlanetAtmosphere* atmosphere)
{
  return atmosphere && atmosphere->GetScatteringModel() == vtkPlanetAtmosphere::PRECOMPUTED;
}

bool AtmosphereTextures::BuildFor(vtkPlanetAtmosphere* atmosphere)
{
  this->BuiltWithTables = UsesTables(atmosphere);
  return this->BuiltWithTables;
}

bool AtmosphereTextures::ModelChanged(vtkPlanetAtmosphere* atmosphere) const
{
  return this->BuiltWithTables != UsesTables(atmosphere);
}

void AtmosphereTextures::Activate(vtkPlanetAtmosphere* atmosphere, vtkOpenGLRenderWindow* window)
{
  if (!UsesTables(atmosphere))
  {
    return;
  }
  // The shared tables are looked up again only when the atmosphere changed.
  auto tables = this->Uploaded;
  if (!tables || atmosphere->GetMTime() != this->UploadedFor)
  {
    tables = SharedScatteringTables(MediumOf(atmosphere), atmosphere->GetGroundAlbedo());
  }
  if (tables != this->Uploaded || !this->Textures[0] || this->Textures[0]->GetContext() != window)
  {
    const int width = tables->VolumeNu * tables->VolumeMuS;
    const struct
    {
      int Width, Height, Depth; // depth 0: a 2D texture
      const std::vector<float>& Data;
    } images[4] = {
      { tables->TransmittanceMu, tables->TransmittanceR, 0, tables->Transmittance },
      { tables->IrradianceMuS, tables->IrradianceR, 0, tables->Irradiance },
      { width, tables->VolumeMu, tables->VolumeR, tables->InScattering },
      { width, tables->VolumeMu, tables->VolumeR, tables->MieScattering },
    };
    for (int i = 0; i < 4; ++i)
    {
      auto& t = this->Textures[i];
      if (!t)
      {
        t = vtkSmartPointer<vtkTextureObject>::New();
      }
      t->SetContext(window);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
      t->SetWrapR(vtkTextureObject::ClampToEdge);
      t->SetMinificationFilter(vtkTextureObject::Linear);
      t->SetMagnificationFilter(vtkTextureObject::Linear);
      float* data = const_cast<float*>(images[i].Data.data());
      if (images[i].Depth > 0)
      {
        t->Create3DFromRaw(images[i].Width, images[i].Height, images[i].Depth, 3, VTK_FLOAT, data);
      }
      else
      {
        t->Create2DFromRaw(images[i].Width, images[i].Height, 3, VTK_FLOAT, data);
      }
    }
    this->Uploaded = tables;
  }
  this->UploadedFor = atmosphere->GetMTime();
  for (auto& t : this->Textures)
  {
    t->Activate();
  }
  this->Active = true;
}

void AtmosphereTextures::SetUniforms(vtkShaderProgram* program) const
{
  if (!this->Active || !program->IsUniformUsed(Samplers[0]))
  {
    return;
  }
  for (int i = 0; i < 4; ++i)
  {
    program->SetUniformi(Samplers[i], this->Textures[i]->GetTextureUnit());
  }
  const ScatteringTables& t = *this->Uploaded;
  const float size[4] = { static_cast<float>(t.VolumeNu), static_cast<float>(t.VolumeMuS),
                          static_cast<float>(t.VolumeMu), static_cast<float>(t.VolumeR) };
  program->SetUniform4f("planetAtmVolumeSize", size);
  program->SetUniformf("planetAtmMuSMin", static_cast<float>(t.MuSMin));
}

void AtmosphereTextures::Deactivate()
{
  if (!this->Active)
  {
    return;
  }
  for (auto& t : this->Textures)
  {
    t->Deactivate();
  }
  this->Active = false;
}

void AtmosphereTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& t : this->Textures)
  {
    if (t)
    {
      t->ReleaseGraphicsResources(window);
    }
  }
  this->Uploaded.reset();
}
} // namespace planetshading
