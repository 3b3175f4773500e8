#include "vtkPlanetShaderComposer.h"

#include "vtkObjectFactory.h"

// GLSL snippets from shaders/*.glsl, embedded at build time.
#include "planet_aerial_perspective.h"
#include "planet_atmosphere.h"
#include "planet_atmosphere_tables.h"
#include "planet_cloud_shadows.h"
#include "planet_clouds.h"
#include "planet_data.h"
#include "planet_day.h"
#include "planet_glint.h"
#include "planet_light_directional.h"
#include "planet_light_headlight.h"
#include "planet_light_positional.h"
#include "planet_lighting.h"
#include "planet_model_position.h"
#include "planet_night.h"
#include "planet_normal_map.h"
#include "planet_normal_map_spherical.h"
#include "planet_overlay.h"
#include "planet_photometry.h"
#include "planet_shading_geometric.h"
#include "planet_sky.h"
#include "planet_texcoords.h"
#include "planet_tiles.h"

#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkPlanetShaderComposer);

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::Section(const char* snippet, const char* name, int light)
{
  const std::string text(snippet);
  const std::string marker = std::string("//@section ") + name + "\n";
  std::size_t begin = text.find(marker);
  if (begin == std::string::npos)
  {
    return std::string();
  }
  begin += marker.size();
  std::size_t end = text.find("//@section ", begin);
  std::string body = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  if (light >= 0)
  {
    const std::string index = std::to_string(light);
    for (std::size_t at = body.find("@N@"); at != std::string::npos; at = body.find("@N@", at))
    {
      body.replace(at, 3, index);
      at += index.size();
    }
  }
  return body;
}

//------------------------------------------------------------------------------
namespace
{
// vtkPlanetMapper's layers' samplers, in its layer order.
const char* const LayerSamplers[] = { "planetDay", "planetNight", "planetClouds",
                                      "planetCloudMask", "planetNormal", "planetSpecularMask" };
const char* const LayerKeys[] = { "day", "night", "clouds", "cloud mask", "normal map", "water" };
constexpr int LayerCount = 6;

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to)
{
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
  {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}
} // namespace

std::string vtkPlanetShaderComposer::GetTiledPrefix(int layer)
{
  return layer >= 0 && layer < LayerCount ? std::string(LayerSamplers[layer]) + "Tiles" : "";
}

std::string vtkPlanetShaderComposer::GetFragmentExtensions() const
{
  return this->TiledLayers ? Section(planet_tiles, "FSExtensions") : std::string();
}

int vtkPlanetShaderComposer::ShadowDensityLayer() const
{
  return this->CloudMaskLayer ? 3 : 2; // CLOUD_MASK, else CLOUDS
}

std::string vtkPlanetShaderComposer::ReadTiles(std::string code) const
{
  // Every layer reads its texture as texture(<sampler>, uv): a tiled layer's
  // sampler is not declared, and its virtual texture takes the same uv.
  for (int layer = 0; layer < LayerCount; ++layer)
  {
    if (this->Tiled(layer))
    {
      code = ReplaceAll(code, std::string("texture(") + LayerSamplers[layer] + ", ",
                        GetTiledPrefix(layer) + "Texture(");
    }
  }
  return code;
}

//------------------------------------------------------------------------------
const char* vtkPlanetShaderComposer::LightSnippet() const
{
  switch (this->LightComplexity)
  {
    case 1:
      return planet_light_headlight;
    case 2:
      return planet_light_directional;
    default:
      return planet_light_positional;
  }
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::PerLight(const char* snippet, const char* section) const
{
  std::string code;
  for (int i = 0; i < this->LightsInCode(); ++i)
  {
    code += this->Lights(i) ? Section(snippet, section, i) : std::string();
  }
  return code;
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::PerLightShade(int light) const
{
  switch (this->LightsInCode() > 0 ? this->Photometry : LAMBERT)
  {
    case LUNAR_LAMBERT:
      return Section(planet_photometry, "FSPerLightShadeLunarLambert", light);
    case LOMMEL_SEELIGER:
      return Section(planet_photometry, "FSPerLightShadeLommelSeeliger", light);
    default:
      return Section(planet_lighting, "FSPerLightShade", light);
  }
}

//------------------------------------------------------------------------------
const char* vtkPlanetShaderComposer::ShadowSection(int light) const
{
  if (this->ShadowsInNightRead())
  {
    return light == this->Sun() ? "FSPerLightShadowFromNight" : "FSPerLightShadowFromNightAlpha";
  }
  if (this->Tiled(this->ShadowDensityLayer()))
  {
    return "FSPerLightShadowFromTiles";
  }
  return this->ShadowDensityMap ? "FSPerLightShadowFromMap"
    : this->CloudMaskLayer      ? "FSPerLightShadowFromMask"
                                : "FSPerLightShadowFromClouds";
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetVertexDeclarations() const
{
  std::string code;
  if (this->UsesModelPosition() || this->UsesCloudShadows())
  {
    code += Section(planet_model_position, "VSDecModel");
  }
  if (this->UsesModelPosition())
  {
    code += Section(planet_model_position, "VSDec");
  }
  if (this->UsesVertexLights())
  {
    code += this->PerLight(this->LightSnippet(), "VSPerLightDec");
  }
  if (this->UsesTangentFrames())
  {
    code += Section(planet_normal_map, "VSDec") +
      Section(planet_normal_map,
              this->TangentsWithHandedness ? "VSDecHandedness" : "VSDecBinormal") +
      this->PerLight(planet_normal_map, "VSPerLightDec");
  }
  if (this->UsesCloudShadows())
  {
    code += Section(planet_cloud_shadows, "VSDec") +
      this->PerLight(planet_cloud_shadows, "VSPerLightDec");
  }
  return code;
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetVertexImplementation() const
{
  std::string code;
  if (this->UsesModelPosition())
  {
    code += Section(planet_model_position, "VSImpl");
  }
  if (this->UsesVertexLights())
  {
    code += this->PerLight(this->LightSnippet(), "VSPerLight");
  }
  if (this->UsesTangentFrames())
  {
    code += Section(planet_normal_map, "VSImpl") +
      Section(planet_normal_map,
              this->TangentsWithHandedness ? "VSImplHandedness" : "VSImplBinormal") +
      Section(planet_normal_map, "VSImplTransform") +
      this->PerLight(planet_normal_map, "VSPerLightTransform");
  }
  if (this->UsesCloudShadows())
  {
    code += this->PerLight(planet_cloud_shadows, "VSPerLight");
  }
  return code;
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetFragmentDeclarations() const
{
  std::string code = "// PlanetShading layers: " + this->GetKey() + "\n";
  code += Section(planet_lighting, "FSDec");
  if (this->DecodesDay() || this->DecodesNight() || this->DecodesClouds() || this->DataLayer)
  {
    code += Section(planet_lighting, "FSDecSRGBToLinear");
  }
  if (this->TiledLayers)
  {
    code += Section(planet_tiles, "FSDec");
    for (int layer = 0; layer < LayerCount; ++layer)
    {
      if (this->Tiled(layer))
      {
        code += ReplaceAll(Section(planet_tiles, "FSDecLayer"), "@T@", GetTiledPrefix(layer));
      }
    }
  }
  if (this->DataLayer)
  {
    code += Section(planet_data, "FSDec");
  }
  if (this->NightLayer)
  {
    code += Section(planet_night, "FSDec");
  }
  if (this->ReadsDayNightTogether())
  {
    code += Section(planet_day, "FSDecDayNight");
  }
  if (this->UsesModelPosition())
  {
    code += Section(planet_model_position, "FSDec");
  }
  if (this->SphericalTextureCoordinates && this->ShiftedLongitude && this->ReadsTextures())
  {
    code += Section(planet_texcoords, "FSDecShifted");
  }
  if (this->UsesPhotometry())
  {
    code += Section(planet_photometry, "FSDec");
  }
  if (this->UsesAtmosphere())
  {
    code += GetAtmosphereDeclarations(this->AtmosphereTables);
  }
  if (this->UsesGlint())
  {
    code += Section(planet_glint, "FSDec");
  }
  if (this->UsesCloudShadows())
  {
    const bool tiled = this->Tiled(this->ShadowDensityLayer());
    const char* density = this->ShadowsInNightRead()   ? nullptr // read in place
      : tiled && this->CloudMaskLayer                  ? "FSDensityTiledMask"
      : tiled && this->CloudDensitySource == DENSITY_FROM_ALPHA ? "FSDensityTiledAlpha"
      : tiled                                          ? "FSDensityTiledLuminance"
      : this->ShadowDensityMap                         ? "FSDensityMap"
      : this->CloudMaskLayer                           ? "FSDensityMask"
      : this->CloudDensitySource == DENSITY_FROM_ALPHA ? "FSDensityAlpha"
      : this->DecodesClouds()                          ? "FSDensityLuminanceUndecoded"
                                                       : "FSDensityLuminance";
    code += Section(planet_cloud_shadows, "FSDec") +
      (density ? ReplaceAll(Section(planet_cloud_shadows, density), "@T@",
                            GetTiledPrefix(this->ShadowDensityLayer()))
               : std::string()) +
      this->PerLight(planet_cloud_shadows, "FSPerLightDec");
  }
  if (this->UsesTangentFrames())
  {
    code +=
      Section(planet_normal_map, "FSDec") + this->PerLight(planet_normal_map, "FSPerLightDec");
  }
  else if (this->UsesNormalMap())
  {
    code += Section(planet_normal_map_spherical, "FSDec");
  }
  return this->ReadTiles(code);
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetFragmentImplementation() const
{
  const char* shading = this->UsesTangentFrames() ? planet_normal_map
    : this->UsesNormalMap()                       ? planet_normal_map_spherical
                                                  : planet_shading_geometric;
  std::string code;
  if (this->DataLayer)
  {
    code += Section(planet_data, "FSTake"); // before anything reads VTK's material colours
  }
  if (this->ReadsTextures())
  {
    code += Section(planet_texcoords,
                    !this->SphericalTextureCoordinates ? "FSMesh"
                      : this->ShiftedLongitude         ? "FSSphericalShifted"
                                                       : "FSSpherical");
    if (this->SphericalTextureCoordinates && this->TiledLayers)
    {
      code += Section(planet_texcoords, "FSSphericalRefined");
    }
  }
  code += Section(planet_lighting, this->LightsInCode() ? "FSNormal" : "FSNoNormal") +
    Section(planet_lighting, this->LightsInCode() ? "FSEye" : "FSNoEye") +
    Section(planet_lighting, "FSImpl") + Section(shading, "FSImpl");
  if (this->CloudLayer)
  {
    code += Section(planet_clouds, "FSImpl");
  }
  if (this->UsesGlint())
  {
    code += Section(planet_glint, "FSImpl");
  }
  if (this->LightsInCode() == 0)
  {
    code += Section(planet_lighting, "FSUnlit");
    if (this->CloudLayer)
    {
      code += Section(planet_clouds, "FSUnlit");
    }
  }
  for (int i = 0; i < this->LightsInCode(); ++i)
  {
    if (!this->Lights(i))
    {
      continue;
    }
    code += Section(this->LightSnippet(), "FSPerLight", i) + Section(shading, "FSPerLight", i);
    if (i == this->Sun() && this->UsesAtmosphere())
    {
      code += Section(planet_aerial_perspective, "FSSunThroughAir", i); // the sun
    }
    if (this->UsesCloudShadows())
    {
      code += Section(planet_cloud_shadows, this->ShadowSection(i), i);
    }
    code += this->PerLightShade(i) + Section(planet_lighting, "FSPerLightSunFacing", i);
    if (this->UsesGlint())
    {
      code += Section(planet_glint, "FSPerLight", i); // shadowed by clouds too
    }
    if (this->UsesCloudShadows())
    {
      code += Section(planet_cloud_shadows, "FSPerLightRestore", i);
    }
    if (this->CloudLayer)
    {
      code += Section(planet_clouds, "FSPerLight", i);
    }
  }
  if (this->UsesAtmosphere() && this->AtmosphereTables)
  {
    code += Section(planet_atmosphere_tables, "FSSkyLight");
    if (this->CloudLayer)
    {
      code += Section(planet_atmosphere_tables, "FSSkyLightClouds");
    }
  }
  const bool waterInDay = this->UsesGlint() && !this->SpecularMaskLayer;
  const bool dayNight = this->ReadsDayNightTogether();
  if (dayNight)
  {
    code += Section(planet_day, "FSImplDayNight") +
      (waterInDay ? Section(planet_day, "FSWaterFromDayNight") : std::string());
  }
  else
  {
    code += !this->DayLayer ? Section(planet_lighting, "FSDefaultAlbedo")
      : waterInDay          ? Section(planet_day, "FSImplWithWater")
                            : Section(planet_day, "FSImpl");
  }
  if (this->DecodesDay())
  {
    code += Section(planet_day, "FSDecode");
  }
  if (this->DataLayer == DATA_BELOW_CLOUDS)
  {
    code += Section(planet_data, "FSBelowClouds");
  }
  code += Section(planet_lighting, this->LightsInCode() ? "FSSurface" : "FSSurfaceUnlit");
  if (this->UsesGlint())
  {
    code += (waterInDay ? std::string() : Section(planet_glint, "FSMask")) +
      Section(planet_glint, "FSComposite");
  }
  if (this->NightLayer)
  {
    code += Section(planet_night, "FSImpl") +
      Section(planet_night,
              dayNight                       ? "FSReadWithDay"
                : this->ShadowsInNightRead() ? "FSReadWithShadow"
                                             : "FSRead");
    if (this->DecodesNight())
    {
      code += Section(planet_night, "FSDecode");
    }
    code += Section(planet_night, "FSComposite");
  }
  if (this->CloudLayer)
  {
    code += Section(planet_clouds, "FSRead");
    if (this->DecodesClouds())
    {
      code += Section(planet_clouds, "FSDecode");
    }
    const char* density = this->CloudMaskLayer         ? "FSDensityMask"
      : this->CloudDensitySource == DENSITY_FROM_ALPHA ? "FSDensityAlpha"
                                                       : "FSDensityLuminance";
    code += Section(planet_clouds, density) + Section(planet_clouds, "FSComposite");
  }
  if (this->DataLayer == DATA_ABOVE_CLOUDS)
  {
    code += Section(planet_data, "FSAboveClouds");
  }
  if (this->UsesAtmosphere())
  {
    code += Section(planet_aerial_perspective, "FSComposite");
  }
  code += Section(planet_lighting, "FSOutput");
  return this->ReadTiles(code);
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetKey() const
{
  std::ostringstream key;
  const char* sep = "";
  auto add = [&](bool on, const char* name)
  {
    if (on)
    {
      key << sep << name;
      sep = "+";
    }
  };
  // "~" marks a layer whose sRGB values the shader decodes.
  add(this->DayLayer, this->DecodesDay() ? "day~" : "day");
  add(this->NightLayer,
      this->DecodesNight()              ? "night~"
        : this->ReadsDayNightTogether() ? "night(day's read)"
                                        : "night");
  add(this->CloudLayer,
      this->CloudMaskLayer                               ? "clouds(mask)"
        : this->CloudDensitySource == DENSITY_FROM_ALPHA ? "clouds(alpha)"
                                                         : "clouds(luminance)");
  if (this->DecodesClouds())
  {
    key << "~";
  }
  add(this->UsesNormalMap(),
      this->SphericalTextureCoordinates ? "normalmap(sphere)"
        : this->TangentsWithHandedness  ? "normalmap(T4)"
                                        : "normalmap(T3+B)");
  add(this->UsesGlint(), this->SpecularMaskLayer ? "glint(mask)" : "glint(day alpha)");
  add(this->DataLayer != NO_DATA_LAYER,
    this->DataLayer == DATA_BELOW_CLOUDS ? "data(below clouds)" : "data(above clouds)");
  if (*sep == '\0')
  {
    key << "colour only";
  }
  key << "|lights " << this->LightComplexity << "x" << this->LightsInCode();
  if (this->OnlyLight >= 0 && this->LightsInCode() > 0)
  {
    key << "|sun light " << this->OnlyLight;
  }
  if (this->UsesPhotometry())
  {
    key << (this->Photometry == LUNAR_LAMBERT ? "|lunar-lambert" : "|lommel-seeliger");
  }
  if (this->UsesCloudShadows())
  {
    key << (this->ShadowsInNightRead() ? "|cloud shadows(night alpha)"
              : this->ShadowDensityMap ? "|cloud shadows(map)"
                                       : "|cloud shadows");
  }
  if (this->SphericalTextureCoordinates && this->ReadsTextures())
  {
    key << (this->ShiftedLongitude ? "|spherical uv(turned)" : "|spherical uv");
  }
  if (this->UsesAtmosphere())
  {
    key << (this->AtmosphereTables ? "|atmosphere(tables)" : "|atmosphere");
  }
  const char* tiledSep = "|tiled(";
  for (int layer = 0; layer < LayerCount; ++layer)
  {
    if (this->Tiled(layer))
    {
      key << tiledSep << LayerKeys[layer];
      tiledSep = "+";
    }
  }
  key << (this->TiledLayers ? ")" : "");
  return key.str();
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetSkyVertexDeclarations()
{
  return Section(planet_model_position, "VSDecModel") + Section(planet_model_position, "VSDec");
}

std::string vtkPlanetShaderComposer::GetSkyVertexImplementation()
{
  return Section(planet_model_position, "VSImpl");
}

std::string vtkPlanetShaderComposer::GetAtmosphereDeclarations(bool tables)
{
  return Section(planet_atmosphere, "FSDec") +
    (tables ? Section(planet_atmosphere_tables, "FSDec") : Section(planet_atmosphere, "FSDecSingle"));
}

std::string vtkPlanetShaderComposer::GetSkyFragmentDeclarations(bool tables)
{
  return "// PlanetShading sky shell\n" + Section(planet_lighting, "FSDec") +
    Section(planet_model_position, "FSDec") + GetAtmosphereDeclarations(tables) +
    Section(planet_sky, "FSDec");
}

std::string vtkPlanetShaderComposer::GetSkyFragmentImplementation()
{
  return Section(planet_sky, "FSImpl");
}

//------------------------------------------------------------------------------
std::string vtkPlanetShaderComposer::GetOverlayVertexDeclarations(bool lit, bool air)
{
  return lit || air ? GetSkyVertexDeclarations() : std::string();
}

std::string vtkPlanetShaderComposer::GetOverlayVertexImplementation(bool lit, bool air)
{
  return lit || air ? GetSkyVertexImplementation() : std::string();
}

std::string vtkPlanetShaderComposer::GetOverlayFragmentDeclarations(bool lit, bool air, bool tables)
{
  if (!lit && !air)
  {
    return std::string();
  }
  std::string code = "// PlanetShading overlay lines\n" + Section(planet_lighting, "FSDec") +
    Section(planet_lighting, "FSDecSRGBToLinear") + Section(planet_model_position, "FSDec") +
    Section(planet_overlay, "FSDec");
  if (air)
  {
    code += GetAtmosphereDeclarations(tables);
  }
  if (lit)
  {
    code += Section(planet_overlay, "FSDecLit");
  }
  return code;
}

std::string vtkPlanetShaderComposer::GetOverlayFragmentImplementation(bool lit, bool air)
{
  if (!lit && !air)
  {
    return std::string();
  }
  std::string code = Section(planet_overlay, "FSImpl");
  if (lit)
  {
    code += Section(planet_overlay, "FSImplLit");
    if (air)
    {
      code += Section(planet_overlay, "FSImplSunThroughAir");
    }
    code += Section(planet_overlay, "FSImplLitApply");
  }
  if (air)
  {
    code += Section(planet_overlay, "FSImplAir") +
      Section(planet_overlay, lit ? "FSImplAirLit" : "FSImplAirUnlit");
  }
  return code + Section(planet_overlay, "FSOutput");
}

//------------------------------------------------------------------------------
void vtkPlanetShaderComposer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Key: " << this->GetKey() << "\n";
}
