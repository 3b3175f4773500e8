/**
 * @class   vtkPlanetShaderComposer
 * @brief   turns a set of planet layers and a light setup into GLSL
 *
 * vtkPlanetShaderComposer is the pure, OpenGL-free part of vtkPlanetMapper:
 * given which layers a scene has (day colour, night lights, clouds with or
 * without a density mask, normal map) and VTK's lighting complexity and light
 * count, it returns the GLSL that vtkPlanetMapper inserts into VTK's polydata
 * shader templates. The code comes from the snippets in the shaders/ folder,
 * embedded at build time; a layer that is off contributes no code at all.
 *
 * The vertex code goes at `//VTK::Light::Dec` and `//VTK::Light::Impl` of the
 * vertex shader (it needs `vertexVCVSOutput`, computed before it); the
 * fragment declarations at `//VTK::Light::Dec` (before VTK's light uniforms)
 * and the fragment code after VTK's own lighting, at `//VTK::Light::Impl`,
 * where it replaces VTK's result `fragOutput0`.
 *
 * @sa vtkPlanetMapper
 */

#ifndef vtkPlanetShaderComposer_h
#define vtkPlanetShaderComposer_h

#include "PlanetShadingRenderingModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class PLANETSHADINGRENDERING_EXPORT vtkPlanetShaderComposer : public vtkObject
{
public:
  static vtkPlanetShaderComposer* New();
  vtkTypeMacro(vtkPlanetShaderComposer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where the cloud density comes from when there is no mask texture.
  enum CloudDensitySources
  {
    DENSITY_FROM_LUMINANCE = 0, ///< luminance of the (sRGB) cloud colour
    DENSITY_FROM_ALPHA = 1      ///< alpha channel of the cloud texture
  };

  ///@{
  /// The layers (all off by default).
  vtkSetMacro(DayLayer, bool);
  vtkGetMacro(DayLayer, bool);
  vtkBooleanMacro(DayLayer, bool);
  vtkSetMacro(NightLayer, bool);
  vtkGetMacro(NightLayer, bool);
  vtkBooleanMacro(NightLayer, bool);
  vtkSetMacro(CloudLayer, bool);
  vtkGetMacro(CloudLayer, bool);
  vtkBooleanMacro(CloudLayer, bool);
  /// The density mask is used only together with the cloud layer.
  vtkSetMacro(CloudMaskLayer, bool);
  vtkGetMacro(CloudMaskLayer, bool);
  vtkBooleanMacro(CloudMaskLayer, bool);
  vtkSetMacro(NormalMapLayer, bool);
  vtkGetMacro(NormalMapLayer, bool);
  vtkBooleanMacro(NormalMapLayer, bool);
  ///@}

  ///@{
  /**
   * The colour layer's texture holds sRGB values that the GPU does not decode
   * (an image that is not 8-bit: OpenGL's sRGB formats are 8-bit only), so the
   * shader decodes them after sampling (default off: the GPU decodes).
   */
  vtkSetMacro(DecodeDayInShader, bool);
  vtkGetMacro(DecodeDayInShader, bool);
  vtkBooleanMacro(DecodeDayInShader, bool);
  vtkSetMacro(DecodeNightInShader, bool);
  vtkGetMacro(DecodeNightInShader, bool);
  vtkBooleanMacro(DecodeNightInShader, bool);
  vtkSetMacro(DecodeCloudsInShader, bool);
  vtkGetMacro(DecodeCloudsInShader, bool);
  vtkBooleanMacro(DecodeCloudsInShader, bool);
  ///@}

  ///@{
  /// Cloud density without a mask (default DENSITY_FROM_LUMINANCE).
  vtkSetClampMacro(CloudDensitySource, int, DENSITY_FROM_LUMINANCE, DENSITY_FROM_ALPHA);
  vtkGetMacro(CloudDensitySource, int);
  ///@}

  ///@{
  /**
   * Normal map frames: 4-component tangents with handedness (true), or
   * 3-component tangents plus a binormal attribute (false, default).
   */
  vtkSetMacro(TangentsWithHandedness, bool);
  vtkGetMacro(TangentsWithHandedness, bool);
  vtkBooleanMacro(TangentsWithHandedness, bool);
  ///@}

  /// How the surface scatters light (see vtkPlanetMapper::SetPhotometry).
  enum PhotometricModels
  {
    LAMBERT = 0,        ///< mu0, today's shading
    LUNAR_LAMBERT = 1,  ///< McEwen's Lunar-Lambert, L from the phase angle
    LOMMEL_SEELIGER = 2 ///< Lunar-Lambert with L = 1: 2 mu0 / (mu0 + mu)
  };

  ///@{
  /// The photometric model of the diffuse term (default LAMBERT).
  vtkSetClampMacro(Photometry, int, LAMBERT, LOMMEL_SEELIGER);
  vtkGetMacro(Photometry, int);
  ///@}

  ///@{
  /**
   * Ocean glint, from a water mask layer (SpecularMaskLayer) or from the day
   * texture's alpha (GlintFromDayAlpha, needs the day layer); the mask layer
   * wins when both are on. Needs light. Default off.
   */
  vtkSetMacro(SpecularMaskLayer, bool);
  vtkGetMacro(SpecularMaskLayer, bool);
  vtkBooleanMacro(SpecularMaskLayer, bool);
  vtkSetMacro(GlintFromDayAlpha, bool);
  vtkGetMacro(GlintFromDayAlpha, bool);
  vtkBooleanMacro(GlintFromDayAlpha, bool);
  ///@}

  ///@{
  /**
   * Texture coordinates computed per fragment from the surface direction in
   * model space (equirectangular, as vtkTexturedSphereSource maps them)
   * instead of the mesh's; the normal map then uses the sphere's east/north
   * frame and needs no tangent attributes. Default off.
   */
  vtkSetMacro(SphericalTextureCoordinates, bool);
  vtkGetMacro(SphericalTextureCoordinates, bool);
  vtkBooleanMacro(SphericalTextureCoordinates, bool);
  /// The spherical u turned by the uniform planetUAtX (default off: u = 0 at +x, no uniform).
  vtkSetMacro(ShiftedLongitude, bool);
  vtkGetMacro(ShiftedLongitude, bool);
  vtkBooleanMacro(ShiftedLongitude, bool);
  ///@}

  ///@{
  /**
   * Cloud shadows on the surface (needs the cloud layer and light; default
   * off). Adds each light's shadow offset to the vertex shader and one cloud
   * density read per light. With ShadowDensityMap on, that read is of the
   * one-channel texture "planetShadowMap" (the mapper makes it from the
   * density's source) instead of the cloud texture or mask. With
   * ShadowDensityInNightAlpha on (it needs the night layer and no normal
   * map, and takes precedence), the density is in the night texture's alpha,
   * and light 0's shadow comes from the city lights' own read: the lit side
   * needs the shadow and no city lights, the other side the reverse.
   */
  vtkSetMacro(CloudShadows, bool);
  vtkGetMacro(CloudShadows, bool);
  vtkBooleanMacro(CloudShadows, bool);
  vtkSetMacro(ShadowDensityMap, bool);
  vtkGetMacro(ShadowDensityMap, bool);
  vtkBooleanMacro(ShadowDensityMap, bool);
  vtkSetMacro(ShadowDensityInNightAlpha, bool);
  vtkGetMacro(ShadowDensityInNightAlpha, bool);
  vtkBooleanMacro(ShadowDensityInNightAlpha, bool);
  ///@}

  ///@{
  /**
   * The day colour and the city lights in one read: the 2D array texture
   * "planetDayNight" (layer 0 the day image, 1 the night image) instead of
   * two textures. Each fragment reads one layer: the night where no light is
   * above the geometric horizon, the day elsewhere. It is exact when the
   * unlit side shows no day colour (the ambient term 0, which the caller
   * ensures) and no normal map lights it, since the city lights' weight is 0
   * wherever a light is above the horizon: taken only with both layers on,
   * both decoded by the GPU, no normal map, and the cloud shadows' density
   * not in the night read. Default off.
   */
  vtkSetMacro(DayNightInOneRead, bool);
  vtkGetMacro(DayNightInOneRead, bool);
  vtkBooleanMacro(DayNightInOneRead, bool);
  ///@}

  ///@{
  /**
   * The atmosphere's aerial perspective (needs light: the sun is light 0):
   * light 0 reaches the ground through the air, and the surface is seen
   * through it (colour T + S, then exposure and tone curve). Default off.
   */
  vtkSetMacro(Atmosphere, bool);
  vtkGetMacro(Atmosphere, bool);
  vtkBooleanMacro(Atmosphere, bool);
  ///@}

  ///@{
  /**
   * The atmosphere's precomputed model (vtkPlanetAtmosphere::PRECOMPUTED,
   * shaders/planet_atmosphere_tables.glsl: all scattering orders, ozone, the
   * sky's light on the ground and the clouds) instead of single scattering.
   * Default off.
   */
  vtkSetMacro(AtmosphereTables, bool);
  vtkGetMacro(AtmosphereTables, bool);
  vtkBooleanMacro(AtmosphereTables, bool);
  ///@}

  /// The atmosphere's fragment declarations: its parameters and one model's functions.
  static std::string GetAtmosphereDeclarations(bool tables);

  /// Where the data layer goes (see vtkPlanetMapper::SetDataLayerMode).
  enum DataLayers
  {
    NO_DATA_LAYER = 0,          ///< no code: VTK's colours multiply the day colour
    DATA_BELOW_CLOUDS = 1,      ///< the data takes the day colour's place
    DATA_ABOVE_CLOUDS = 2       ///< the data over the clouds, under the air
  };

  ///@{
  /**
   * The data layer: VTK's scalar colours (at Light::Impl they are in
   * diffuseColor, ambientColor and opacity) blended over the day colour
   * instead of multiplying it. Set it only when VTK colours the mesh by
   * scalars: the code takes the data colour out of VTK's material colours.
   * Default NO_DATA_LAYER.
   */
  vtkSetClampMacro(DataLayer, int, NO_DATA_LAYER, DATA_ABOVE_CLOUDS);
  vtkGetMacro(DataLayer, int);
  ///@}

  ///@{
  /**
   * The layers read from tiles (vtkPlanetMapper::SetLayerTiles) instead of a
   * texture: bit i for vtkPlanetMapper's layer i (DAY = 0 ... SPECULAR_MASK =
   * 5; default 0, none). A tiled layer's reads go through its virtual
   * texture (shaders/planet_tiles.glsl, uniforms named GetTiledPrefix(i) +
   * "Cache", "Pages", ...), and the program needs GetFragmentExtensions()
   * after its #version line. Only for layers that are on, and not packed.
   */
  vtkSetClampMacro(TiledLayers, int, 0, 63);
  vtkGetMacro(TiledLayers, int);
  ///@}

  /// The uniforms' prefix of tiled layer i ("planetDayTiles", ...), or "" for no such layer.
  static std::string GetTiledPrefix(int layer);

  /// The #extension lines the fragment shader needs (empty without tiled layers).
  std::string GetFragmentExtensions() const;

  ///@{
  /**
   * The sky shell's code (vtkPlanetAtmosphereMapper): vertex code for the
   * model position, and fragment code that replaces VTK's lighting result
   * with the air's in-scattered light and opacity.
   */
  static std::string GetSkyVertexDeclarations();
  static std::string GetSkyVertexImplementation();
  static std::string GetSkyFragmentDeclarations(bool tables = false);
  static std::string GetSkyFragmentImplementation();
  ///@}

  ///@{
  /**
   * The overlay lines' code (vtkPlanetOverlayMapper): lit by the sun on the
   * sphere's radial normal (`lit`) and/or seen through the air (`air`), after
   * VTK's unlit colour. Empty strings when neither: the lines keep VTK's own
   * shaders.
   */
  static std::string GetOverlayVertexDeclarations(bool lit, bool air);
  static std::string GetOverlayVertexImplementation(bool lit, bool air);
  static std::string GetOverlayFragmentDeclarations(bool lit, bool air, bool tables = false);
  static std::string GetOverlayFragmentImplementation(bool lit, bool air);
  ///@}

  ///@{
  /**
   * Light the planet by one of VTK's lights alone, the sun (its index among
   * the lights VTK uploads, the renderer's switched-on lights in order), or
   * by all of them with light 0 the sun (-1, the default).
   */
  vtkSetClampMacro(OnlyLight, int, -1, 63);
  vtkGetMacro(OnlyLight, int);
  ///@}

  ///@{
  /**
   * VTK's lighting complexity (0 none, 1 headlight, 2 directional, 3
   * positional) and number of lights, as vtkOpenGLRenderer reports them.
   */
  vtkSetClampMacro(LightComplexity, int, 0, 3);
  vtkGetMacro(LightComplexity, int);
  vtkSetClampMacro(NumberOfLights, int, 0, 64);
  vtkGetMacro(NumberOfLights, int);
  ///@}

  ///@{
  /// The generated code.
  std::string GetVertexDeclarations() const;
  std::string GetVertexImplementation() const;
  std::string GetFragmentDeclarations() const;
  std::string GetFragmentImplementation() const;
  ///@}

  /// Names the layer set and lights ("day+night+clouds(mask)|lights 3x1"; a
  /// "~" after a layer: the shader decodes its sRGB values):
  /// equal keys give equal code.
  std::string GetKey() const;

  /**
   * A section of a snippet: the lines after `//@section name` up to the next
   * section, with every `@N@` replaced by `light` (when light >= 0). Empty if
   * the snippet has no such section.
   */
  static std::string Section(const char* snippet, const char* name, int light = -1);

protected:
  vtkPlanetShaderComposer() = default;
  ~vtkPlanetShaderComposer() override = default;

  bool DayLayer = false;
  bool NightLayer = false;
  bool CloudLayer = false;
  bool CloudMaskLayer = false;
  bool NormalMapLayer = false;
  bool DecodeDayInShader = false;
  bool DecodeNightInShader = false;
  bool DecodeCloudsInShader = false;
  int CloudDensitySource = DENSITY_FROM_LUMINANCE;
  bool TangentsWithHandedness = false;
  int LightComplexity = 1;
  int NumberOfLights = 1;
  int Photometry = LAMBERT;
  bool CloudShadows = false;
  bool ShadowDensityMap = false;
  bool ShadowDensityInNightAlpha = false;
  bool SpecularMaskLayer = false;
  bool GlintFromDayAlpha = false;
  bool SphericalTextureCoordinates = false;
  bool Atmosphere = false;
  bool AtmosphereTables = false;
  bool DayNightInOneRead = false;
  int DataLayer = NO_DATA_LAYER;
  bool ShiftedLongitude = false;
  int OnlyLight = -1;
  int TiledLayers = 0;

private:
  vtkPlanetShaderComposer(const vtkPlanetShaderComposer&) = delete;
  void operator=(const vtkPlanetShaderComposer&) = delete;

  int LightsInCode() const { return this->LightComplexity == 0 ? 0 : this->NumberOfLights; }
  /// Whether light `i` lights the planet (all, or the sun alone).
  bool Lights(int i) const { return this->OnlyLight < 0 || i == this->OnlyLight; }
  /// The sun's index: light 0, or the one light.
  int Sun() const { return this->OnlyLight < 0 ? 0 : this->OnlyLight; }
  // Relief needs light: without lighting VTK passes no normals to the shaders.
  bool UsesNormalMap() const { return this->NormalMapLayer && this->LightsInCode() > 0; }
  // The mesh's tangent attributes: a normal map on mesh texture coordinates.
  bool UsesTangentFrames() const
  {
    return this->UsesNormalMap() && !this->SphericalTextureCoordinates;
  }
  bool ReadsTextures() const
  {
    return this->DayLayer || this->NightLayer || this->CloudLayer || this->UsesNormalMap() ||
      this->UsesGlint();
  }
  bool UsesModelPosition() const
  {
    return this->UsesAtmosphere() || (this->SphericalTextureCoordinates && this->ReadsTextures());
  }
  /// The lights' directions in the vertex shader: for the normal map's tangent
  /// space and for the cloud shadows' offsets.
  bool UsesVertexLights() const { return this->UsesTangentFrames() || this->UsesCloudShadows(); }
  const char* LightSnippet() const;
  // Photometry needs light, and Lambert needs no code of its own.
  bool UsesPhotometry() const { return this->Photometry != LAMBERT && this->LightsInCode() > 0; }
  std::string PerLightShade(int light) const;
  /// The cloud shadow section of a light: where its density is read from.
  const char* ShadowSection(int light) const;
  bool UsesGlint() const
  {
    return (this->SpecularMaskLayer || (this->GlintFromDayAlpha && this->DayLayer)) &&
      this->LightsInCode() > 0;
  }
  bool UsesAtmosphere() const { return this->Atmosphere && this->LightsInCode() > 0; }
  bool UsesCloudShadows() const
  {
    return this->CloudShadows && this->CloudLayer && this->LightsInCode() > 0;
  }
  // Light 0's shadow and the city lights in one read (SetShadowDensityInNightAlpha).
  bool ShadowsInNightRead() const
  {
    return this->UsesCloudShadows() && this->ShadowDensityInNightAlpha && this->NightLayer &&
      !this->DecodesNight() && !this->UsesNormalMap();
  }
  // Day and night from one array texture (SetDayNightInOneRead).
  bool ReadsDayNightTogether() const
  {
    return this->DayNightInOneRead && this->DayLayer && this->NightLayer && !this->DecodesDay() &&
      !this->DecodesNight() && !this->UsesNormalMap() && !this->ShadowsInNightRead();
  }
  // Per layer: is it on, and does the shader decode its sRGB values?
  bool DecodesDay() const { return this->DayLayer && this->DecodeDayInShader; }
  bool DecodesNight() const { return this->NightLayer && this->DecodeNightInShader; }
  bool DecodesClouds() const { return this->CloudLayer && this->DecodeCloudsInShader; }
  std::string PerLight(const char* snippet, const char* section) const;
  bool Tiled(int layer) const { return (this->TiledLayers >> layer) & 1; }
  /// The layer the cloud shadows' density is read from.
  int ShadowDensityLayer() const;
  /// Each tiled layer's texture reads turned into reads of its virtual texture.
  std::string ReadTiles(std::string code) const;
};

#endif
