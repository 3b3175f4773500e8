// The planet shading that a VTK OpenGL polydata mapper adds to VTK's own: which
// layers a render uses, the packed textures, the shader code and its uniforms
// (a private unit of the module).
//
// vtkPlanetMapper owns one; so does each block helper of
// vtkCompositePlanetMapper, whose blocks are drawn by vtkCompositeMapperHelper2
// subclasses and not by vtkPlanetMapper. The mapper that owns it keeps what is
// its own (vertex attribute mapping, buffer building, VTK's Replace* pass) and
// asks this class the rest. The settings (gains, photometry, atmosphere, ...)
// are read from a vtkPlanetMapper at each call.
#ifndef PlanetLayerShading_h
#define PlanetLayerShading_h

#include "PlanetAtmosphereTextures.h"
#include "vtkNew.h"
#include "vtkPlanetMapper.h"
#include "vtkPlanetShaderComposer.h"
#include "vtkShader.h"
#include "vtkSmartPointer.h"

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

class vtkActor;
class vtkObject;
class vtkPolyData;
class vtkProperty;
class vtkRenderer;
class vtkShaderProgram;
class vtkTexture;
class vtkWindow;

namespace planetshading
{
/// Whether a layer holds colours (sRGB) rather than data (linear).
bool IsColourLayer(int layer);

class LayerShading
{
public:
  LayerShading();
  ~LayerShading();

  /**
   * Finds this render's layers from the property's textures and the meshes
   * to be drawn (all must have what a layer needs), sets the textures' colour
   * space, packs masks, and sets up the composer. `bounds` are the whole
   * planet's (for the atmosphere's radius check: a composite's blocks may be
   * drawn by several helpers). Warns through `reporter`, once per distinct
   * warning, and not when `reportedThisRender` (the warnings other shadings
   * of the same mapper gave in this render) has it. Returns the tangent
   * attributes the meshes should upload: 0 none, 3 tangents + binormals, 4
   * tangents with handedness. `colouring` is the mapper whose scalar
   * colours VTK draws (the settings, or a composite mapper's helper): with
   * them the data layer is on, unless the settings' mode is
   * DATA_MULTIPLIES_DAY.
   */
  int Update(vtkPlanetMapper* settings, vtkMapper* colouring, vtkProperty* property,
             const std::vector<vtkPolyData*>& meshes, const double bounds[6], vtkObject* reporter,
             std::set<std::string>* reportedThisRender = nullptr);

  ///@{
  /// Binds / unbinds this render's packed textures (the property binds its own).
  void RenderPacks(vtkRenderer* renderer);
  void PostRenderPacks(vtkRenderer* renderer);
  ///@}

  /**
   * The lookup table the mapper `colouring` should map its scalars with
   * while it builds its buffers: `table`, or for the data layer a copy with
   * NaN (and, as the settings say, values outside the range) transparent.
   * Warns once through `reporter` when the table cannot be made transparent.
   */
  vtkScalarsToColors* DataLookupTable(vtkPlanetMapper* settings, vtkScalarsToColors* table,
                                      vtkObject* reporter);

  /// VTK's textures of the actor less the layers without an image, with the packs swapped in.
  void FilterTextures(std::vector<std::pair<vtkTexture*, std::string>>& textures) const;

  /**
   * Records the primitive's lights (from VTK's PrimitiveInfo) for the shader
   * key, and the settings' sun light: its index among the lights VTK
   * uploads (the renderer's switched-on lights, in order), or all lights
   * when there is none. A sun light that is not on in `renderer` warns once
   * through `reporter` and the planet takes all lights.
   */
  void SetLights(int lightComplexity, int lightCount, vtkPlanetMapper* settings,
                 vtkRenderer* renderer, vtkObject* reporter);

  /// Whether the shader of `primitive` must be rebuilt (VTK's answer, or a new layer key).
  bool NeedsRebuild(const void* primitive, bool vtkRebuild);

  /// The fragment code of the layers.
  std::string GetFragmentImplementation() const;

  /**
   * Inserts the layer code around VTK's own Replace* pass (`vtkPass`), then
   * compiles the program as VTK will (VTK 9.1 crashes on a program that does
   * not compile). When a tag is missing or the program does not compile: one
   * error through `reporter` and VTK's own shading (the sources are restored
   * and `vtkPass` runs on them).
   */
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*>& shaders,
                           const std::string& fragmentCode,
                           const std::function<void(std::map<vtkShader::Type, vtkShader*>&)>& vtkPass,
                           vtkObject* reporter);

  /// Uploads the settings' uniforms that the program uses.
  void SetUniforms(vtkShaderProgram* program, vtkPlanetMapper* settings, vtkRenderer* renderer,
                   vtkActor* actor);

  void ReleaseGraphicsResources(vtkWindow* window);

  std::string GetKey() const;
  bool GetLayerUsed(int layer) const;
  /// Whether this render's layers read the mesh's texture coordinates (a layer on mesh uv).
  bool ReadsMeshTextureCoordinates() const;
  std::size_t GetNumberOfCachedPrograms() const { return this->CompiledPrograms.size(); }

  /**
   * The mesh as the buffers should see it, or null when `input` can be
   * uploaded as it is: without the TANGENTS attribute flag (VTK would upload it
   * as "tangentMC" for its own normal mapping, which this shading replaces) and
   * with 3-component texture coordinates cut to (u, v) (VTK declares none for 3).
   */
  static vtkSmartPointer<vtkPolyData> BufferView(vtkPolyData* input);

private:
  /// The warning for a mesh without usable frames for the normal map (or empty).
  static std::string CheckTangentFrames(vtkPlanetMapper* settings,
                                        const std::vector<vtkPolyData*>& meshes,
                                        bool& withHandedness);
  void UpdatePacks(bool pack, vtkTexture* textures[]);
  bool AnyTiled(std::initializer_list<int> layers) const;
  /**
   * The density for the cloud shadows' read, when packing and shadows are on:
   * in the night texture's alpha when the night image can take it without
   * loss and no normal map is used (light 0's shadow then shares the city
   * lights' read), else a one-channel map of its own.
   */
  void UpdateShadowMap(vtkPlanetMapper* settings, vtkTexture* textures[]);
  /**
   * Whether the day colour and the city lights come from one array texture
   * this render (vtkPlanetShaderComposer::SetDayNightInOneRead): packing on,
   * both layers of one size and sampling, no normal map, no ambient light on
   * the unlit side, and the night texture not holding the cloud shadows'
   * density.
   */
  void UpdateDayNight(vtkPlanetMapper* settings, vtkProperty* property, vtkTexture* textures[]);
  std::string UsedLayerNames() const;
  bool ProgramCompiles(std::map<vtkShader::Type, vtkShader*>& shaders, const std::string& layers,
                       vtkObject* reporter);

  struct DataColours; // the data layer's lookup table
  std::unique_ptr<DataColours> Data;
  std::string DataWarning; // the last one given
  struct Packs; // the masks in the day's, the clouds' and the night's alpha
  std::unique_ptr<Packs> Packed;
  vtkTexture* PackedDay = nullptr; // this render's packs (owned by Packed)
  vtkTexture* PackedClouds = nullptr;
  vtkTexture* ShadowMap = nullptr; // this render's shadow density (owned by Packed)
  vtkTexture* PackedNight = nullptr; // the city lights with the shadow density in alpha
  bool DayNightArray = false;        // day and night in Packed's array this render
  int DayNightUnit = -1;             // its texture unit while bound
  vtkNew<vtkPlanetShaderComposer> Composer;
  bool LayerUsed[vtkPlanetMapper::NUMBER_OF_LAYERS] = {};
  // This render's tiled layers' caches (the settings mapper's), or null.
  TileCache* Tiles[vtkPlanetMapper::NUMBER_OF_LAYERS] = {};
  // The PRECOMPUTED atmosphere's tables, bound around each render.
  vtkPlanetAtmosphere* Air = nullptr;
  AtmosphereTextures AirTables;
  const void* ReportedSunLight = nullptr; // a sun light not on in the renderer, warned once
  std::string LastWarning;
  std::map<const void*, std::string> BuiltKeys;
  // Hash of a program's sources -> whether it compiles; cleared when full.
  std::map<std::size_t, bool> CompiledPrograms;
};
} // namespace planetshading

#endif
