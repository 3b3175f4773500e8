#include "PlanetLayerShading.h"

#include "PlanetAtmosphereUniforms.h"
#include "PlanetDataColors.h"
#include "PlanetDensityMap.h"
#include "PlanetLayerArray.h"
#include "PlanetLayerPack.h"
#include "PlanetTileCache.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetTileProvider.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace
{
using Layers = vtkPlanetMapper::Layers;
constexpr int kLayers = vtkPlanetMapper::NUMBER_OF_LAYERS;

/// Whether VTK can upload the texture: an image with scalars and pixels.
bool HasImage(vtkTexture* texture)
{
  vtkImageData* image = texture->GetInput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  return scalars && scalars->GetNumberOfTuples() > 0;
}

bool IsLayerName(const std::string& name)
{
  for (int layer = 0; layer < kLayers; ++layer)
  {
    if (name == vtkPlanetMapper::GetTextureName(layer))
    {
      return true;
    }
  }
  return false;
}

/// " (N of M blocks)" when several meshes are drawn and not all fail, else "".
std::string BlockCount(std::size_t failing, std::size_t meshes)
{
  return meshes > 1 ? " (" + std::to_string(failing) + " of " + std::to_string(meshes) + " blocks)"
                    : std::string();
}

/// Why the mesh's texture coordinates cannot be used, or empty.
std::string TextureCoordinateProblem(vtkPolyData* mesh)
{
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  const int components = tcoords ? tcoords->GetNumberOfComponents() : 0;
  if (components == 2 || components == 3)
  {
    return std::string();
  }
  return tcoords ? "the mesh's point texture coordinates have " + std::to_string(components) +
      " component(s), not 2 or 3"
                 : std::string("the mesh has no point texture coordinates");
}

/// Why the mesh's frames cannot carry the normal map, or empty; sets the tangents' width.
std::string TangentFrameProblem(vtkPlanetMapper* settings, vtkPolyData* mesh, int& components)
{
  vtkPointData* pd = mesh->GetPointData();
  const char* tangentName = settings->GetTangentArrayName();
  const char* binormalName = settings->GetBinormalArrayName();
  vtkDataArray* tangents = tangentName ? pd->GetArray(tangentName) : nullptr;
  if (!pd->GetNormals())
  {
    return "the mesh has no point normals";
  }
  components = tangents ? tangents->GetNumberOfComponents() : 0;
  if (components != 3 && components != 4)
  {
    return std::string("the mesh has no 3- or 4-component point array \"") +
      (tangentName ? tangentName : "") + "\"";
  }
  vtkDataArray* binormals = binormalName ? pd->GetArray(binormalName) : nullptr;
  if (components == 3 && (!binormals || binormals->GetNumberOfComponents() != 3))
  {
    return std::string("3-component tangents need a 3-component point array \"") +
      (binormalName ? binormalName : "") + "\" (or use 4-component tangents)";
  }
  return std::string();
}

/// The first problem `check` finds on the meshes, with how many meshes have one.
template <typename Check>
std::string FirstProblem(const std::vector<vtkPolyData*>& meshes, Check check)
{
  std::string first;
  std::size_t failing = 0;
  for (vtkPolyData* mesh : meshes)
  {
    const std::string why = check(mesh);
    if (!why.empty())
    {
      first = first.empty() ? why : first;
      ++failing;
    }
  }
  return first.empty() ? first : first + BlockCount(failing, meshes.size());
}

/// The planet's radius (half the largest extent of its bounds) as the
/// atmosphere's ModelRadius when it takes it from the data; else the warning
/// when they differ (or empty).
std::string MatchAtmosphereRadius(vtkPlanetAtmosphere* atmosphere, const double bounds[6])
{
  const vtkBoundingBox box(bounds);
  if (!atmosphere || !box.IsValid() || !(box.GetMaxLength() > 0.0))
  {
    return std::string();
  }
  const double radius = 0.5 * box.GetMaxLength();
  if (atmosphere->GetModelRadiusFromData())
  {
    atmosphere->SetModelRadius(radius); // modified only when it changes
    return std::string();
  }
  const double expected = atmosphere->GetModelRadius();
  if (std::abs(radius / expected - 1.0) <= 0.02)
  {
    return std::string();
  }
  std::ostringstream warning;
  warning << "The mesh's radius (" << radius << ", half its largest extent) is not the "
          << "atmosphere's ModelRadius (" << expected << "): the air is drawn for a planet of "
          << "radius " << expected << ". Call SetModelRadius(" << radius
          << ") on the vtkPlanetAtmosphere, or SetModelRadiusFromData(true).";
  return warning.str();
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

/// Uploads the model/view rotations that spherical code needs, if used.
void SetModelFrameUniforms(vtkShaderProgram* program, vtkRenderer* ren, vtkActor* act)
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
} // namespace

namespace planetshading
{
bool IsColourLayer(int layer)
{
  return layer == vtkPlanetMapper::DAY || layer == vtkPlanetMapper::NIGHT ||
    layer == vtkPlanetMapper::CLOUDS;
}

struct LayerShading::Packs
{
  LayerPack Day, Clouds, Night;
  DensityMap Shadow;
  LayerArray DayNight;
};

struct LayerShading::DataColours
{
  planetshading::DataLookupTable Table;
};

LayerShading::LayerShading()
  : Data(new DataColours)
  , Packed(new Packs)
{
}

LayerShading::~LayerShading() = default;

/// The first layer before `layer` with the same texture and the other colour space, or -1.
static int SameTextureOtherColourSpace(vtkTexture* const textures[], int layer)
{
  for (int earlier = 0; textures[layer] && earlier < layer; ++earlier)
  {
    if (textures[earlier] == textures[layer] && IsColourLayer(earlier) != IsColourLayer(layer))
    {
      return earlier;
    }
  }
  return -1;
}

/// Whether VTK draws `colouring`'s scalar colours on any of the meshes.
static bool DrawsScalarColours(vtkMapper* colouring, const std::vector<vtkPolyData*>& meshes)
{
  if (!colouring || !colouring->GetScalarVisibility())
  {
    return false;
  }
  return std::any_of(meshes.begin(), meshes.end(),
                     [colouring](vtkPolyData* mesh)
                     {
                       int cellFlag = 0;
                       return mesh &&
                         vtkAbstractMapper::GetScalars(mesh, colouring->GetScalarMode(),
                                                       colouring->GetArrayAccessMode(),
                                                       colouring->GetArrayId(),
                                                       colouring->GetArrayName(), cellFlag);
                     });
}

//------------------------------------------------------------------------------
vtkScalarsToColors* LayerShading::DataLookupTable(vtkPlanetMapper* settings,
                                                  vtkScalarsToColors* table, vtkObject* reporter)
{
  if (this->Composer->GetDataLayer() == vtkPlanetShaderComposer::NO_DATA_LAYER)
  {
    return table;
  }
  std::string warning;
  vtkScalarsToColors* mapWith = this->Data->Table.For(table, settings->GetDataNanTransparent(),
                                                      settings->GetDataTransparentOutsideRange(),
                                                      warning);
  if (!warning.empty() && warning != this->DataWarning)
  {
    vtkWarningWithObjectMacro(reporter, << warning);
  }
  this->DataWarning = warning;
  return mapWith;
}

//------------------------------------------------------------------------------
int LayerShading::Update(vtkPlanetMapper* settings, vtkMapper* colouring, vtkProperty* prop,
                         const std::vector<vtkPolyData*>& meshes, const double bounds[6],
                         vtkObject* reporter, std::set<std::string>* reportedThisRender)
{
  vtkTexture* textures[kLayers];
  std::string warning;
  for (int layer = 0; layer < kLayers; ++layer)
  {
    const char* name = vtkPlanetMapper::GetTextureName(layer);
    textures[layer] = prop->GetTexture(name);
    if (textures[layer] && textures[layer]->GetNumberOfInputConnections(0) > 0)
    {
      textures[layer]->GetInputAlgorithm()->Update(); // its image, before it is looked at
    }
    this->LayerUsed[layer] = textures[layer] != nullptr;
    if (textures[layer] && !HasImage(textures[layer]))
    {
      // VTK has reported it and uploaded nothing: sampling it would read black.
      warning = std::string("The layer \"") + name +
        "\" is ignored: its texture has no image (no input, no scalars or no pixels).";
      this->LayerUsed[layer] = false;
      textures[layer] = nullptr;
    }
    const int sharedWith = SameTextureOtherColourSpace(textures, layer);
    if (sharedWith >= 0)
    {
      // Set as one colour space each render and the other, it would be
      // uploaded again every frame; the first layer's is kept.
      warning = std::string("The texture of \"") + name + "\" is also \"" +
        vtkPlanetMapper::GetTextureName(sharedWith) +
        "\"'s, which is sampled in the other colour space: it is sampled as that layer's. "
        "Give each layer a texture of its own (vtkPlanetMapper::SetLayerTexture does).";
    }
    else if (textures[layer])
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

  // Tiles win over the property's texture of the same layer.
  for (int layer = 0; layer < kLayers; ++layer)
  {
    this->Tiles[layer] = settings->ReadyTiles[layer] ? settings->TileCaches[layer].get() : nullptr;
    if (this->Tiles[layer])
    {
      textures[layer] = nullptr;
      this->LayerUsed[layer] = true;
    }
  }
  // Components of a layer's image: a tiled layer's map, else its texture's.
  auto components = [&](int layer)
  {
    return this->Tiles[layer] ? settings->LayerTiles[layer]->GetNumberOfComponents()
                              : textures[layer]->GetInput()->GetNumberOfScalarComponents();
  };

  const bool spherical = settings->GetSphericalTextureCoordinates();
  bool* used = this->LayerUsed;
  std::string why;
  if (std::any_of(used, used + kLayers, [](bool b) { return b; }) && !spherical &&
      !(why = FirstProblem(meshes, TextureCoordinateProblem)).empty())
  {
    warning = "The planet layers (" + this->UsedLayerNames() + ") are ignored because " + why +
      ": drawing with the property's colour. Give the mesh 2-component texture coordinates "
      "(vtkTexturedSphereSource, vtkTextureMapToSphere).";
    std::fill(used, used + kLayers, false);
  }
  if (used[Layers::CLOUD_MASK] && !used[Layers::CLOUDS])
  {
    warning = "A cloud density mask (\"planetCloudMask\") without a cloud texture "
              "(\"planetClouds\") is ignored.";
    used[Layers::CLOUD_MASK] = false;
  }
  bool waterInDayAlpha = false;
  if (settings->GetGlintFromDayAlpha() && used[Layers::DAY] && !used[Layers::SPECULAR_MASK])
  {
    const int dayComponents = components(Layers::DAY);
    waterInDayAlpha = dayComponents == 4;
    if (!waterInDayAlpha)
    {
      warning = "GlintFromDayAlpha is on, but the day image has " + std::to_string(dayComponents) +
        " components, no alpha: no ocean glint.";
    }
  }
  bool withHandedness = false;
  if (used[Layers::NORMAL_MAP] && !spherical &&
      !(why = CheckTangentFrames(settings, meshes, withHandedness)).empty())
  {
    warning = "The normal map (\"planetNormal\") is ignored because " + why +
      ": the vertex normal is used. Run vtkTangentSpaceFilter on the mesh first.";
    used[Layers::NORMAL_MAP] = false;
  }
  const std::string radiusWarning = MatchAtmosphereRadius(settings->GetAtmosphere(), bounds);
  if (!radiusWarning.empty())
  {
    warning = radiusWarning;
  }
  if (!warning.empty() && warning != this->LastWarning &&
      (!reportedThisRender || reportedThisRender->insert(warning).second))
  {
    vtkWarningWithObjectMacro(reporter, << warning);
  }
  this->LastWarning = warning;

  this->UpdatePacks(settings->GetPackLayers(), textures);
  this->UpdateShadowMap(settings, textures);
  this->UpdateDayNight(settings, prop, textures);
  if (this->PackedDay)
  {
    waterInDayAlpha = true; // the water mask now rides in the day texture's alpha
  }
  int cloudDensity = vtkPlanetShaderComposer::DENSITY_FROM_LUMINANCE;
  if (used[Layers::CLOUDS] && !used[Layers::CLOUD_MASK] &&
      (this->Tiles[Layers::CLOUDS] || textures[Layers::CLOUDS]->GetInput()) &&
      components(Layers::CLOUDS) == 4)
  {
    cloudDensity = vtkPlanetShaderComposer::DENSITY_FROM_ALPHA;
  }
  // OpenGL's sRGB formats are 8-bit only: other colour images reach the
  // shader undecoded, and the shader decodes them.
  auto undecoded = [&](int layer)
  {
    // (tiles are 8-bit: the GPU decodes them)
    vtkImageData* image = used[layer] && textures[layer] ? textures[layer]->GetInput() : nullptr;
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    return scalars && scalars->GetDataType() != VTK_UNSIGNED_CHAR;
  };
  vtkPlanetShaderComposer* c = this->Composer;
  c->SetDecodeDayInShader(undecoded(Layers::DAY));
  c->SetDecodeNightInShader(undecoded(Layers::NIGHT));
  c->SetDecodeCloudsInShader(undecoded(Layers::CLOUDS));
  c->SetDayLayer(used[Layers::DAY]);
  c->SetNightLayer(used[Layers::NIGHT]);
  c->SetCloudLayer(used[Layers::CLOUDS]);
  c->SetCloudMaskLayer(used[Layers::CLOUD_MASK] && !this->PackedClouds);
  c->SetNormalMapLayer(used[Layers::NORMAL_MAP]);
  c->SetSpecularMaskLayer(used[Layers::SPECULAR_MASK] && !this->PackedDay);
  c->SetGlintFromDayAlpha(waterInDayAlpha);
  c->SetTangentsWithHandedness(withHandedness);
  c->SetCloudDensitySource(this->PackedClouds ? vtkPlanetShaderComposer::DENSITY_FROM_ALPHA
                                              : cloudDensity);
  c->SetPhotometry(settings->GetPhotometry());
  c->SetCloudShadows(settings->GetCloudShadowStrength() > 0.0); // off: no code at all
  c->SetShadowDensityMap(this->ShadowMap != nullptr);
  c->SetShadowDensityInNightAlpha(this->PackedNight != nullptr);
  c->SetSphericalTextureCoordinates(spherical);
  c->SetShiftedLongitude(settings->GetSphericalLongitudeAtX() != -180.0);
  c->SetAtmosphere(settings->GetAtmosphere() != nullptr);
  c->SetAtmosphereTables(AtmosphereTextures::UsesTables(settings->GetAtmosphere()));
  this->Air = settings->GetAtmosphere();
  c->SetDayNightInOneRead(this->DayNightArray);
  const int mode = settings->GetDataLayerMode();
  // A tiled layer ignored above (no texture coordinates, say) binds nothing.
  int tiledMask = 0;
  for (int layer = 0; layer < kLayers; ++layer)
  {
    this->Tiles[layer] = used[layer] ? this->Tiles[layer] : nullptr;
    tiledMask |= this->Tiles[layer] ? 1 << layer : 0;
  }
  c->SetTiledLayers(tiledMask);
  c->SetDataLayer(mode == vtkPlanetMapper::DATA_MULTIPLIES_DAY || !DrawsScalarColours(colouring, meshes)
      ? vtkPlanetShaderComposer::NO_DATA_LAYER
      : mode == vtkPlanetMapper::DATA_ABOVE_CLOUDS ? vtkPlanetShaderComposer::DATA_ABOVE_CLOUDS
                                                   : vtkPlanetShaderComposer::DATA_BELOW_CLOUDS);

  // On spherical coordinates the normal map uses the sphere's own frame.
  const bool frames = used[Layers::NORMAL_MAP] && !spherical;
  return frames ? (withHandedness ? 4 : 3) : 0;
}

//------------------------------------------------------------------------------
std::string LayerShading::CheckTangentFrames(vtkPlanetMapper* settings,
                                             const std::vector<vtkPolyData*>& meshes,
                                             bool& withHandedness)
{
  int first = 0;
  bool mixed = false;
  const std::string why = FirstProblem(meshes,
                                       [&](vtkPolyData* mesh)
                                       {
                                         int components = 0;
                                         std::string problem =
                                           TangentFrameProblem(settings, mesh, components);
                                         first = first ? first : components;
                                         mixed = mixed || components != first;
                                         return problem;
                                       });
  withHandedness = first == 4;
  if (why.empty() && mixed)
  {
    return "some blocks have 3-component and some 4-component tangents";
  }
  return why;
}

//------------------------------------------------------------------------------
void LayerShading::UpdatePacks(bool pack, vtkTexture* textures[])
{
  std::string why;
  const bool* used = this->LayerUsed;
  const bool day = pack && used[Layers::DAY] && used[Layers::SPECULAR_MASK] &&
    !this->AnyTiled({ Layers::DAY, Layers::SPECULAR_MASK });
  this->PackedDay = day
    ? this->Packed->Day.Update(textures[Layers::DAY], textures[Layers::SPECULAR_MASK], why)
    : nullptr;
  const bool clouds = pack && used[Layers::CLOUDS] && used[Layers::CLOUD_MASK] &&
    !this->AnyTiled({ Layers::CLOUDS, Layers::CLOUD_MASK });
  this->PackedClouds = clouds
    ? this->Packed->Clouds.Update(textures[Layers::CLOUDS], textures[Layers::CLOUD_MASK], why)
    : nullptr;
}

//------------------------------------------------------------------------------
void LayerShading::UpdateShadowMap(vtkPlanetMapper* settings, vtkTexture* textures[])
{
  const bool* used = this->LayerUsed;
  this->ShadowMap = nullptr;
  this->PackedNight = nullptr;
  if (!settings->GetPackLayers() || settings->GetCloudShadowStrength() <= 0.0 ||
      !used[Layers::CLOUDS] || this->AnyTiled({ Layers::CLOUDS, Layers::CLOUD_MASK }))
  {
    return; // (a tiled density is read from its tiles)
  }
  // The density the shader would read: the mask, else the clouds' alpha, else their luminance.
  vtkTexture* source = used[Layers::CLOUD_MASK] ? textures[Layers::CLOUD_MASK] : textures[Layers::CLOUDS];
  const int components = source->GetInput()->GetNumberOfScalarComponents();
  const DensityMap::Source where = used[Layers::CLOUD_MASK] ? DensityMap::FIRST_CHANNEL
    : components == 4                                       ? DensityMap::ALPHA
                                                            : DensityMap::LUMINANCE;
  this->ShadowMap = this->Packed->Shadow.Update(source, where);
  if (this->ShadowMap && used[Layers::NIGHT] && !used[Layers::NORMAL_MAP] &&
      !this->Tiles[Layers::NIGHT] &&
      SameSampling(textures[Layers::NIGHT], this->ShadowMap))
  {
    std::string why;
    this->PackedNight = this->Packed->Night.Update(textures[Layers::NIGHT], this->ShadowMap, why);
    this->ShadowMap = this->PackedNight ? nullptr : this->ShadowMap;
  }
}

//------------------------------------------------------------------------------
void LayerShading::UpdateDayNight(vtkPlanetMapper* settings, vtkProperty* prop,
                                  vtkTexture* textures[])
{
  const bool* used = this->LayerUsed;
  const double* ambient = prop->GetAmbientColor();
  const bool lightsNightSide =
    prop->GetAmbient() > 0.0 && (ambient[0] > 0.0 || ambient[1] > 0.0 || ambient[2] > 0.0);
  this->DayNightArray = settings->GetPackLayers() && used[Layers::DAY] && used[Layers::NIGHT] &&
    !used[Layers::NORMAL_MAP] && !this->PackedNight && !lightsNightSide &&
    !this->AnyTiled({ Layers::DAY, Layers::NIGHT }) &&
    this->Packed->DayNight.Update(this->PackedDay ? this->PackedDay : textures[Layers::DAY],
                                  textures[Layers::NIGHT]);
  if (!this->DayNightArray)
  {
    this->Packed->DayNight.Release(); // no copy of the layers left on the GPU
  }
}

bool LayerShading::AnyTiled(std::initializer_list<int> layers) const
{
  return std::any_of(layers.begin(), layers.end(), [this](int layer) { return this->Tiles[layer]; });
}

//------------------------------------------------------------------------------
std::string LayerShading::UsedLayerNames() const
{
  std::string names;
  for (int layer = 0; layer < kLayers; ++layer)
  {
    if (this->LayerUsed[layer])
    {
      names += (names.empty() ? "\"" : ", \"") +
        std::string(vtkPlanetMapper::GetTextureName(layer)) + "\"";
    }
  }
  return names;
}

//------------------------------------------------------------------------------
void LayerShading::RenderPacks(vtkRenderer* renderer)
{
  this->AirTables.Activate(this->Air, static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow()));
  for (int layer = 0; layer < kLayers; ++layer)
  {
    if (this->Tiles[layer])
    {
      this->Tiles[layer]->Activate(layer); // image unit: the layer's number
    }
  }
  this->DayNightUnit = this->DayNightArray
    ? this->Packed->DayNight.Render(
        static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow()))
    : -1;
  for (vtkTexture* pack :
       { this->PackedDay, this->PackedClouds, this->PackedNight, this->ShadowMap })
  {
    if (pack)
    {
      pack->Render(renderer);
    }
  }
}

void LayerShading::PostRenderPacks(vtkRenderer* renderer)
{
  this->AirTables.Deactivate();
  for (TileCache* tiles : this->Tiles)
  {
    if (tiles)
    {
      tiles->Deactivate();
    }
  }
  if (this->DayNightArray)
  {
    this->Packed->DayNight.PostRender();
  }
  for (vtkTexture* pack :
       { this->PackedDay, this->PackedClouds, this->PackedNight, this->ShadowMap })
  {
    if (pack)
    {
      pack->PostRender(renderer);
    }
  }
}

//------------------------------------------------------------------------------
void LayerShading::FilterTextures(std::vector<std::pair<vtkTexture*, std::string>>& textures) const
{
  // VTK 9.1's shader code crashes on a texture it could not load: such a
  // layer is ignored (Update says so), and VTK does not see it either.
  textures.erase(std::remove_if(textures.begin(), textures.end(),
                                [](const std::pair<vtkTexture*, std::string>& t)
                                { return IsLayerName(t.second) && !HasImage(t.first); }),
                 textures.end());
  // A tiled layer's texture is not bound: the tiles are read instead.
  textures.erase(std::remove_if(textures.begin(), textures.end(),
                                [this](const std::pair<vtkTexture*, std::string>& t)
                                {
                                  for (int layer = 0; layer < kLayers; ++layer)
                                  {
                                    if (this->Tiles[layer] &&
                                        t.second == vtkPlanetMapper::GetTextureName(layer))
                                    {
                                      return true;
                                    }
                                  }
                                  return false;
                                }),
                 textures.end());
  // Packed masks: the pack takes the colour layer's place, the mask (if a layer) leaves.
  auto swap = [&textures](vtkTexture* pack, int colour, int mask)
  {
    if (!pack)
    {
      return;
    }
    const std::string colourName = vtkPlanetMapper::GetTextureName(colour);
    for (auto& t : textures)
    {
      t.first = t.second == colourName ? pack : t.first;
    }
    if (mask < 0)
    {
      return;
    }
    const std::string maskName = vtkPlanetMapper::GetTextureName(mask);
    textures.erase(std::remove_if(textures.begin(), textures.end(),
                                  [&maskName](const std::pair<vtkTexture*, std::string>& t)
                                  { return t.second == maskName; }),
                   textures.end());
  };
  swap(this->PackedDay, Layers::DAY, Layers::SPECULAR_MASK);
  swap(this->PackedClouds, Layers::CLOUDS, Layers::CLOUD_MASK);
  swap(this->PackedNight, Layers::NIGHT, -1); // the density is the clouds': no layer leaves
  if (this->ShadowMap)
  {
    textures.emplace_back(this->ShadowMap, "planetShadowMap");
  }
  if (this->DayNightArray)
  {
    // Both are in the array (planetDayNight), which is this class's to bind.
    const std::string day = vtkPlanetMapper::GetTextureName(Layers::DAY);
    const std::string night = vtkPlanetMapper::GetTextureName(Layers::NIGHT);
    textures.erase(std::remove_if(textures.begin(), textures.end(),
                                  [&](const std::pair<vtkTexture*, std::string>& t)
                                  { return t.second == day || t.second == night; }),
                   textures.end());
  }
}

//------------------------------------------------------------------------------
namespace
{
// The index of `sun` among the lights VTK uploads to the shaders: the
// renderer's switched-on lights, in the collection's order. -1 when it is not
// one of them.
int UploadedLightIndex(vtkRenderer* renderer, vtkLight* sun)
{
  vtkLightCollection* lights = renderer ? renderer->GetLights() : nullptr;
  if (!sun || !lights || !sun->GetSwitch())
  {
    return -1;
  }
  int index = 0;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  for (vtkLight* light = lights->GetNextLight(it); light; light = lights->GetNextLight(it))
  {
    if (light == sun)
    {
      return index;
    }
    index += light->GetSwitch() ? 1 : 0;
  }
  return -1;
}
} // namespace

void LayerShading::SetLights(int lightComplexity, int lightCount, vtkPlanetMapper* settings,
                             vtkRenderer* renderer, vtkObject* reporter)
{
  this->Composer->SetLightComplexity(lightComplexity);
  this->Composer->SetNumberOfLights(lightCount);
  vtkLight* sun = settings->GetSunLight();
  const int index = UploadedLightIndex(renderer, sun);
  // Unlit (lighting off, or no light on): no light is in the code to choose.
  const bool missing = sun && lightComplexity > 0 && (index < 0 || index >= lightCount);
  if (missing && this->ReportedSunLight != sun)
  {
    vtkWarningWithObjectMacro(reporter,
                              "The sun light (" << sun << ") is not a switched-on light of the "
                                                << "renderer: the planet is lit by all "
                                                << lightCount << " lights.");
  }
  this->ReportedSunLight = missing ? sun : nullptr;
  this->Composer->SetOnlyLight(missing ? -1 : index);
}

bool LayerShading::NeedsRebuild(const void* primitive, bool vtkRebuild)
{
  // Texture names are not in VTK's rebuild checks: compare the layer key.
  const std::string key = this->Composer->GetKey();
  if (vtkRebuild || this->BuiltKeys[primitive] != key)
  {
    this->BuiltKeys[primitive] = key;
    return true;
  }
  return false;
}

std::string LayerShading::GetFragmentImplementation() const
{
  return this->Composer->GetFragmentImplementation();
}

//------------------------------------------------------------------------------
void LayerShading::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*>& shaders, const std::string& fragmentCode,
  const std::function<void(std::map<vtkShader::Type, vtkShader*>&)>& vtkPass, vtkObject* reporter)
{
  vtkPlanetShaderComposer* c = this->Composer;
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
  vtkShader* vs = shaders[vtkShader::Vertex];
  vtkShader* fs = shaders[vtkShader::Fragment];
  // Before VTK's pass: our declarations ahead of VTK's light uniforms, and no
  // texture blending of VTK's (we sample the layers ourselves).
  bool ok = Insert(fs, "//VTK::Light::Dec", c->GetFragmentDeclarations(), true, layers, reporter) &&
    Insert(fs, "//VTK::TCoord::Impl", "", false, layers, reporter);
  const std::string extensions = c->GetFragmentExtensions();
  if (ok && !extensions.empty())
  {
    // Right after the #version line that VTK puts at this tag.
    std::string source = fs->GetSource();
    ok = vtkShaderProgram::Substitute(source, "//VTK::System::Dec",
                                      "//VTK::System::Dec\n" + extensions, false);
    fs->SetSource(source);
  }
  const std::string vsDec = c->GetVertexDeclarations();
  if (ok && !vsDec.empty())
  {
    ok = Insert(vs, "//VTK::Light::Dec", vsDec, true, layers, reporter);
  }
  vtkPass(shaders);
  // VTK 9.1 passes the mesh's texture coordinates on only for textures of
  // its own; with day and night in our array and no other layer it binds
  // none, and the layers declare them themselves (the buffers hold them).
  vtkShader* gs = shaders[vtkShader::Geometry];
  if (ok && fragmentCode.find("tcoordVCVSOutput") != std::string::npos &&
      vs->GetSource().find("tcoordVCVSOutput") == std::string::npos &&
      (!gs || gs->GetSource().empty()))
  {
    ok = Insert(vs, "//VTK::TCoord::Dec", "in vec2 tcoord;\nout vec2 tcoordVCVSOutput;", true,
                layers, reporter) &&
      Insert(vs, "//VTK::TCoord::Impl", "  tcoordVCVSOutput = tcoord;", true, layers, reporter) &&
      Insert(fs, "//VTK::TCoord::Dec", "in vec2 tcoordVCVSOutput;", true, layers, reporter);
  }
  // After it: our shading replaces VTK's lighting result.
  if (ok)
  {
    ok = Insert(fs, "//VTK::Light::Impl", fragmentCode, true, layers, reporter);
  }
  const std::string vsImpl = c->GetVertexImplementation();
  if (ok && !vsImpl.empty())
  {
    ok = Insert(vs, "//VTK::Light::Impl", vsImpl, true, layers, reporter);
  }
  // VTK 9.1 crashes on a program that does not compile: compile the real
  // shaders once per distinct source before VTK does.
  if (!ok || !this->ProgramCompiles(shaders, layers, reporter))
  {
    for (const auto& typeAndSource : templates)
    {
      shaders[typeAndSource.first]->SetSource(typeAndSource.second);
    }
    vtkPass(shaders); // VTK's own shading
  }
}

//------------------------------------------------------------------------------
bool LayerShading::ProgramCompiles(std::map<vtkShader::Type, vtkShader*>& shaders,
                                   const std::string& layers, vtkObject* reporter)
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
      vtkErrorWithObjectMacro(reporter,
                              "The " << (i == 0 ? "vertex" : "fragment")
                                     << " shader for the layers " << layers
                                     << " does not compile: " << check->GetError()
                                     << QuoteErrorLines(check->GetSource(), check->GetError())
                                     << "Drawing with VTK's own shading instead.");
      ok = false;
    }
    check->Cleanup();
  }
  if (this->CompiledPrograms.size() >= vtkPlanetMapper::MaximumCachedPrograms)
  {
    this->CompiledPrograms.clear(); // a long session of changing lights stays bounded
  }
  this->CompiledPrograms[hash] = ok;
  return ok;
}

//------------------------------------------------------------------------------
void LayerShading::SetUniforms(vtkShaderProgram* program, vtkPlanetMapper* settings,
                               vtkRenderer* ren, vtkActor* act)
{
  if (program->IsUniformUsed("planetDayNight"))
  {
    program->SetUniformi("planetDayNight", this->DayNightUnit);
  }
  if (program->IsUniformUsed("planetUAtX"))
  {
    program->SetUniformf("planetUAtX",
      static_cast<float>((settings->GetSphericalLongitudeAtX() + 180.0) / 360.0));
  }
  if (program->IsUniformUsed("planetDataOpacity"))
  {
    program->SetUniformf("planetDataOpacity", static_cast<float>(settings->GetDataOpacity()));
  }
  if (program->IsUniformUsed("planetNightGain"))
  {
    program->SetUniformf("planetNightGain", static_cast<float>(settings->GetNightLightGain()));
    program->SetUniformf("planetTwilightWidth", static_cast<float>(settings->GetTwilightWidth()));
  }
  if (program->IsUniformUsed("planetGlintPower"))
  {
    double rgb[3];
    settings->GetGlintColor(rgb);
    const float colour[3] = { static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                              static_cast<float>(rgb[2]) };
    program->SetUniform3f("planetGlintColor", colour);
    program->SetUniformf("planetGlintPower", static_cast<float>(settings->GetGlintPower()));
  }
  if (program->IsUniformUsed("planetCloudShadowStrength"))
  {
    program->SetUniformf("planetCloudShadowStrength",
                         static_cast<float>(settings->GetCloudShadowStrength()));
    program->SetUniformf("planetCloudShadowHeight",
                         static_cast<float>(settings->GetCloudHeight() /
                                            settings->GetPlanetRadius()));
  }
  for (int layer = 0; layer < kLayers; ++layer)
  {
    if (this->Tiles[layer])
    {
      this->Tiles[layer]->SetUniforms(program, vtkPlanetShaderComposer::GetTiledPrefix(layer));
    }
  }
  SetModelFrameUniforms(program, ren, act);
  SetAtmosphereUniforms(program, settings->GetAtmosphere(), ren, act, settings->GetSunLight());
  this->AirTables.SetUniforms(program);
  if (program->IsUniformUsed("planetNormalStrength"))
  {
    program->SetUniformf("planetNormalStrength",
                         static_cast<float>(settings->GetNormalMapStrength()));
    program->SetUniformf("planetNormalGreenSign", settings->GetNormalMapGreenUp() ? 1.0f : -1.0f);
  }
}

//------------------------------------------------------------------------------
void LayerShading::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Packed->Day.ReleaseGraphicsResources(window);
  this->Packed->Clouds.ReleaseGraphicsResources(window);
  this->Packed->Night.ReleaseGraphicsResources(window);
  this->Packed->Shadow.ReleaseGraphicsResources(window);
  this->Packed->DayNight.ReleaseGraphicsResources(window);
  this->AirTables.ReleaseGraphicsResources(window);
}

std::string LayerShading::GetKey() const
{
  return this->Composer->GetKey();
}

bool LayerShading::ReadsMeshTextureCoordinates() const
{
  return this->Composer->GetFragmentImplementation().find("tcoordVCVSOutput") != std::string::npos;
}

bool LayerShading::GetLayerUsed(int layer) const
{
  return layer >= 0 && layer < kLayers && this->LayerUsed[layer];
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> LayerShading::BufferView(vtkPolyData* input)
{
  vtkPointData* pd = input ? input->GetPointData() : nullptr;
  vtkDataArray* tcoords = pd ? pd->GetTCoords() : nullptr;
  const bool wideTCoords = tcoords && tcoords->GetNumberOfComponents() == 3;
  if (!pd || (!pd->GetTangents() && !wideTCoords))
  {
    return nullptr;
  }
  auto view = vtkSmartPointer<vtkPolyData>::New();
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
  return view;
}
} // namespace planetshading
