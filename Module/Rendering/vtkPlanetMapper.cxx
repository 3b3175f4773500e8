#include "vtkPlanetMapper.h"

#include "PlanetLayerPack.h" // CopySampling
#include "PlanetLayerShading.h"
#include "PlanetTileCache.h"
#include "PlanetVertexModel.h"

#include "vtkActor.h"
#include "vtkCompositeDataSet.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkLight.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetTileProvider.h"
#include "vtkRenderer.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPlanetMapper);

namespace
{
const char* const kTextureNames[vtkPlanetMapper::NUMBER_OF_LAYERS] = {
  "planetDay",       "planetNight",  "planetClouds",
  "planetCloudMask", "planetNormal", "planetSpecularMask"
};
} // namespace

//------------------------------------------------------------------------------
vtkPlanetMapper::vtkPlanetMapper()
  : Shading(new planetshading::LayerShading)
{
  this->SetTangentArrayName("Tangents");
  this->SetBinormalArrayName("Binormals");
}

//------------------------------------------------------------------------------
vtkPlanetMapper::~vtkPlanetMapper()
{
  this->SetTangentArrayName(nullptr);
  this->SetBinormalArrayName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkPlanetMapper::GetTextureName(int layer)
{
  return layer >= 0 && layer < NUMBER_OF_LAYERS ? kTextureNames[layer] : nullptr;
}

//------------------------------------------------------------------------------
namespace
{
/**
 * `texture`, or a texture of the same image for `layer` when `texture` already
 * serves a layer of the other colour space on `property` (a grey cloud image
 * as its own density mask, say): one texture cannot be sampled as sRGB for one
 * layer and linearly for the other.
 */
vtkSmartPointer<vtkTexture> TextureOfItsOwn(vtkProperty* property, int layer, vtkTexture* texture)
{
  for (int other = 0; other < vtkPlanetMapper::NUMBER_OF_LAYERS; ++other)
  {
    if (other != layer && property->GetTexture(vtkPlanetMapper::GetTextureName(other)) == texture &&
      planetshading::IsColourLayer(other) != planetshading::IsColourLayer(layer))
    {
      vtkTexture* current = property->GetTexture(vtkPlanetMapper::GetTextureName(layer));
      auto own = current && current != texture && current->GetInput() == texture->GetInput()
        ? vtkSmartPointer<vtkTexture>(current)
        : vtkSmartPointer<vtkTexture>::New();
      if (texture->GetNumberOfInputConnections(0) > 0)
      {
        own->SetInputConnection(texture->GetInputConnection(0, 0));
      }
      else
      {
        own->SetInputData(texture->GetInput());
      }
      planetshading::CopySampling(texture, own);
      return own;
    }
  }
  return texture;
}
} // namespace

void vtkPlanetMapper::SetLayerTexture(vtkProperty* property, int layer, vtkTexture* textureIn)
{
  vtkSmartPointer<vtkTexture> texture = textureIn;
  const char* name = GetTextureName(layer);
  if (!property || !name)
  {
    return;
  }
  if (!texture)
  {
    property->RemoveTexture(name);
    return;
  }
  texture = TextureOfItsOwn(property, layer, texture);
  texture->SetUseSRGBColorSpace(planetshading::IsColourLayer(layer));
  texture->InterpolateOn();
  texture->MipmapOn();
  texture->RepeatOn();
  if (property->GetTexture(name) == texture)
  {
    return;
  }
  property->RemoveTexture(name); // replacing: no "exists, will be replaced" warning
  property->SetTexture(name, texture);
}

//------------------------------------------------------------------------------
// The parameters are uniforms: no Modified(), which would rebuild the VBOs.
void vtkPlanetMapper::SetNightLightGain(double gain)
{
  this->NightLightGain = std::max(0.0, gain);
}

void vtkPlanetMapper::SetTwilightWidth(double width)
{
  this->TwilightWidth = std::min(1.0, std::max(1e-4, width));
}

void vtkPlanetMapper::SetNormalMapStrength(double strength)
{
  this->NormalMapStrength = std::max(0.0, strength);
}

void vtkPlanetMapper::SetNormalMapGreenUp(bool up)
{
  this->NormalMapGreenUp = up;
}

void vtkPlanetMapper::SetGlintColor(double r, double g, double b)
{
  this->GlintColor[0] = std::max(0.0, r);
  this->GlintColor[1] = std::max(0.0, g);
  this->GlintColor[2] = std::max(0.0, b);
}

void vtkPlanetMapper::GetGlintColor(double rgb[3]) const
{
  std::copy(this->GlintColor, this->GlintColor + 3, rgb);
}

void vtkPlanetMapper::SetGlintPower(double power)
{
  this->GlintPower = std::max(1.0, power);
}

void vtkPlanetMapper::SetGlintFromDayAlpha(bool fromAlpha)
{
  this->GlintFromDayAlpha = fromAlpha;
}

void vtkPlanetMapper::SetSphericalLongitudeAtX(double longitude)
{
  this->SphericalLongitudeAtX = std::isfinite(longitude) ? longitude : -180.0;
}

void vtkPlanetMapper::SetSphericalTextureCoordinates(bool spherical)
{
  this->SphericalTextureCoordinates = spherical;
}

void vtkPlanetMapper::SetCloudShadowStrength(double strength)
{
  this->CloudShadowStrength = std::min(1.0, std::max(0.0, strength));
}

void vtkPlanetMapper::SetCloudHeight(double height)
{
  this->CloudHeight = std::max(0.0, height);
}

void vtkPlanetMapper::SetPlanetRadius(double radius)
{
  this->PlanetRadius = std::max(1e-30, radius);
}

// Packing changes the layer key (what the shader reads): the shader is rebuilt.
void vtkPlanetMapper::SetPackLayers(bool pack)
{
  this->PackLayers = pack;
}

// The data layer's mode and transparencies change the mapped colours: the
// buffers are rebuilt (Modified), the shader follows the layer key.
void vtkPlanetMapper::SetDataLayerMode(int mode)
{
  mode = std::min<int>(DATA_MULTIPLIES_DAY, std::max<int>(DATA_BELOW_CLOUDS, mode));
  if (mode != this->DataLayerMode)
  {
    this->DataLayerMode = mode;
    this->Modified();
  }
}

void vtkPlanetMapper::SetDataOpacity(double opacity)
{
  this->DataOpacity = std::min(1.0, std::max(0.0, opacity));
}

void vtkPlanetMapper::SetDataNanTransparent(bool transparent)
{
  if (transparent != this->DataNanTransparent)
  {
    this->DataNanTransparent = transparent;
    this->Modified();
  }
}

void vtkPlanetMapper::SetDataTransparentOutsideRange(bool transparent)
{
  if (transparent != this->DataTransparentOutsideRange)
  {
    this->DataTransparentOutsideRange = transparent;
    this->Modified();
  }
}

// Adding or removing the atmosphere changes the layer key: the shader is rebuilt.
void vtkPlanetMapper::SetAtmosphere(vtkPlanetAtmosphere* atmosphere)
{
  this->Atmosphere = atmosphere;
}

vtkPlanetAtmosphere* vtkPlanetMapper::GetAtmosphere() const
{
  return this->Atmosphere;
}

// The sun's index is in the layer key: the shader is rebuilt when it changes.
void vtkPlanetMapper::SetSunLight(vtkLight* light)
{
  if (this->SunLight != light)
  {
    this->SunLight = light;
    this->Modified();
  }
}

vtkLight* vtkPlanetMapper::GetSunLight() const
{
  return this->SunLight;
}

// The model is shader code: the layer key changes, the shader is rebuilt.
void vtkPlanetMapper::SetPhotometry(int model)
{
  this->Photometry = std::min<int>(LOMMEL_SEELIGER, std::max<int>(LAMBERT, model));
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::GetLayerKey() const
{
  return this->Shading->GetKey();
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::GetLayerUsed(int layer) const
{
  return this->Shading->GetLayerUsed(layer);
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::UpdateTangentAttributes(int mapped)
{
  if (mapped == this->MappedTangents)
  {
    return;
  }
  // Changing the mapping modifies the mapper: the VBOs are rebuilt once.
  this->RemoveVertexAttributeMapping("planetTangentMC");
  this->RemoveVertexAttributeMapping("planetBinormalMC");
  if (mapped > 0)
  {
    this->MapDataArrayToVertexAttribute("planetTangentMC", this->TangentArrayName,
                                        vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  if (mapped == 3)
  {
    this->MapDataArrayToVertexAttribute("planetBinormalMC", this->BinormalArrayName,
                                        vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  this->MappedTangents = mapped;
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::SetLayerTiles(int layer, vtkPlanetTileProvider* tiles)
{
  if (layer < 0 || layer >= NUMBER_OF_LAYERS || this->LayerTiles[layer] == tiles)
  {
    return;
  }
  this->LayerTiles[layer] = tiles;
  if (!tiles)
  {
    this->TileCaches[layer].reset(); // its loaders stop, its textures go
  }
  this->Modified();
}

vtkPlanetTileProvider* vtkPlanetMapper::GetLayerTiles(int layer) const
{
  return layer >= 0 && layer < NUMBER_OF_LAYERS ? this->LayerTiles[layer].Get() : nullptr;
}

void vtkPlanetMapper::PrepareTiles(vtkRenderer* ren)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  for (int layer = 0; layer < NUMBER_OF_LAYERS; ++layer)
  {
    this->ReadyTiles[layer] = false;
    if (!this->LayerTiles[layer])
    {
      continue;
    }
    if (!this->TileCaches[layer])
    {
      this->TileCaches[layer].reset(new planetshading::TileCache);
    }
    const std::size_t mebibyte = 1 << 20;
    this->TileCaches[layer]->Configure(this->LayerTiles[layer], planetshading::IsColourLayer(layer),
                                       this->TileCacheSize * mebibyte,
                                       this->TileMemorySize * mebibyte,
                                       this->TileUploadsPerRender, this->TileLoaderThreads,
                                       this->TileRetryInterval);
    this->ReadyTiles[layer] = this->TileCaches[layer]->BeginRender(window, this);
  }
}

void vtkPlanetMapper::FinishTiles()
{
  int wanted = 0, pending = 0;
  for (int layer = 0; layer < NUMBER_OF_LAYERS; ++layer)
  {
    if (this->ReadyTiles[layer])
    {
      this->TileCaches[layer]->EndRender();
      const planetshading::TileStatistics s = this->TileCaches[layer]->GetStatistics();
      wanted += s.Wanted;
      pending += s.Pending;
    }
  }
  // Progress while the view waits for tiles, and 1 once when it has them all.
  if (pending > 0 || this->TilesWerePending)
  {
    this->UpdateProgress(wanted > 0 ? 1.0 - static_cast<double>(pending) / wanted : 1.0);
  }
  this->TilesWerePending = pending > 0;
}

namespace
{
planetshading::TileStatistics Statistics(
  const std::unique_ptr<planetshading::TileCache>* caches, int layer)
{
  return layer >= 0 && layer < vtkPlanetMapper::NUMBER_OF_LAYERS && caches[layer]
    ? caches[layer]->GetStatistics()
    : planetshading::TileStatistics();
}
} // namespace

int vtkPlanetMapper::GetNumberOfResidentTiles(int layer) const
{
  return Statistics(this->TileCaches, layer).Resident;
}

int vtkPlanetMapper::GetNumberOfPendingTiles(int layer) const
{
  return Statistics(this->TileCaches, layer).Pending;
}

int vtkPlanetMapper::GetNumberOfFailedTiles(int layer) const
{
  return Statistics(this->TileCaches, layer).Failed;
}

int vtkPlanetMapper::GetNumberOfTileSlots(int layer) const
{
  return Statistics(this->TileCaches, layer).Slots;
}

long long vtkPlanetMapper::GetNumberOfTilesRead(int layer) const
{
  return Statistics(this->TileCaches, layer).Read;
}

long long vtkPlanetMapper::GetTileCacheBytes(int layer) const
{
  return static_cast<long long>(Statistics(this->TileCaches, layer).GPUBytes);
}

long long vtkPlanetMapper::GetTileMemoryBytes(int layer) const
{
  return static_cast<long long>(Statistics(this->TileCaches, layer).CPUBytes);
}

long long vtkPlanetMapper::GetPeakTileMemoryBytes(int layer) const
{
  return static_cast<long long>(Statistics(this->TileCaches, layer).PeakCPUBytes);
}

bool vtkPlanetMapper::GetTilesComplete() const
{
  for (int layer = 0; layer < NUMBER_OF_LAYERS; ++layer)
  {
    if (Statistics(this->TileCaches, layer).Pending > 0)
    {
      return false;
    }
  }
  return true;
}

void vtkPlanetMapper::WaitForTiles()
{
  for (const auto& cache : this->TileCaches)
  {
    if (cache)
    {
      cache->WaitForLoads();
    }
  }
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (const auto& cache : this->TileCaches)
  {
    if (cache)
    {
      cache->ReleaseGraphicsResources(window);
    }
  }
  this->Shading->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
std::vector<std::pair<vtkTexture*, std::string>> vtkPlanetMapper::GetTextures(vtkActor* actor)
{
  auto textures = this->Superclass::GetTextures(actor);
  this->Shading->FilterTextures(textures);
  return textures;
}

//------------------------------------------------------------------------------
double* vtkPlanetMapper::GetBounds()
{
  // The actor asks for the bounds before it renders: the one place where a
  // composite input, which would draw nothing and say nothing, is seen.
  this->ReportCompositeInput();
  return this->Superclass::GetBounds();
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::ReportCompositeInput()
{
  if (this->GetInput())
  {
    this->ReportedComposite = nullptr; // a vtkPolyData: the every-frame case costs nothing more
    return;
  }
  vtkAlgorithm* producer =
    this->GetNumberOfInputConnections(0) ? this->GetInputAlgorithm() : nullptr;
  if (producer)
  {
    producer->UpdateDataObject();
  }
  vtkCompositeDataSet* composite =
    vtkCompositeDataSet::SafeDownCast(producer ? this->GetInputDataObject(0, 0) : nullptr);
  if (!composite)
  {
    this->ReportedComposite = nullptr;
    return;
  }
  if (composite == this->ReportedComposite)
  {
    return; // once per input, not every frame
  }
  this->ReportedComposite = composite;
  vtkErrorMacro("vtkPlanetMapper draws one vtkPolyData, and its input is a "
                << composite->GetClassName() << " with " << composite->GetNumberOfPoints()
                << " points: nothing is drawn. Draw it with vtkCompositePlanetMapper, or merge "
                   "the blocks into one vtkPolyData first (vtkCompositeDataGeometryFilter).");
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->GetInput();
  std::vector<vtkPolyData*> meshes;
  double bounds[6];
  vtkMath::UninitializeBounds(bounds);
  if (input)
  {
    meshes.push_back(input);
    input->GetBounds(bounds);
  }
  this->PrepareTiles(ren);
  this->UpdateTangentAttributes(
    this->Shading->Update(this, this, act->GetProperty(), meshes, bounds, this));
  // The property loads and binds its own textures; the packs are ours.
  this->Shading->RenderPacks(ren);
  this->Superclass::RenderPiece(ren, act);
  this->Shading->PostRenderPacks(ren);
  this->FinishTiles();
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->CurrentInput;
  vtkSmartPointer<vtkPolyData> view = planetshading::LayerShading::BufferView(input);
  this->CurrentInput = view ? view.Get() : input;
  // The data layer maps the scalars with its copy of the lookup table.
  this->GetLookupTable(); // VTK's default table when none is set
  vtkScalarsToColors* table = this->LookupTable;
  this->LookupTable = this->Shading->DataLookupTable(this, table, this);
  this->Superclass::BuildBufferObjects(ren, act);
  this->LookupTable = table;
  this->CurrentInput = input;
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                              vtkActor* act)
{
  // The superclass also records this primitive's light complexity and count.
  const bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  const primitiveInfo& info = this->PrimitiveInfo[&cellBO];
  this->Shading->SetLights(info.LastLightComplexity, info.LastLightCount, this, ren, this);
  return this->Shading->NeedsRebuild(&cellBO, rebuild);
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
                                          vtkRenderer* ren, vtkActor* act)
{
  const primitiveInfo& info = this->PrimitiveInfo[this->LastBoundBO];
  this->Shading->SetLights(info.LastLightComplexity, info.LastLightCount, this, ren, this);
  this->Shading->ReplaceShaderValues(
    shaders, this->GetLayerFragmentCode(),
    [&](std::map<vtkShader::Type, vtkShader*>& s)
    { this->Superclass::ReplaceShaderValues(s, ren, act); },
    this);
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::GetLayerFragmentCode()
{
  return this->Shading->GetFragmentImplementation();
}

//------------------------------------------------------------------------------
std::size_t vtkPlanetMapper::GetNumberOfCachedPrograms() const
{
  return this->Shading->GetNumberOfCachedPrograms();
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  this->Shading->SetUniforms(cellBO.Program, this, ren, act);
  planetshading::SetVertexModelUniforms(cellBO.Program, this->VBOs);
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NightLightGain: " << this->NightLightGain << "\n";
  os << indent << "TwilightWidth: " << this->TwilightWidth << "\n";
  os << indent << "NormalMapStrength: " << this->NormalMapStrength << "\n";
  os << indent << "NormalMapGreenUp: " << (this->NormalMapGreenUp ? "On" : "Off") << "\n";
  const char* photometry[] = { "Lambert", "Lunar-Lambert", "Lommel-Seeliger" };
  os << indent << "Photometry: " << photometry[this->Photometry] << "\n";
  os << indent << "GlintColor: (" << this->GlintColor[0] << ", " << this->GlintColor[1] << ", "
     << this->GlintColor[2] << ")\n";
  os << indent << "GlintPower: " << this->GlintPower << "\n";
  os << indent << "GlintFromDayAlpha: " << (this->GlintFromDayAlpha ? "On" : "Off") << "\n";
  os << indent
     << "SphericalTextureCoordinates: " << (this->SphericalTextureCoordinates ? "On" : "Off")
     << "\n";
  os << indent << "SphericalLongitudeAtX: " << this->SphericalLongitudeAtX << "\n";
  os << indent << "CloudShadowStrength: " << this->CloudShadowStrength << "\n";
  os << indent << "CloudHeight: " << this->CloudHeight << "\n";
  os << indent << "PlanetRadius: " << this->PlanetRadius << "\n";
  os << indent
     << "TangentArrayName: " << (this->TangentArrayName ? this->TangentArrayName : "(none)")
     << "\n";
  os << indent
     << "BinormalArrayName: " << (this->BinormalArrayName ? this->BinormalArrayName : "(none)")
     << "\n";
  os << indent << "PackLayers: " << (this->PackLayers ? "On" : "Off") << "\n";
  const char* data[] = { "below the clouds", "above the clouds", "multiplies the day colour" };
  os << indent << "DataLayerMode: " << data[this->DataLayerMode] << "\n";
  os << indent << "DataOpacity: " << this->DataOpacity << "\n";
  os << indent << "DataNanTransparent: " << (this->DataNanTransparent ? "On" : "Off") << "\n";
  os << indent
     << "DataTransparentOutsideRange: " << (this->DataTransparentOutsideRange ? "On" : "Off")
     << "\n";
  os << indent << "SunLight: " << this->SunLight.GetPointer() << "\n";
  os << indent << "Atmosphere: " << (this->Atmosphere ? "" : "(none)") << "\n";
  if (this->Atmosphere)
  {
    this->Atmosphere->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "LayerKey: " << this->GetLayerKey() << "\n";
}
