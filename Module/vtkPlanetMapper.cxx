#include "vtkPlanetMapper.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkPlanetShaderComposer.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPlanetMapper);

namespace
{
const char* const kTextureNames[vtkPlanetMapper::NUMBER_OF_LAYERS] = {
  "planetDay", "planetNight", "planetClouds", "planetCloudMask", "planetNormal"
};

bool IsColourLayer(int layer)
{
  return layer == vtkPlanetMapper::DAY || layer == vtkPlanetMapper::NIGHT ||
    layer == vtkPlanetMapper::CLOUDS;
}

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

//------------------------------------------------------------------------------
vtkPlanetMapper::vtkPlanetMapper()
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
  for (int layer = 0; layer < NUMBER_OF_LAYERS; ++layer)
  {
    textures[layer] = prop->GetTexture(kTextureNames[layer]);
    this->LayerUsed[layer] = textures[layer] != nullptr;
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

  std::string warning;
  if (this->LayerUsed[CLOUD_MASK] && !this->LayerUsed[CLOUDS])
  {
    warning = "A cloud density mask (\"planetCloudMask\") without a cloud texture "
              "(\"planetClouds\") is ignored.";
    this->LayerUsed[CLOUD_MASK] = false;
  }
  bool withHandedness = false;
  std::string why;
  if (this->LayerUsed[NORMAL_MAP] && !this->HasTangentFrames(why, withHandedness))
  {
    warning = "The normal map (\"planetNormal\") is ignored because " + why +
      ": the vertex normal is used. Run vtkTangentSpaceFilter on the mesh first.";
    this->LayerUsed[NORMAL_MAP] = false;
  }
  if (!warning.empty() && warning != this->LastWarning)
  {
    vtkWarningMacro(<< warning);
  }
  this->LastWarning = warning;
  this->UpdateTangentAttributes(this->LayerUsed[NORMAL_MAP], withHandedness);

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
  c->SetCloudMaskLayer(this->LayerUsed[CLOUD_MASK]);
  c->SetNormalMapLayer(this->LayerUsed[NORMAL_MAP]);
  c->SetTangentsWithHandedness(withHandedness);
  c->SetCloudDensitySource(cloudDensity);
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  this->UpdateLayers(act);
  this->Superclass::RenderPiece(ren, act);
}

//------------------------------------------------------------------------------
void vtkPlanetMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->CurrentInput;
  if (!input || !input->GetPointData()->GetTangents())
  {
    this->Superclass::BuildBufferObjects(ren, act);
    return;
  }
  // VTK uploads the TANGENTS attribute as "tangentMC" for its own normal
  // mapping, which this mapper's shading replaces. Build from a view of the
  // input without that attribute flag, so tangents reach the GPU only as our
  // attributes, and only with a normal map.
  vtkNew<vtkPolyData> view;
  view->ShallowCopy(input);
  view->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::TANGENTS);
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
  if (!this->LayerCodeCompiles(layers))
  {
    this->Superclass::ReplaceShaderValues(shaders, ren, act); // VTK's own shading
    return;
  }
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
    ok = Insert(fs, "//VTK::Light::Impl", c->GetFragmentImplementation(), true, layers, this);
  }
  const std::string vsImpl = c->GetVertexImplementation();
  if (ok && !vsImpl.empty())
  {
    Insert(vs, "//VTK::Light::Impl", vsImpl, true, layers, this);
  }
}

//------------------------------------------------------------------------------
std::string vtkPlanetMapper::GetLayerSelfCheckShader()
{
  return this->Composer->GetSelfCheckFragmentShader();
}

//------------------------------------------------------------------------------
bool vtkPlanetMapper::LayerCodeCompiles(const std::string& key)
{
  auto known = this->CompiledKeys.find(key);
  if (known != this->CompiledKeys.end())
  {
    return known->second;
  }
  vtkNew<vtkShader> check;
  check->SetType(vtkShader::Fragment);
  check->SetSource(this->GetLayerSelfCheckShader());
  const bool ok = check->Compile();
  if (!ok)
  {
    vtkErrorMacro("The fragment shader for the layers "
                  << key << " does not compile: " << check->GetError()
                  << QuoteErrorLines(check->GetSource(), check->GetError())
                  << "Drawing with VTK's own shading instead.");
  }
  check->Cleanup();
  this->CompiledKeys[key] = ok;
  return ok;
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
  if (program->IsUniformUsed("planetNormalStrength"))
  {
    program->SetUniformf("planetNormalStrength", static_cast<float>(this->NormalMapStrength));
    program->SetUniformf("planetNormalGreenSign", this->NormalMapGreenUp ? 1.0f : -1.0f);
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
  os << indent
     << "TangentArrayName: " << (this->TangentArrayName ? this->TangentArrayName : "(none)")
     << "\n";
  os << indent
     << "BinormalArrayName: " << (this->BinormalArrayName ? this->BinormalArrayName : "(none)")
     << "\n";
  os << indent << "LayerKey: " << this->GetLayerKey() << "\n";
}
