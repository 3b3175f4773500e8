#include "vtkCompositePlanetMapper.h"

#include "PlanetLayerShading.h"
#include "PlanetVertexModel.h"

#include "vtkActor.h"
#include "vtkCompositeDataSet.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPlanetMapper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"

#include <algorithm>
#include <set>
#include <string>

// After vtk_glew.h: the helper's header uses GLenum.
#include "vtk_glew.h"
#include "vtkCompositeMapperHelper2.h"

/// Draws one group of blocks with the planet shading (as VTK's composite
/// mapper draws its groups); the settings are the parent's vtkPlanetMapper.
struct vtkCompositePlanetMapper::vtkInternals
{
  std::set<std::string> ReportedThisRender; // by any block group
};

class vtkCompositePlanetMapperHelper : public vtkCompositeMapperHelper2
{
public:
  static vtkCompositePlanetMapperHelper* New();
  vtkTypeMacro(vtkCompositePlanetMapperHelper, vtkCompositeMapperHelper2);

  planetshading::LayerShading Shading;

protected:
  vtkCompositePlanetMapperHelper() = default;
  ~vtkCompositePlanetMapperHelper() override = default;

  vtkPlanetMapper* GetSettings() const
  {
    return static_cast<vtkCompositePlanetMapper*>(this->Parent)->GetPlanetMapper();
  }

  std::vector<vtkPolyData*> GetMeshes() const
  {
    std::vector<vtkPolyData*> meshes;
    for (const auto& block : this->Data)
    {
      meshes.push_back(block.first);
    }
    return meshes;
  }

  /// The bounds of all the parent's blocks: the whole planet, whatever group this helper draws.
  void GetPlanetBounds(double bounds[6]) const
  {
    vtkMath::UninitializeBounds(bounds);
    vtkDataObject* input = this->Parent->GetInputDataObject(0, 0);
    if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
    {
      composite->GetBounds(bounds);
    }
    else if (auto* mesh = vtkPolyData::SafeDownCast(input))
    {
      mesh->GetBounds(bounds);
    }
  }

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override
  {
    double bounds[6];
    this->GetPlanetBounds(bounds);
    auto* parent = static_cast<vtkCompositePlanetMapper*>(this->Parent);
    const int frames =
      this->Shading.Update(this->GetSettings(), this, act->GetProperty(), this->GetMeshes(), bounds,
                           this->Parent, &parent->Internals->ReportedThisRender);
    if (frames != this->Frames)
    {
      this->Frames = frames;
      this->Modified(); // the tangent attributes come or go: the buffers are rebuilt once
    }
    this->Shading.RenderPacks(ren);
    this->Superclass::RenderPiece(ren, act);
    this->Shading.PostRenderPacks(ren);
  }

  /// The data layer maps the scalars with its copy of the lookup table.
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override
  {
    this->GetLookupTable(); // VTK's default table when none is set
    vtkScalarsToColors* table = this->LookupTable;
    this->LookupTable = this->Shading.DataLookupTable(this->GetSettings(), table, this->Parent);
    this->Superclass::BuildBufferObjects(ren, act);
    this->LookupTable = table;
  }

  std::vector<std::pair<vtkTexture*, std::string>> GetTextures(vtkActor* actor) override
  {
    auto textures = this->Superclass::GetTextures(actor);
    this->Shading.FilterTextures(textures);
    return textures;
  }

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    const bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
    const primitiveInfo& info = this->PrimitiveInfo[&cellBO];
    this->Shading.SetLights(info.LastLightComplexity, info.LastLightCount, this->GetSettings(), ren,
                            this->Parent);
    return this->Shading.NeedsRebuild(&cellBO, rebuild);
  }

  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override
  {
    const primitiveInfo& info = this->PrimitiveInfo[this->LastBoundBO];
    this->Shading.SetLights(info.LastLightComplexity, info.LastLightCount, this->GetSettings(), ren,
                            this->Parent);
    this->Shading.ReplaceShaderValues(
      shaders, this->Shading.GetFragmentImplementation(),
      [&](std::map<vtkShader::Type, vtkShader*>& s)
      { this->Superclass::ReplaceShaderValues(s, ren, act); },
      this->Parent);
  }

  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
    this->Shading.SetUniforms(cellBO.Program, this->GetSettings(), ren, act);
    planetshading::SetVertexModelUniforms(cellBO.Program, this->VBOs);
  }

  /// VTK's buffers of one block, from the view the shading wants, plus the
  /// tangent frames when the normal map uses them (the composite helper does
  /// not upload MapDataArrayToVertexAttribute's arrays).
  void AppendOneBufferObject(vtkRenderer* ren, vtkActor* act, vtkCompositeMapperHelperData* hdata,
                             vtkIdType& offset, std::vector<unsigned char>& colors,
                             std::vector<float>& normals) override
  {
    vtkPolyData* mesh = hdata->Data;
    vtkIdType reused = 0, total = 0;
    const bool shared = mesh->GetPoints() &&
      this->VBOs->ArrayExists("vertexMC", mesh->GetPoints()->GetData(), reused, total);
    if (this->Frames && !shared && mesh->GetNumberOfPoints() > 0)
    {
      vtkPlanetMapper* settings = this->GetSettings();
      vtkPointData* pd = mesh->GetPointData();
      this->VBOs->AppendDataArray("planetTangentMC", pd->GetArray(settings->GetTangentArrayName()),
                                  VTK_FLOAT);
      if (this->Frames == 3)
      {
        this->VBOs->AppendDataArray("planetBinormalMC",
                                    pd->GetArray(settings->GetBinormalArrayName()), VTK_FLOAT);
      }
    }
    // VTK's helper uploads the texture coordinates only for the actor's own
    // textures: tiled layers alone read them too.
    vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
    if (!shared && uv && !this->HaveTextures(act) && this->Shading.ReadsMeshTextureCoordinates())
    {
      this->VBOs->AppendDataArray("tcoord", uv, VTK_FLOAT);
    }
    vtkSmartPointer<vtkPolyData> view = planetshading::LayerShading::BufferView(mesh);
    hdata->Data = view ? view.Get() : mesh;
    this->Superclass::AppendOneBufferObject(ren, act, hdata, offset, colors, normals);
    hdata->Data = mesh;
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    this->Shading.ReleaseGraphicsResources(window);
    this->Superclass::ReleaseGraphicsResources(window);
  }

private:
  int Frames = 0; // tangent attributes uploaded: 0, 3 (with binormals) or 4

  vtkCompositePlanetMapperHelper(const vtkCompositePlanetMapperHelper&) = delete;
  void operator=(const vtkCompositePlanetMapperHelper&) = delete;
};
vtkStandardNewMacro(vtkCompositePlanetMapperHelper);

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkCompositePlanetMapper);

vtkCompositePlanetMapper::vtkCompositePlanetMapper()
  : PlanetMapper(vtkSmartPointer<vtkPlanetMapper>::New())
  , Internals(new vtkInternals)
{
}

vtkCompositePlanetMapper::~vtkCompositePlanetMapper() = default;

//------------------------------------------------------------------------------
vtkPlanetMapper* vtkCompositePlanetMapper::GetPlanetMapper() const
{
  return this->PlanetMapper;
}

void vtkCompositePlanetMapper::SetPlanetMapper(vtkPlanetMapper* settings)
{
  vtkPlanetMapper* next = settings ? settings : vtkPlanetMapper::New();
  if (next != this->PlanetMapper)
  {
    this->PlanetMapper = next;
    this->Modified();
  }
  if (!settings)
  {
    next->Delete(); // the smart pointer holds it
  }
}

//------------------------------------------------------------------------------
void vtkCompositePlanetMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  this->Internals->ReportedThisRender.clear();
  this->PlanetMapper->PrepareTiles(ren); // once for all blocks
  this->Superclass::Render(ren, act);
  this->PlanetMapper->FinishTiles();
}

//------------------------------------------------------------------------------
vtkCompositeMapperHelper2* vtkCompositePlanetMapper::CreateHelper()
{
  return vtkCompositePlanetMapperHelper::New();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkCompositePlanetMapper::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->PlanetMapper->GetMTime());
}

//------------------------------------------------------------------------------
std::string vtkCompositePlanetMapper::GetLayerKey() const
{
  std::string keys;
  for (const auto& helper : this->Helpers)
  {
    keys += (keys.empty() ? "" : "; ") +
      static_cast<vtkCompositePlanetMapperHelper*>(helper.second)->Shading.GetKey();
  }
  return keys;
}

//------------------------------------------------------------------------------
bool vtkCompositePlanetMapper::GetLayerUsed(int layer) const
{
  return std::any_of(this->Helpers.begin(), this->Helpers.end(),
                     [layer](const std::pair<const std::string, vtkCompositeMapperHelper2*>& h)
                     {
                       return static_cast<vtkCompositePlanetMapperHelper*>(h.second)
                         ->Shading.GetLayerUsed(layer);
                     });
}

//------------------------------------------------------------------------------
void vtkCompositePlanetMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PlanetMapper (settings):\n";
  this->PlanetMapper->PrintSelf(os, indent.GetNextIndent());
  os << indent << "LayerKey: " << this->GetLayerKey() << "\n";
}
