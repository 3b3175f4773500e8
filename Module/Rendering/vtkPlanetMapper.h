/**
 * @class   vtkPlanetMapper
 * @brief   renders a planet with day colour, city lights, clouds and normal maps
 *
 * vtkPlanetMapper is a vtkOpenGLPolyDataMapper that replaces VTK's lighting
 * with layered planet shading, injected into VTK's own shader templates
 * through the Replace* hooks, so everything else VTK does (picking, clipping,
 * depth peeling, lights, camera) keeps working.
 *
 * Layers are textures on the actor's vtkProperty, under these names:
 *
 * | layer | texture name | colour space | what it does |
 * |---|---|---|---|
 * | DAY | "planetDay" | sRGB | surface colour, lit with Blinn-Phong |
 * | NIGHT | "planetNight" | sRGB | emissive city lights, only on the night side |
 * | CLOUDS | "planetClouds" | sRGB | cloud colour, lit by the geometric normal |
 * | CLOUD_MASK | "planetCloudMask" | linear | cloud density (red channel), 0..1 |
 * | NORMAL_MAP | "planetNormal" | linear | tangent-space normal map, n = (rgb - 128) / 127 |
 * | SPECULAR_MASK | "planetSpecularMask" | linear | water mask (red channel): 1 water, 0 land |
 *
 * Why property textures: they are how VTK users already attach textures
 * (vtkProperty::SetTexture, as for VTK's own "albedoTex"/"normalTex"), VTK
 * uploads, binds and releases them and declares their samplers, and one mapper
 * can then draw several planets with different actors. SetLayerTexture() sets
 * one with the layer's colour space and sampling; the mapper also sets the
 * colour space on the textures it finds (UseSRGBColorSpace on for colour
 * layers, off for the mask and the normal map), because the shading is done in
 * linear light and encoded to sRGB once at the end. On textures whose images
 * are not 8-bit it also sets ColorModeToDirectScalars: VTK 9.1 would otherwise
 * map them through a false-colour lookup table (16-bit values are read as
 * value / 65535, float ones as they are). Colour layers hold sRGB values
 * whatever their type; OpenGL's sRGB formats are 8-bit only, so for a 16-bit
 * or float colour image the shader decodes the sampled values itself (after
 * filtering, which for such images then happens on the encoded values).
 *
 * A layer that is absent puts no code in the shader and no data on the GPU.
 * Without a mask the cloud density is the cloud texture's alpha when it has 4
 * components, otherwise its luminance (of the stored sRGB values, so a grey
 * cloud image is its own density). Density 1 shows only the lit clouds, 0 the
 * surface and city lights exactly as without clouds.
 *
 * Input: one vtkPolyData with point texture coordinates of 2 components, or
 * 3 (their u and v are used, as readers and vtkTransformTextureCoords make
 * them). Without usable texture coordinates every layer is ignored with one
 * warning and the mesh is lit in the property's colour. Scalar colours
 * (ScalarVisibility with point or cell scalars, through the lookup table with
 * all of VTK's colouring switches) are the data layer: blended over the day
 * colour and lit like it (see SetDataLayerMode). Cell normals alone light
 * with the facet normals.
 * A composite input (vtkMultiBlockDataSet) draws nothing: the mapper says so
 * once with an error; draw it with vtkCompositePlanetMapper, or merge its
 * blocks first (vtkCompositeDataGeometryFilter).
 *
 * Lighting: every light of the renderer (headlight, directional, positional
 * and spot scene lights) with the property's ambient, diffuse, specular and
 * specular power; the specular term uses the half vector (Blinn-Phong). City
 * lights appear where all lights are below the geometric horizon, fading in
 * over a twilight band (TwilightWidth) that ends at the terminator, so they are
 * never on the lit side.
 *
 * Normal map: needs point normals and tangent frames on the mesh, as
 * vtkTangentSpaceFilter makes them: 3-component "Tangents" plus "Binormals",
 * or 4-component tangents with handedness. The vertex shader builds the
 * transpose of (T B N) in view coordinates and moves the vertex-to-light and
 * vertex-to-eye vectors into tangent space; the fragment shader lights with the
 * normal read from the map. The tangent attributes are uploaded only while a
 * normal map is present. A normal map on a mesh without frames is ignored with
 * a warning (the vertex normal is used), never drawn black.
 *
 * Changing the layers (adding or removing a texture, changing the lights)
 * rebuilds the shader on the next render; an unchanged layer set reuses the
 * compiled program. Before VTK compiles a new program the mapper compiles its
 * vertex and fragment shaders itself (VTK 9.1 crashes on a program that does
 * not compile): on failure one error quotes the compiler and the failing
 * lines, and that program is drawn with VTK's own shading. The mapper keeps
 * at most MaximumCachedPrograms such results. The parameters below are uniforms: changing them does
 * not rebuild shaders or buffers.
 *
 * @sa vtkTangentSpaceFilter vtkPlanetShaderComposer vtkCompositePlanetMapper
 */

#ifndef vtkPlanetMapper_h
#define vtkPlanetMapper_h

#include "PlanetShadingRenderingModule.h" // for export macro
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#include <map>     // for std::map
#include <memory>  // for std::unique_ptr
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkLight;
class vtkPlanetAtmosphere;
class vtkProperty;
class vtkTexture;
namespace planetshading
{
class LayerShading;
class TileCache;
}
class vtkPlanetTileProvider;

class PLANETSHADINGRENDERING_EXPORT vtkPlanetMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkPlanetMapper* New();
  vtkTypeMacro(vtkPlanetMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Layers
  {
    DAY = 0,
    NIGHT = 1,
    CLOUDS = 2,
    CLOUD_MASK = 3,
    NORMAL_MAP = 4,
    SPECULAR_MASK = 5,
    NUMBER_OF_LAYERS = 6
  };

  /// The vtkProperty texture name of a layer ("planetDay", ...), or null.
  static const char* GetTextureName(int layer);

  /**
   * Puts `texture` on `property` as `layer` (null removes the layer), with the
   * layer's colour space, linear interpolation, mipmaps and repeat in u.
   */
  static void SetLayerTexture(vtkProperty* property, int layer, vtkTexture* texture);

  ///@{
  /**
   * A layer read from tiles instead of a texture (null, the default: the
   * property's texture, if any), for maps far larger than a texture can
   * hold (vtkPlanetTileSource reads any raster GDAL reads). The shader reads
   * it through a virtual texture: a page table and a cache of TileCacheSize
   * MiB; the tiles a view shows are found by the render's own fragments and
   * read on TileLoaderThreads threads, TileUploadsPerRender of them uploaded
   * per render, the least recently shown evicted. A render never waits for
   * a read: where a tile is not resident yet, the nearest resident coarser
   * level is shown (the levels of two tiles or fewer are read when the map opens), and the
   * view sharpens over the next renders (GetTilesComplete says when it is
   * done; WaitForTiles blocks until the loaders have read what was asked
   * for). Tiles win over the property's texture of the same layer. A tiled
   * layer is never packed with another (SetPackLayers): each reads its own
   * tiles. Needs OpenGL 4.2 (image load/store).
   */
  void SetLayerTiles(int layer, vtkPlanetTileProvider* tiles);
  vtkPlanetTileProvider* GetLayerTiles(int layer) const;
  ///@}

  ///@{
  /**
   * Budgets of each tiled layer: GPU memory of the tile cache in MiB (default
   * 256), CPU memory of the tiles read and waiting for upload in MiB
   * (default 64), uploads per render (default 16) and loader threads
   * (default 2).
   */
  vtkSetClampMacro(TileCacheSize, int, 4, 4096);
  vtkGetMacro(TileCacheSize, int);
  vtkSetClampMacro(TileMemorySize, int, 1, 65536);
  vtkGetMacro(TileMemorySize, int);
  vtkSetClampMacro(TileUploadsPerRender, int, 1, 4096);
  vtkGetMacro(TileUploadsPerRender, int);
  vtkSetClampMacro(TileLoaderThreads, int, 1, 64);
  vtkGetMacro(TileLoaderThreads, int);
  ///@}

  ///@{
  /**
   * Seconds before a tile that failed to read is read again (default 10):
   * a remote map's server may be back. The first failure is reported once
   * (with its reason); later ones are counted until a read succeeds.
   */
  vtkSetClampMacro(TileRetryInterval, double, 0.0, 1e6);
  vtkGetMacro(TileRetryInterval, double);
  ///@}

  ///@{
  /**
   * A tiled layer's state after the last render: tiles resident in the GPU
   * cache, tiles the view asked for that are not resident yet, tiles that
   * failed to read (their parent level is shown; retried after 10 s), tiles
   * read since the map opened, and the bytes of the GPU cache (with its page
   * table and request image) and of the tiles waiting for upload, now and at
   * most. 0 for a layer without tiles.
   */
  int GetNumberOfResidentTiles(int layer) const;
  int GetNumberOfPendingTiles(int layer) const;
  int GetNumberOfFailedTiles(int layer) const;
  int GetNumberOfTileSlots(int layer) const;
  long long GetNumberOfTilesRead(int layer) const;
  long long GetTileCacheBytes(int layer) const;
  long long GetTileMemoryBytes(int layer) const;
  long long GetPeakTileMemoryBytes(int layer) const;
  ///@}

  /**
   * Whether the last render showed every tile it asked for (no layer has
   * pending tiles). While tiles are pending, each render ends with a
   * vtkCommand::ProgressEvent (the share of the asked-for tiles shown), and
   * with one of 1 when the view is complete.
   */
  bool GetTilesComplete() const;

  /// Blocks until the loader threads of every tiled layer are idle.
  void WaitForTiles();

  ///@{
  /// Brightness of the city lights (default 1).
  void SetNightLightGain(double gain);
  double GetNightLightGain() const { return this->NightLightGain; }
  ///@}

  ///@{
  /**
   * Width of the twilight band in which city lights fade in, as the cosine of
   * the sun's elevation below the horizon (default 0.1, about 6 degrees).
   * Clamped to [1e-4, 1].
   */
  void SetTwilightWidth(double width);
  double GetTwilightWidth() const { return this->TwilightWidth; }
  ///@}

  ///@{
  /// Scale of the normal map's tangential components (default 1, 0 = flat).
  void SetNormalMapStrength(double strength);
  double GetNormalMapStrength() const { return this->NormalMapStrength; }
  ///@}

  ///@{
  /**
   * Green channel convention of the normal map: true (default) for OpenGL
   * maps, green = +v (+Y up); false for DirectX maps, green = -v.
   */
  void SetNormalMapGreenUp(bool up);
  bool GetNormalMapGreenUp() const { return this->NormalMapGreenUp; }
  ///@}

  ///@{
  /**
   * Ocean glint: a specular highlight of its own colour and power only where
   * the water mask says water (1), none on land (0), added to the surface
   * under the clouds (and darkened by their shadows). The mask is the
   * SPECULAR_MASK layer, or, with GlintFromDayAlpha on, the day texture's
   * alpha when the day image has 4 components: no extra texture read, which
   * is what keeps the glint cheap (an sRGB texture keeps its alpha linear).
   * Without either, no glint code. Defaults: colour (0.50, 0.44, 0.40) and
   * power 120 (Celestia's Earth), linear. The property's own specular still
   * applies everywhere: set it to 0 for water-only highlights.
   */
  void SetGlintColor(double r, double g, double b);
  void GetGlintColor(double rgb[3]) const;
  void SetGlintPower(double power);
  double GetGlintPower() const { return this->GlintPower; }
  void SetGlintFromDayAlpha(bool fromAlpha);
  bool GetGlintFromDayAlpha() const { return this->GlintFromDayAlpha; }
  ///@}

  ///@{
  /**
   * Spherical texture coordinates: computed per fragment from the surface
   * direction in model space instead of read from the mesh, so that any
   * closed mesh around the planet's centre (an icosphere, vtkSphereSource, a
   * loaded model, with or without texture coordinates) draws the layers
   * without a seam line or pinched poles. The mapping is equirectangular, as
   * on vtkTexturedSphereSource: north along the model's +z, u = longitude
   * from +x towards +y over 360 degrees (u = 0 at +x), v = 0.5 + latitude /
   * 180, so the bundled maps (180 W at their left edge) put 180 W at +x. At
   * the wrap each pixel quad picks the form of u that does not jump inside it
   * (Tarini 2012), so the mip level stays right. The normal map then uses the
   * sphere's east/north frame: no tangent arrays needed. Default off (the
   * mesh's texture coordinates).
   */
  void SetSphericalTextureCoordinates(bool spherical);
  bool GetSphericalTextureCoordinates() const { return this->SphericalTextureCoordinates; }
  ///@}

  ///@{
  /**
   * With spherical texture coordinates: the map longitude, in degrees, that
   * lies along the model's +x (default -180, as vtkTexturedSphereSource puts
   * a map's left edge there). Meshes in geographic coordinates, as VTK's
   * NetCDF readers make them with SphericalCoordinates on (longitude 0 along
   * +x, 90 E along +y), take 0, so that the texture layers lie under their
   * data. For a map whose left edge is not 180 W, add that edge's longitude
   * plus 180. Only the default puts no code of its own in the shader.
   */
  void SetSphericalLongitudeAtX(double longitude);
  double GetSphericalLongitudeAtX() const { return this->SphericalLongitudeAtX; }
  ///@}

  ///@{
  /**
   * Cloud shadows: how much a cloud of density 1 darkens the sunlit surface
   * under it, 0 to 1 (default 0: off, no shadow code in the shader). The
   * shadow falls where the ray from the surface point towards each light
   * crosses the cloud shell at CloudHeight (exact ray-shell intersection), so
   * it moves away from the sun as the sun gets lower, stays finite at the
   * terminator, and there is none on the night side. Needs the cloud layer;
   * the cloud texture's coordinates must be equirectangular (longitude and
   * latitude, any origin of u), as on vtkTexturedSphereSource. One cloud
   * read per light; with packing on, the first light's read is shared with
   * the city lights' (see SetPackLayers), which costs no read at all.
   */
  void SetCloudShadowStrength(double strength);
  double GetCloudShadowStrength() const { return this->CloudShadowStrength; }
  ///@}

  ///@{
  /**
   * Height of the cloud shell and physical radius of the planet, in the same
   * unit (defaults 7 and 6371: kilometres on the Earth). Only their ratio is
   * used: the mesh's own size does not matter.
   */
  void SetCloudHeight(double height);
  double GetCloudHeight() const { return this->CloudHeight; }
  void SetPlanetRadius(double radius);
  double GetPlanetRadius() const { return this->PlanetRadius; }
  ///@}

  /// How the surface scatters light: the diffuse term of every light.
  enum PhotometricModels
  {
    /// mu0 (the cosine of the incidence angle): the default, right for the Earth.
    LAMBERT = 0,
    /**
     * McEwen's Lunar-Lambert law (1991, 1996), as USGS ISIS implements it:
     * mu0 ((1 - L) + 2 L / (mu0 + mu)), mu the cosine of the emission angle,
     * L = 1 - 0.019 a + 2.42e-4 a^2 - 1.46e-6 a^3 from the phase angle a in
     * degrees (clamped at 0 beyond about 108). For the Moon and Mars: the
     * full Moon is evenly bright to its limb, as observed, where Lambert
     * darkens it to zero.
     */
    LUNAR_LAMBERT = 1,
    /// Lommel-Seeliger, the L = 1 case: 2 mu0 / (mu0 + mu).
    LOMMEL_SEELIGER = 2
  };

  ///@{
  /**
   * The photometric model (default LAMBERT: no code of its own, today's
   * images). Changing it rebuilds the shader on the next render, not the
   * buffers. Clamped to the models above.
   */
  void SetPhotometry(int model);
  int GetPhotometry() const { return this->Photometry; }
  void SetPhotometryToLambert() { this->SetPhotometry(LAMBERT); }
  void SetPhotometryToLunarLambert() { this->SetPhotometry(LUNAR_LAMBERT); }
  void SetPhotometryToLommelSeeliger() { this->SetPhotometry(LOMMEL_SEELIGER); }
  ///@}

  ///@{
  /**
   * The atmosphere seen over the surface (aerial perspective; default none:
   * no code, no uniforms, the images unchanged). The sun (SunLight, or light 0) reaches the
   * ground through the air, and the surface is seen through it: colour times
   * the view ray's transmittance plus the light the air scatters, then the
   * atmosphere's exposure and tone curve (see vtkPlanetAtmosphere). Draw the
   * sky around the limb with a vtkPlanetAtmosphereMapper on the same
   * atmosphere. Needs light. The mesh's radius (from its bounds) should be
   * the atmosphere's ModelRadius (or the atmosphere takes it from the mesh:
   * vtkPlanetAtmosphere::SetModelRadiusFromData): the mapper warns once when they differ by
   * more than 2 %. Changing the atmosphere's parameters changes uniforms
   * only.
   */
  void SetAtmosphere(vtkPlanetAtmosphere* atmosphere);
  vtkPlanetAtmosphere* GetAtmosphere() const;
  ///@}

  ///@{
  /**
   * The sun: one of the renderer's lights that alone lights the planet
   * (default none: all the renderer's lights do, light 0 being the sun for
   * the atmosphere, the city lights' terminator and the cloud shadows). A
   * scene with a light kit (ParaView's) or a headlight keeps them for other
   * actors, and the planet still has a night side. The light must be in the
   * renderer and on; otherwise one warning, and all lights. Setting it
   * rebuilds the shader (the other lights leave its code).
   */
  void SetSunLight(vtkLight* light);
  vtkLight* GetSunLight() const;
  ///@}

  ///@{
  /**
   * Packing (default on): a mask layer that has the size of its colour layer
   * rides in that layer's alpha, so the shader reads one texture instead of
   * two: the water mask (SPECULAR_MASK) in the day texture, the cloud density
   * (CLOUD_MASK) in the cloud texture. An sRGB texture keeps its alpha
   * linear, so an 8-bit mask is packed exactly; the pack is made at upload
   * and remade when a source image or texture changes. Layers stay separate
   * when packing would lose or change anything: images that are not 8-bit,
   * different sizes, a colour image with its own alpha. The layers are set
   * as before; GetLayerKey() shows what the shader reads ("clouds(alpha)").
   *
   * With cloud shadows, the density they read is packed too: into the night
   * texture's alpha when the night image can take it (8-bit, no alpha of its
   * own, the density's size, sampled as the clouds are) and no normal map is
   * used, else into a one-channel texture of its own. In the night alpha,
   * the first light's shadow comes from the city lights' own read: the lit
   * side needs the shadow and no city lights, the other side the reverse
   * ("cloud shadows(night alpha)" in the key). Where a 2x2 pixel block
   * straddles the terminator, that read's mip level is coarser; those pixels
   * get almost no light (TestPlanetLayerPacking measures them).
   *
   * Without that, the day and night layers go into one two-layer array
   * texture when they have the same size and sampling (8-bit RGB or RGBA
   * images), and each fragment reads one layer: the night where no light is
   * above the geometric horizon, the day elsewhere ("night(day's read)" in
   * the key). It is exact because the city lights are 0 wherever a light is
   * above the horizon, and the day colour gets no light where none is: so it
   * is taken only without an ambient term (the property's Ambient or
   * AmbientColor 0, VTK's default) and without a normal map. On llvmpipe
   * this takes a fifth or more off the full Earth's frame
   * (docs/benchmarks.md).
   */
  void SetPackLayers(bool pack);
  bool GetPackLayers() const { return this->PackLayers; }
  ///@}

  /// How scalar colours (the data layer) combine with the planet's layers.
  enum DataLayerModes
  {
    /**
     * The default: the colour VTK maps the scalars to through the lookup
     * table is blended over the day colour with DataOpacity (times the
     * colour's own alpha) and lit by the sun as the surface is: under the
     * clouds, the city lights and the air. Colours are taken as display
     * (sRGB) values, so a fully lit datum shows the table's colour.
     */
    DATA_BELOW_CLOUDS = 0,
    /// As DATA_BELOW_CLOUDS, but over the clouds and the city lights (still lit, under the air).
    DATA_ABOVE_CLOUDS = 1,
    /**
     * VTK's own way: the scalar colours take the place of the property's
     * diffuse colour and so multiply the day layer, as VTK's textures
     * modulate the colour; like the property's colours they are taken as
     * linear factors (a tint, not a colour map).
     */
    DATA_MULTIPLIES_DAY = 2
  };

  ///@{
  /**
   * The data layer: how scalar colours combine with the layers (default
   * DATA_BELOW_CLOUDS). Without scalar colours (ScalarVisibility off, or no
   * scalars) there is no data layer: no code and no change to the image.
   * Changing the mode rebuilds the shader and remaps the colours.
   */
  void SetDataLayerMode(int mode);
  int GetDataLayerMode() const { return this->DataLayerMode; }
  ///@}

  ///@{
  /**
   * The data layer's opacity over the day colour, 0 to 1 (default 1), a
   * uniform. The colour's own alpha (the lookup table's, and the property's
   * opacity) multiplies it; the surface under a datum of opacity 1 is not seen.
   */
  void SetDataOpacity(double opacity);
  double GetDataOpacity() const { return this->DataOpacity; }
  ///@}

  ///@{
  /**
   * Where the data has no value, the day colour shows: NaN is transparent
   * (default on), and with DataTransparentOutsideRange (default off, VTK's
   * clamping to the ends' colours) so are values below and above the scalar
   * range. Done on a copy of the lookup table (the user's is not changed):
   * NaN for a vtkLookupTable or vtkColorTransferFunction, the range for a
   * vtkLookupTable; another table is used as it is, with one warning.
   * Changing either remaps the colours.
   */
  void SetDataNanTransparent(bool transparent);
  bool GetDataNanTransparent() const { return this->DataNanTransparent; }
  void SetDataTransparentOutsideRange(bool transparent);
  bool GetDataTransparentOutsideRange() const { return this->DataTransparentOutsideRange; }
  ///@}

  ///@{
  /// Point arrays with the tangent frames (defaults "Tangents", "Binormals").
  vtkSetStringMacro(TangentArrayName);
  vtkGetStringMacro(TangentArrayName);
  vtkSetStringMacro(BinormalArrayName);
  vtkGetStringMacro(BinormalArrayName);
  ///@}

  /**
   * The layer set and lights the last render used, e.g.
   * "day+night+clouds(mask)|lights 3x1" (see vtkPlanetShaderComposer::GetKey).
   */
  std::string GetLayerKey() const;

  ///@{
  /// The input's bounds (and, once, an error when the input is a composite dataset).
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }
  ///@}

  /// Whether the last render drew `layer` (a normal map without frames is not).
  bool GetLayerUsed(int layer) const;

  /**
   * How many programs' compile results the mapper keeps (at most
   * MaximumCachedPrograms; VTK's render window keeps the programs themselves).
   */
  std::size_t GetNumberOfCachedPrograms() const;
  static constexpr std::size_t MaximumCachedPrograms = 64;

protected:
  vtkPlanetMapper();
  ~vtkPlanetMapper() override;

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  /// VTK's textures of the actor, less the planet layers that have no image.
  std::vector<std::pair<vtkTexture*, std::string>> GetTextures(vtkActor* actor) override;
  /// Errors once for a composite input, which VTK would draw as nothing, silently.
  void ReportCompositeInput();
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  /**
   * Our code in VTK's shaders. The program is compiled as VTK will (once per
   * distinct source) before VTK does, because VTK 9.1 crashes on a program
   * that does not compile; when it fails: one error with the layer set, the
   * compiler's log and the failing lines, and VTK's own shading for it.
   */
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  /// The fragment code of the layers (the composer's; a seam for tests).
  virtual std::string GetLayerFragmentCode();
  /// Maps or unmaps the tangent attributes (0, 3 or 4 components) so they are uploaded only when used.
  void UpdateTangentAttributes(int components);

  double NightLightGain = 1.0;
  double TwilightWidth = 0.1;
  double NormalMapStrength = 1.0;
  bool NormalMapGreenUp = true;
  int Photometry = LAMBERT;
  double GlintColor[3] = { 0.50, 0.44, 0.40 };
  double GlintPower = 120.0;
  bool GlintFromDayAlpha = false;
  bool SphericalTextureCoordinates = false;
  double SphericalLongitudeAtX = -180.0;
  double CloudShadowStrength = 0.0;
  double CloudHeight = 7.0;
  double PlanetRadius = 6371.0;
  char* TangentArrayName = nullptr;
  char* BinormalArrayName = nullptr;
  vtkSmartPointer<vtkPlanetAtmosphere> Atmosphere;
  vtkSmartPointer<vtkLight> SunLight;
  bool PackLayers = true;
  int DataLayerMode = DATA_BELOW_CLOUDS;
  double DataOpacity = 1.0;
  bool DataNanTransparent = true;
  bool DataTransparentOutsideRange = false;

  // Layers, packs, shader code and uniforms (shared with vtkCompositePlanetMapper).
  std::unique_ptr<planetshading::LayerShading> Shading;
  friend class planetshading::LayerShading; // reads the tile caches
  friend class vtkCompositePlanetMapper;    // prepares them for its blocks

  /**
   * Prepares the tiled layers for this render (TileCache::BeginRender): the
   * ones that can be drawn are in ReadyTiles. Before the layers' Update.
   */
  void PrepareTiles(vtkRenderer* ren);
  /// After the draws: reads back the tiles the render asked for (TileCache::EndRender).
  void FinishTiles();
  vtkSmartPointer<vtkPlanetTileProvider> LayerTiles[NUMBER_OF_LAYERS];
  std::unique_ptr<planetshading::TileCache> TileCaches[NUMBER_OF_LAYERS];
  bool ReadyTiles[NUMBER_OF_LAYERS] = {};
  bool TilesWerePending = false; // the last render's view waited for tiles
  int TileCacheSize = 256;
  int TileMemorySize = 64;
  int TileUploadsPerRender = 16;
  int TileLoaderThreads = 2;
  double TileRetryInterval = 10.0;
  int MappedTangents = 0; // 0 none, 3 tangents + binormals, 4 tangents with handedness
  vtkWeakPointer<vtkDataObject> ReportedComposite; // the composite input last reported

private:
  vtkPlanetMapper(const vtkPlanetMapper&) = delete;
  void operator=(const vtkPlanetMapper&) = delete;
};

#endif
