#include "vtkPlanetMapper.h"

#include "PlanetAtmosphereUniforms.h"
#include "PlanetLayerPack.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetShaderComposer.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPlanetMapper);

namespace
{
const char* const kTextureNames[vtkPlanetMapper::NUMBER_OF_LAYERS] = {
  "planetDay",       "planetNight",  "planetClouds",
  "planetCloudMask", "planetNormal", "planetSpecularMask"
};

bool IsColourLayer(int layer)
{
  return layer == vtkPlanetMapper::DAY || layer == vtkPlanetMapper::NIGHT ||
    layer == vtkPlanetMapper::CLOUDS;
}

/// Whether VTK can upload the texture: an image with scalars and pixels.
bool HasImage(vtkTexture* texture)
{
  vtkImageData* image = texture->GetInput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  return scalars && scalars->GetNumberOfTuples() > 0;
}

/// VTK's shader cache completes the sources (version, precision and output
/// declarations at //VTK::System::Dec) just before it compiles them; this
/// exposes that step, so that a check compiles exactly what VTK will.
class ShaderSourceCompleter : public vtkOpenGLShaderCache
{
public:
  static ShaderSourceCompleter* New();
  vtkTypeMacro(ShaderSourceCompleter, vtkOpenGLShaderCache);
  void Complete(std::string& vs, std::string& fs, std::string& gs)
  {
    this->ReplaceShaderValues(vs, fs, gs);
  }
};
vtkStandardNewMacro(ShaderSourceCompleter);

/// Substitutes a tag and reports the failure instead of dropping the code.
bool Insert(vtkShader* shader, const char* tag, const std::string& code, bool keepTag,
            const std::string& layers, vtkObject* reporter)
{
  std::string source = shader->GetSource();
  const std::string replacement = keepTag ? code + "\n" + tag : code;
  if (!vtkShaderProgram::Substitute(source, tag, replacement, false))
  {
    vtkErrorWithObjectMacro(reporter,
                            "The "
                              << (shader->GetType() == vtkShader::Vertex ? "vertex" : "fragment")
                              << " shader has no " << tag << " tag: cannot add the code of layers "
                              << layers << ".");
    return false;
  }
  shader->SetSource(source);
  return true;
}
/// The source lines a GLSL compiler log points at ("0:LINE(COL): ..."), quoted.
std::string QuoteErrorLines(const std::string& source, const std::string& log)
{
  std::vector<std::string> lines;
  std::istringstream in(source);
  for (std::string line; std::getline(in, line);)
  {
    lines.push_back(line);
  }
  std::ostringstream quoted;
  std::istringstream errors(log);
  for (std::string e; std::getline(errors, e);)
  {
    unsigned long n = 0;
    if (std::sscanf(e.c_str(), "%*d:%lu(", &n) == 1 && n >= 1 && n <= lines.size())
    {
      quoted << "  line " << n << ": " << lines[n - 1] << "\n";
    }
  }
  return quoted.str();
}
} // namespace

struct vtkPlanetMapper::Packs
{
  planetshading::LayerPack Day, Clouds;
};

//------------------------------------------------------------------------------
vtkPlanetMapper::vtkPlanetMapper()
  : Packed(new Packs)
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
void vtkPlanetMapper::SetLayerTexture(vtkProperty* property, int layer, vtkTexture* texture)
{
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
  texture->SetUseSRGBColorSpace(IsColourLayer(layer));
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

// Adding or removing the atmosphere changes the layer key: the shader is rebuilt.
void vtkPlanetMapper::SetAtmosphere(vtkPlanetAtmosphere* atmosphere)
{
  this->Atmosphere = atmosphere;
}

vtkPlanetAtmosphere* vtkPlanetMapper::GetAtmosphere() const
{
  return this->Atmosphere;
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::CheckAtmosphereRadius()
{
  vtkPolyData* input = this->GetInput();
  if (!this->Atmosphere || !input || input->GetNumberOfPoints() == 0)
  {
    return std::string();
  }
  double b[6];
  input->GetBounds(b);
  const double radius = 0.5 * std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  const double expected = this->Atmosphere->GetModelRadius();
  if (std::abs(radius / expected - 1.0) <= 0.02)
  {
    return std::string();
  }
  std::ostringstream warning;
  warning << "The mesh's radius (" << radius << ", half its largest extent) is not the "
          << "atmosphere's ModelRadius (" << expected << "): the air is drawn for a planet of "
          << "radius " << expected << ". Call SetModelRadius(" << radius
          << ") on the vtkPlanetAtmosphere.";
  return warning.str();
}

// The model is shader code: the layer key changes, the shader is rebuilt.
void vtkPlanetMapper::SetPhotometry(int model)
{
  this->Photometry = std::min<int>(LOMMEL_SEELIGER, std::max<int>(LAMBERT, model));
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::GetLayerKey() const
{
  return this->Composer->GetKey();
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::GetLayerUsed(int layer) const
{
  return layer >= 0 && layer < NUMBER_OF_LAYERS && this->LayerUsed[layer];
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::HasTextureCoordinates(std::string& why)
{
  vtkPolyData* input = this->GetInput();
  vtkDataArray* tcoords = input ? input->GetPointData()->GetTCoords() : nullptr;
  const int components = tcoords ? tcoords->GetNumberOfComponents() : 0;
  if (components == 2 || components == 3)
  {
    return true;
  }
  why = tcoords ? "the mesh's point texture coordinates have " + std::to_string(components) +
      " component(s), not 2 or 3"
                : std::string("the mesh has no point texture coordinates");
  return false;
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::UsedLayerNames() const
{
  std::string names;
  for (int layer = 0; layer < NUMBER_OF_LAYERS; ++layer)
  {
    if (this->LayerUsed[layer])
    {
      names += (names.empty() ? "\"" : ", \"") + std::string(kTextureNames[layer]) + "\"";
    }
  }
  return names;
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::HasTangentFrames(std::string& why, bool& withHandedness)
{
  vtkPolyData* input = this->GetInput();
  vtkPointData* pd = input ? input->GetPointData() : nullptr;
  vtkDataArray* tangents =
    pd && this->TangentArrayName ? pd->GetArray(this->TangentArrayName) : nullptr;
  if (!pd || !pd->GetNormals())
  {
    why = "the mesh has no point normals";
    return false;
  }
  if (!tangents ||
      (tangents->GetNumberOfComponents() != 3 && tangents->GetNumberOfComponents() != 4))
  {
    why = std::string("the mesh has no 3- or 4-component point array \"") +
      (this->TangentArrayName ? this->TangentArrayName : "") + "\"";
    return false;
  }
  withHandedness = tangents->GetNumberOfComponents() == 4;
  vtkDataArray* binormals =
    this->BinormalArrayName ? pd->GetArray(this->BinormalArrayName) : nullptr;
  if (!withHandedness && (!binormals || binormals->GetNumberOfComponents() != 3))
  {
    why = std::string("3-component tangents need a 3-component point array \"") +
      (this->BinormalArrayName ? this->BinormalArrayName : "") + "\" (or use 4-component tangents)";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::UpdateTangentAttributes(bool wanted, bool withHandedness)
{
  const int mapped = wanted ? (withHandedness ? 4 : 3) : 0;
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
void vtkPlanetMapper::UpdateLayers(vtkActor* act)
{
  vtkProperty* prop = act->GetProperty();
  vtkTexture* textures[NUMBER_OF_LAYERS];
  std::string warning;
  for (int layer = 0; layer < NUMBER_OF_LAYERS; ++layer)
  {
    textures[layer] = prop->GetTexture(kTextureNames[layer]);
    if (textures[layer] && textures[layer]->GetNumberOfInputConnections(0) > 0)
    {
      textures[layer]->GetInputAlgorithm()->Update(); // its image, before it is looked at
    }
    this->LayerUsed[layer] = textures[layer] != nullptr;
    if (textures[layer] && !HasImage(textures[layer]))
    {
      // VTK has reported it and uploaded nothing: sampling it would read black.
      warning = std::string("The layer \"") + kTextureNames[layer] +
        "\" is ignored: its texture has no image (no input, no scalars or no pixels).";
      this->LayerUsed[layer] = false;
      textures[layer] = nullptr;
    }
    if (textures[layer])
    {
      // vtkSetMacro: modifies the texture only when the value changes.
      textures[layer]->SetUseSRGBColorSpace(IsColourLayer(layer));
      // VTK maps non-8-bit images through a lookup table (false colours) unless
      // told that the scalars are the colours.
      vtkImageData* image = textures[layer]->GetInput();
      vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
      if (scalars && scalars->GetDataType() != VTK_UNSIGNED_CHAR)
      {
        textures[layer]->SetColorModeToDirectScalars();
      }
    }
  }

  std::string why;
  if (std::any_of(this->LayerUsed, this->LayerUsed + NUMBER_OF_LAYERS, [](bool b) { return b; }) &&
      !this->SphericalTextureCoordinates && !this->HasTextureCoordinates(why))
  {
    warning = "The planet layers (" + this->UsedLayerNames() + ") are ignored because " + why +
      ": drawing with the property's colour. Give the mesh 2-component texture coordinates "
      "(vtkTexturedSphereSource, vtkTextureMapToSphere).";
    std::fill(this->LayerUsed, this->LayerUsed + NUMBER_OF_LAYERS, false);
  }
  if (this->LayerUsed[CLOUD_MASK] && !this->LayerUsed[CLOUDS])
  {
    warning = "A cloud density mask (\"planetCloudMask\") without a cloud texture "
              "(\"planetClouds\") is ignored.";
    this->LayerUsed[CLOUD_MASK] = false;
  }
  bool waterInDayAlpha = false;
  if (this->GlintFromDayAlpha && this->LayerUsed[DAY] && !this->LayerUsed[SPECULAR_MASK])
  {
    waterInDayAlpha = textures[DAY]->GetInput()->GetNumberOfScalarComponents() == 4;
    if (!waterInDayAlpha)
    {
      warning = "GlintFromDayAlpha is on, but the day image has " +
        std::to_string(textures[DAY]->GetInput()->GetNumberOfScalarComponents()) +
        " components, no alpha: no ocean glint.";
    }
  }
  bool withHandedness = false;
  if (this->LayerUsed[NORMAL_MAP] && !this->SphericalTextureCoordinates &&
      !this->HasTangentFrames(why, withHandedness))
  {
    warning = "The normal map (\"planetNormal\") is ignored because " + why +
      ": the vertex normal is used. Run vtkTangentSpaceFilter on the mesh first.";
    this->LayerUsed[NORMAL_MAP] = false;
  }
  const std::string radiusWarning = this->CheckAtmosphereRadius();
  if (!radiusWarning.empty())
  {
    warning = radiusWarning;
  }
  if (!warning.empty() && warning != this->LastWarning)
  {
    vtkWarningMacro(<< warning);
  }
  this->LastWarning = warning;
  // On spherical coordinates the normal map uses the sphere's own frame.
  this->UpdateTangentAttributes(this->LayerUsed[NORMAL_MAP] && !this->SphericalTextureCoordinates,
                                withHandedness);

  this->UpdatePacks(textures);
  if (this->PackedDay)
  {
    waterInDayAlpha = true; // the water mask now rides in the day texture's alpha
  }
  int cloudDensity = vtkPlanetShaderComposer::DENSITY_FROM_LUMINANCE;
  if (this->LayerUsed[CLOUDS] && !this->LayerUsed[CLOUD_MASK])
  {
    vtkImageData* image = textures[CLOUDS]->GetInput();
    if (image && image->GetNumberOfScalarComponents() == 4)
    {
      cloudDensity = vtkPlanetShaderComposer::DENSITY_FROM_ALPHA;
    }
  }
  // OpenGL's sRGB formats are 8-bit only: other colour images reach the
  // shader undecoded, and the shader decodes them.
  auto undecoded = [&](int layer)
  {
    vtkImageData* image = this->LayerUsed[layer] ? textures[layer]->GetInput() : nullptr;
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    return scalars && scalars->GetDataType() != VTK_UNSIGNED_CHAR;
  };
  vtkPlanetShaderComposer* c = this->Composer;
  c->SetDecodeDayInShader(undecoded(DAY));
  c->SetDecodeNightInShader(undecoded(NIGHT));
  c->SetDecodeCloudsInShader(undecoded(CLOUDS));
  c->SetDayLayer(this->LayerUsed[DAY]);
  c->SetNightLayer(this->LayerUsed[NIGHT]);
  c->SetCloudLayer(this->LayerUsed[CLOUDS]);
  c->SetCloudMaskLayer(this->LayerUsed[CLOUD_MASK] && !this->PackedClouds);
  c->SetNormalMapLayer(this->LayerUsed[NORMAL_MAP]);
  c->SetSpecularMaskLayer(this->LayerUsed[SPECULAR_MASK] && !this->PackedDay);
  c->SetGlintFromDayAlpha(waterInDayAlpha);
  c->SetTangentsWithHandedness(withHandedness);
  c->SetCloudDensitySource(this->PackedClouds ? vtkPlanetShaderComposer::DENSITY_FROM_ALPHA
                                              : cloudDensity);
  c->SetPhotometry(this->Photometry);
  c->SetCloudShadows(this->CloudShadowStrength > 0.0); // off: no code at all
  c->SetSphericalTextureCoordinates(this->SphericalTextureCoordinates);
  c->SetAtmosphere(this->Atmosphere != nullptr);
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::UpdatePacks(vtkTexture* textures[])
{
  std::string why;
  const bool day = this->PackLayers && this->LayerUsed[DAY] && this->LayerUsed[SPECULAR_MASK];
  this->PackedDay =
    day ? this->Packed->Day.Update(textures[DAY], textures[SPECULAR_MASK], why) : nullptr;
  const bool clouds = this->PackLayers && this->LayerUsed[CLOUDS] && this->LayerUsed[CLOUD_MASK];
  this->PackedClouds =
    clouds ? this->Packed->Clouds.Update(textures[CLOUDS], textures[CLOUD_MASK], why) : nullptr;
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Packed->Day.ReleaseGraphicsResources(window);
  this->Packed->Clouds.ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
std::vector<std::pair<vtkTexture*, std::string>> vtkPlanetMapper::GetTextures(vtkActor* actor)
{
  // VTK 9.1's shader code crashes on a texture it could not load: such a
  // layer is ignored (UpdateLayers says so), and VTK does not see it either.
  auto textures = this->Superclass::GetTextures(actor);
  textures.erase(std::remove_if(textures.begin(), textures.end(),
                                [](const std::pair<vtkTexture*, std::string>& t)
                                {
                                  return std::find(std::begin(kTextureNames),
                                                   std::end(kTextureNames),
                                                   t.second) != std::end(kTextureNames) &&
                                    !HasImage(t.first);
                                }),
                 textures.end());
  // Packed masks: the pack takes the colour layer's place, the mask leaves.
  auto swap = [&textures](vtkTexture* pack, const char* colour, const char* mask)
  {
    if (!pack)
    {
      return;
    }
    for (auto& t : textures)
    {
      t.first = t.second == colour ? pack : t.first;
    }
    textures.erase(std::remove_if(textures.begin(), textures.end(),
                                  [mask](const std::pair<vtkTexture*, std::string>& t)
                                  { return t.second == mask; }),
                   textures.end());
  };
  swap(this->PackedDay, kTextureNames[DAY], kTextureNames[SPECULAR_MASK]);
  swap(this->PackedClouds, kTextureNames[CLOUDS], kTextureNames[CLOUD_MASK]);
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
                << " points: nothing is drawn. Merge the blocks into one vtkPolyData first "
                   "(vtkCompositeDataGeometryFilter).");
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  this->UpdateLayers(act);
  // The property loads and binds its own textures; the packs are ours.
  vtkTexture* packs[2] = { this->PackedDay, this->PackedClouds };
  for (vtkTexture* pack : packs)
  {
    if (pack)
    {
      pack->Render(ren);
    }
  }
  this->Superclass::RenderPiece(ren, act);
  for (vtkTexture* pack : packs)
  {
    if (pack)
    {
      pack->PostRender(ren);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->CurrentInput;
  vtkPointData* pd = input ? input->GetPointData() : nullptr;
  vtkDataArray* tcoords = pd ? pd->GetTCoords() : nullptr;
  const bool wideTCoords = tcoords && tcoords->GetNumberOfComponents() == 3;
  if (!pd || (!pd->GetTangents() && !wideTCoords))
  {
    this->Superclass::BuildBufferObjects(ren, act);
    return;
  }
  // Build from a view of the input:
  // - without the TANGENTS attribute flag: VTK uploads it as "tangentMC" for
  //   its own normal mapping, which this mapper's shading replaces, so
  //   tangents reach the GPU only as our attributes, and only with a normal map;
  // - with 3-component texture coordinates cut to their first two (u, v):
  //   VTK declares no texture coordinates in its shaders for 3 components.
  vtkNew<vtkPolyData> view;
  view->ShallowCopy(input);
  view->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::TANGENTS);
  if (wideTCoords)
  {
    vtkNew<vtkFloatArray> uv;
    uv->SetName(tcoords->GetName());
    uv->SetNumberOfComponents(2);
    uv->SetNumberOfTuples(tcoords->GetNumberOfTuples());
    uv->CopyComponent(0, tcoords, 0);
    uv->CopyComponent(1, tcoords, 1);
    view->GetPointData()->SetTCoords(uv);
  }
  this->CurrentInput = view;
  this->Superclass::BuildBufferObjects(ren, act);
  this->CurrentInput = input;
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                              vtkActor* act)
{
  // The superclass also records this primitive's light complexity and count.
  bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  const primitiveInfo& info = this->PrimitiveInfo[&cellBO];
  this->Composer->SetLightComplexity(info.LastLightComplexity);
  this->Composer->SetNumberOfLights(info.LastLightCount);
  // Texture names are not in VTK's rebuild checks: compare the layer key.
  const std::string key = this->Composer->GetKey();
  if (rebuild || this->BuiltKeys[&cellBO] != key)
  {
    this->BuiltKeys[&cellBO] = key;
    return true;
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
                                          vtkRenderer* ren, vtkActor* act)
{
  const primitiveInfo& info = this->PrimitiveInfo[this->LastBoundBO];
  vtkPlanetShaderComposer* c = this->Composer;
  c->SetLightComplexity(info.LastLightComplexity);
  c->SetNumberOfLights(info.LastLightCount);
  const std::string layers = c->GetKey();
  // VTK's templates, kept to fall back to VTK's own shading.
  std::map<vtkShader::Type, std::string> templates;
  for (const auto& typeAndShader : shaders)
  {
    if (typeAndShader.second)
    {
      templates[typeAndShader.first] = typeAndShader.second->GetSource();
    }
  }
  const bool inserted = this->InsertLayerCode(shaders, ren, act, layers);
  // VTK 9.1 crashes on a program that does not compile: compile the real
  // shaders once per distinct source before VTK does.
  if (!inserted || !this->ProgramCompiles(shaders, layers))
  {
    for (const auto& typeAndSource : templates)
    {
      shaders[typeAndSource.first]->SetSource(typeAndSource.second);
    }
    this->Superclass::ReplaceShaderValues(shaders, ren, act); // VTK's own shading
  }
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::InsertLayerCode(std::map<vtkShader::Type, vtkShader*>& shaders,
                                      vtkRenderer* ren, vtkActor* act, const std::string& layers)
{
  vtkPlanetShaderComposer* c = this->Composer;
  vtkShader* vs = shaders[vtkShader::Vertex];
  vtkShader* fs = shaders[vtkShader::Fragment];

  // Before VTK's pass: our declarations ahead of VTK's light uniforms, and no
  // texture blending of VTK's (we sample the layers ourselves).
  bool ok = Insert(fs, "//VTK::Light::Dec", c->GetFragmentDeclarations(), true, layers, this) &&
    Insert(fs, "//VTK::TCoord::Impl", "", false, layers, this);
  const std::string vsDec = c->GetVertexDeclarations();
  if (ok && !vsDec.empty())
  {
    ok = Insert(vs, "//VTK::Light::Dec", vsDec, true, layers, this);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  // After it: our shading replaces VTK's lighting result.
  if (ok)
  {
    ok = Insert(fs, "//VTK::Light::Impl", this->GetLayerFragmentCode(), true, layers, this);
  }
  const std::string vsImpl = c->GetVertexImplementation();
  if (ok && !vsImpl.empty())
  {
    ok = Insert(vs, "//VTK::Light::Impl", vsImpl, true, layers, this);
  }
  return ok;
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::GetLayerFragmentCode()
{
  return this->Composer->GetFragmentImplementation();
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::ProgramCompiles(std::map<vtkShader::Type, vtkShader*>& shaders,
                                      const std::string& layers)
{
  std::string sources;
  for (const auto& typeAndShader : shaders)
  {
    sources += typeAndShader.second ? typeAndShader.second->GetSource() : std::string();
  }
  const std::size_t hash = std::hash<std::string>()(sources);
  auto known = this->CompiledPrograms.find(hash);
  if (known != this->CompiledPrograms.end())
  {
    return known->second;
  }
  auto source = [&](vtkShader::Type type)
  {
    auto found = shaders.find(type);
    return found != shaders.end() && found->second ? found->second->GetSource() : std::string();
  };
  std::string completed[3] = { source(vtkShader::Vertex), source(vtkShader::Fragment),
                               source(vtkShader::Geometry) };
  vtkNew<ShaderSourceCompleter> completer;
  completer->Complete(completed[0], completed[1], completed[2]);
  bool ok = true;
  for (int i = 0; i < 2 && ok; ++i)
  {
    vtkNew<vtkShader> check;
    check->SetType(i == 0 ? vtkShader::Vertex : vtkShader::Fragment);
    check->SetSource(completed[i]);
    if (!check->Compile())
    {
      vtkErrorMacro("The " << (i == 0 ? "vertex" : "fragment") << " shader for the layers "
                           << layers << " does not compile: " << check->GetError()
                           << QuoteErrorLines(check->GetSource(), check->GetError())
                           << "Drawing with VTK's own shading instead.");
      ok = false;
    }
    check->Cleanup();
  }
  if (this->CompiledPrograms.size() >= MaximumCachedPrograms)
  {
    this->CompiledPrograms.clear(); // a long session of changing lights stays bounded
  }
  this->CompiledPrograms[hash] = ok;
  return ok;
}

//------------------------------------------------------------------------------
std::size_t vtkPlanetMapper::GetNumberOfCachedPrograms() const
{
  return this->CompiledPrograms.size();
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  if (program->IsUniformUsed("planetNightGain"))
  {
    program->SetUniformf("planetNightGain", static_cast<float>(this->NightLightGain));
    program->SetUniformf("planetTwilightWidth", static_cast<float>(this->TwilightWidth));
  }
  if (program->IsUniformUsed("planetGlintPower"))
  {
    const float colour[3] = { static_cast<float>(this->GlintColor[0]),
                              static_cast<float>(this->GlintColor[1]),
                              static_cast<float>(this->GlintColor[2]) };
    program->SetUniform3f("planetGlintColor", colour);
    program->SetUniformf("planetGlintPower", static_cast<float>(this->GlintPower));
  }
  if (program->IsUniformUsed("planetCloudShadowStrength"))
  {
    program->SetUniformf("planetCloudShadowStrength",
                         static_cast<float>(this->CloudShadowStrength));
    program->SetUniformf("planetCloudShadowHeight",
                         static_cast<float>(this->CloudHeight / this->PlanetRadius));
  }
  this->SetModelFrameUniforms(program, ren, act);
  planetshading::SetAtmosphereUniforms(program, this->Atmosphere, ren, act);
  if (program->IsUniformUsed("planetNormalStrength"))
  {
    program->SetUniformf("planetNormalStrength", static_cast<float>(this->NormalMapStrength));
    program->SetUniformf("planetNormalGreenSign", this->NormalMapGreenUp ? 1.0f : -1.0f);
  }
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::SetModelFrameUniforms(vtkShaderProgram* program, vtkRenderer* ren,
                                            vtkActor* act)
{
  const bool toModel = program->IsUniformUsed("planetViewToModel");
  const bool toView = program->IsUniformUsed("planetModelToView");
  if (!toModel && !toView)
  {
    return;
  }
  // Model to view: the camera's view transform after the actor's matrix; its
  // 3x3 part takes model directions to view ones, its inverse the lights'
  // view directions to model ones.
  vtkNew<vtkMatrix4x4> modelToView;
  vtkMatrix4x4::Multiply4x4(ren->GetActiveCamera()->GetModelViewTransformMatrix(), act->GetMatrix(),
                            modelToView);
  vtkNew<vtkMatrix3x3> rotation;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      rotation->SetElement(i, j, modelToView->GetElement(i, j));
    }
  }
  auto upload = [program](const char* name, vtkMatrix3x3* m)
  {
    float columnMajor[9];
    for (int col = 0; col < 3; ++col)
    {
      for (int row = 0; row < 3; ++row)
      {
        columnMajor[3 * col + row] = static_cast<float>(m->GetElement(row, col));
      }
    }
    program->SetUniformMatrix3x3(name, columnMajor);
  };
  if (toView)
  {
    upload("planetModelToView", rotation);
  }
  if (toModel)
  {
    rotation->Invert();
    upload("planetViewToModel", rotation);
  }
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
  os << indent << "Atmosphere: " << (this->Atmosphere ? "" : "(none)") << "\n";
  if (this->Atmosphere)
  {
    this->Atmosphere->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "LayerKey: " << this->GetLayerKey() << "\n";
}
