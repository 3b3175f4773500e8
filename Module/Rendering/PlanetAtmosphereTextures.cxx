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
const char* const Samplers[3] = { "planetAtmTransmittanceTable", "planetAtmMultipleTable",
                                  "planetAtmIrradianceTable" };
}

AtmosphereTextures::AtmosphereTextures() = default;
AtmosphereTextures::~AtmosphereTextures() = default;

bool AtmosphereTextures::UsesTables(vtkPlanetAtmosphere* atmosphere)
{
  return atmosphere && atmosphere->GetScatteringModel() == vtkPlanetAtmosphere::PRECOMPUTED;
}

void AtmosphereTextures::Activate(vtkPlanetAtmosphere* atmosphere, vtkOpenGLRenderWindow* window)
{
  if (!UsesTables(atmosphere))
  {
    return;
  }
  auto tables = SharedScatteringTables(MediumOf(atmosphere), atmosphere->GetGroundAlbedo());
  if (tables != this->Uploaded || !this->Textures[0] || this->Textures[0]->GetContext() != window)
  {
    const struct
    {
      int Width, Height;
      const std::vector<float>& Data;
    } images[3] = { { tables->TransmittanceMu, tables->TransmittanceR, tables->Transmittance },
                    { tables->MultipleMuS, tables->MultipleR, tables->Multiple },
                    { tables->IrradianceMuS, tables->IrradianceR, tables->Irradiance } };
    for (int i = 0; i < 3; ++i)
    {
      auto& t = this->Textures[i];
      if (!t)
      {
        t = vtkSmartPointer<vtkTextureObject>::New();
      }
      t->SetContext(window);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
      t->SetMinificationFilter(vtkTextureObject::Linear);
      t->SetMagnificationFilter(vtkTextureObject::Linear);
      t->Create2DFromRaw(images[i].Width, images[i].Height, 3, VTK_FLOAT,
                         const_cast<float*>(images[i].Data.data()));
    }
    this->Uploaded = tables;
  }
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
  for (int i = 0; i < 3; ++i)
  {
    program->SetUniformi(Samplers[i], this->Textures[i]->GetTextureUnit());
  }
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
