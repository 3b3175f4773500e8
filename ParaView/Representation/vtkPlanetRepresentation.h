/**
 * @class   vtkPlanetRepresentation
 * @brief   ParaView's "Planet" representation: a surface drawn with the planet shading
 *
 * A vtkGeometryRepresentationWithFaces (the Surface representation's class) whose full and level-of-detail mappers are
 * vtkCompositePlanetMapper sharing one vtkPlanetMapper's settings, so the
 * blocks ParaView's geometry filter hands over (one per piece or dataset) are
 * drawn with the layers set here: each layer is a texture of ParaView's
 * texture list (an ImageTexture proxy, i.e. an image file), put on the
 * actor's property under vtkPlanetMapper's name. The parameters forward to
 * the settings, as the server-manager XML documents them. Everything else
 * (colouring, opacity, block visibility, selection, the Surface
 * representation's properties) is ParaView's.
 *
 * The atmosphere is the aerial perspective over the surface and, with
 * SkyShell on (default), the glow around the limb: vtkPlanetAtmosphereMapper's
 * shell, an actor of its own that follows the representation's actor. The
 * shell is drawn only when one process renders the view (pvpython, pvbatch
 * or a pvserver on one rank, the GUI): it is translucent geometry of no
 * piece of the data, which IceT's compositing of several ranks would not
 * blend over the other ranks' pixels; with more ranks it is left out with
 * one warning, and the aerial perspective is still drawn.
 *
 * The sun (Sun, default off: ParaView's lights, its light kit, light the
 * planet and there is no night side) places one directional scene light in
 * the view, shining from a geographic direction (SunLongitude,
 * SunLatitude) or from where the sun stands at a UTC instant (SunUTC,
 * vtkSunEphemeris), in the planet's frame (north +z, the longitude of +x
 * SphericalLongitudeAtX) turned with the representation's actor. That light
 * alone lights the planet and its sky (vtkPlanetMapper::SetSunLight), so
 * the night side and its city lights show; it lights the view's other
 * objects too, and is off while the representation is hidden.
 */

#ifndef vtkPlanetRepresentation_h
#define vtkPlanetRepresentation_h

#include "PlanetParaViewModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkActor.h"                   // for vtkNew<vtkActor>
#include "vtkLight.h"                   // for vtkNew<vtkLight>
#include "vtkNew.h"                     // for vtkNew
#include "vtkPlanetAtmosphereMapper.h" // for vtkNew<vtkPlanetAtmosphereMapper>
#include "vtkSmartPointer.h"            // for the tile sources

#include <string> // for std::string

#include "vtkPlanetMapper.h"           // for the forwarding setters

class vtkPlanetAtmosphere;
class vtkTexture;
class vtkPlanetTileSource;

/**
 * A mapper parameter exposed to ParaView in one line: the setter forwards to
 * the shared vtkPlanetMapper settings and asks for a render (the parameters
 * are uniforms: nothing is rebuilt). The server-manager XML names the same
 * setter. The boolean form takes ParaView's int.
 */
#define vtkPlanetForwardMacro(name, type)                                                         \
  void Set##name(type value)                                                                       \
  {                                                                                                \
    this->GetPlanetMapper()->Set##name(value);                                                     \
    this->Modified();                                                                              \
  }
#define vtkPlanetForwardBooleanMacro(name)                                                        \
  void Set##name(int value)                                                                        \
  {                                                                                                \
    this->GetPlanetMapper()->Set##name(value != 0);                                                \
    this->Modified();                                                                              \
  }
/// A layer's texture, set from ParaView's texture list (an ImageTexture proxy).
#define vtkPlanetLayerMacro(name, layer)                                                          \
  void Set##name##Texture(vtkTexture* texture) { this->SetLayer(vtkPlanetMapper::layer, texture); }
/// A layer read as tiles from a map file of any size ("" for none).
#define vtkPlanetLayerFileMacro(name, layer)                                                      \
  void Set##name##File(const char* file) { this->SetLayerFile(vtkPlanetMapper::layer, file); }

class PLANETPARAVIEW_EXPORT vtkPlanetRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkPlanetRepresentation* New();
  vtkTypeMacro(vtkPlanetRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The layers (null removes one); see vtkPlanetMapper's table.
  vtkPlanetLayerMacro(Day, DAY);
  vtkPlanetLayerMacro(Night, NIGHT);
  vtkPlanetLayerMacro(Cloud, CLOUDS);
  vtkPlanetLayerMacro(CloudMask, CLOUD_MASK);
  vtkPlanetLayerMacro(NormalMap, NORMAL_MAP);
  vtkPlanetLayerMacro(WaterMask, SPECULAR_MASK);
  ///@}

  ///@{
  /**
   * The layers from map files of any size, read as tiles with GDAL
   * (vtkPlanetTileSource; "" for none): they win over the layer's texture.
   * Each process reads only the tiles its piece shows; the counts are that
   * process's.
   */
  vtkPlanetLayerFileMacro(Day, DAY);
  vtkPlanetLayerFileMacro(Night, NIGHT);
  vtkPlanetLayerFileMacro(Cloud, CLOUDS);
  vtkPlanetLayerFileMacro(CloudMask, CLOUD_MASK);
  vtkPlanetLayerFileMacro(NormalMap, NORMAL_MAP);
  vtkPlanetLayerFileMacro(WaterMask, SPECULAR_MASK);
  vtkPlanetForwardMacro(TileCacheSize, int);
  /// Tiles this process has read and holds, over all tiled layers (ParaView's TilesRead, TilesResident).
  int GetNumberOfTilesRead();
  int GetNumberOfResidentTiles();
  ///@}

  ///@{
  /// Forwarded to the shared vtkPlanetMapper settings (see its documentation).
  vtkPlanetForwardMacro(NightLightGain, double);
  vtkPlanetForwardMacro(TwilightWidth, double);
  vtkPlanetForwardMacro(NormalMapStrength, double);
  vtkPlanetForwardBooleanMacro(NormalMapGreenUp);
  vtkPlanetForwardMacro(GlintPower, double);
  vtkPlanetForwardBooleanMacro(GlintFromDayAlpha);
  vtkPlanetForwardMacro(CloudShadowStrength, double);
  vtkPlanetForwardMacro(CloudHeight, double);
  vtkPlanetForwardMacro(PlanetRadius, double);
  vtkPlanetForwardMacro(Photometry, int);
  vtkPlanetForwardBooleanMacro(SphericalTextureCoordinates);
  vtkPlanetForwardBooleanMacro(PackLayers);
  vtkPlanetForwardMacro(SphericalLongitudeAtX, double);
  vtkPlanetForwardMacro(DataLayerMode, int);
  vtkPlanetForwardMacro(DataOpacity, double);
  vtkPlanetForwardBooleanMacro(DataNanTransparent);
  vtkPlanetForwardBooleanMacro(DataTransparentOutsideRange);
  void SetGlintColor(double r, double g, double b)
  {
    this->GetPlanetMapper()->SetGlintColor(r, g, b);
    this->Modified();
  }
  ///@}

  /// Atmosphere presets for SetAtmosphere.
  enum AtmospherePresets
  {
    NO_ATMOSPHERE = 0,
    EARTH_ATMOSPHERE = 1,
    MARS_ATMOSPHERE = 2
  };

  ///@{
  /**
   * The aerial perspective over the surface: none (default), the Earth's or
   * Mars's air (vtkPlanetAtmosphere's presets), with the mesh's radius in
   * model units (0, the default: the data's own, measured each render) and
   * the exposure, and the scattering model (vtkPlanetAtmosphere's
   * SINGLE_SCATTERING, the default, or PRECOMPUTED: all orders, ozone, the
   * sky's light on the ground).
   */
  void SetAtmosphere(int preset);
  void SetAtmosphereModelRadius(double radius);
  void SetAtmosphereExposure(double exposure);
  void SetAtmosphereScatteringModel(int model);
  ///@}

  /// Where the sun is for SetSun.
  enum SunModes
  {
    SUN_OFF = 0,       ///< ParaView's lights
    SUN_DIRECTION = 1, ///< above SunLongitude, SunLatitude
    SUN_UTC = 2        ///< where it stands at SunUTC
  };

  ///@{
  /**
   * The sun: off (default), a direction or a UTC instant (ISO 8601, e.g.
   * "2024-03-20T12:00:00Z"); longitude east and latitude in degrees. An
   * instant that does not parse is an error, naming it, and the sun keeps
   * its last direction.
   */
  void SetSun(int mode);
  void SetSunLongitude(double degrees);
  void SetSunLatitude(double degrees);
  void SetSunUTC(const char* iso8601);
  /// The light the view gets (off when Sun is off or the representation hidden).
  vtkLight* GetSunLight() { return this->SunLight; }
  ///@}

  ///@{
  /// The glow around the limb with an atmosphere (default on; one process only).
  void SetSkyShell(int on);
  int GetSkyShell() const { return this->SkyShell; }
  ///@}

  ///@{
  /**
   * The sky shell's actor joins and leaves the view with the surface's; the
   * piece to deliver carries its tangents as a plain array.
   */
  void SetVisibility(bool visible) override;
  int ProcessViewRequest(vtkInformationRequestKey* request, vtkInformation* inInfo,
                         vtkInformation* outInfo) override;
  ///@}

  /// The settings both mappers draw with.
  vtkPlanetMapper* GetPlanetMapper();

protected:
  vtkPlanetRepresentation();
  ~vtkPlanetRepresentation() override;

  void SetLayer(int layer, vtkTexture* texture);
  void SetLayerFile(int layer, const char* file);
  vtkSmartPointer<vtkPlanetTileSource> Tiles[vtkPlanetMapper::NUMBER_OF_LAYERS];
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;
  /// Shows the shell when it is wanted and one process renders; when
  /// `rendering` (a render request, the settings final), says once why not.
  void UpdateSky(bool rendering);

  vtkNew<vtkPlanetAtmosphere> Air;
  int AtmospherePreset = NO_ATMOSPHERE;
  int SkyShell = 1;
  vtkNew<vtkActor> SkyActor;
  vtkNew<vtkPlanetAtmosphereMapper> SkyMapper;
  bool ReportedSkyLeftOut = false;

  /// Points the sun light as the Sun properties say, with the actor's turn.
  void UpdateSun();
  int Sun = SUN_OFF;
  double SunAbove[2] = { 0.0, 0.0 };    // SunLongitude, SunLatitude
  double SunSubsolar[2] = { 0.0, 0.0 }; // the subsolar point of SunUTC
  std::string SunUTC;                   // the last instant that parsed
  vtkNew<vtkLight> SunLight;

private:
  vtkPlanetRepresentation(const vtkPlanetRepresentation&) = delete;
  void operator=(const vtkPlanetRepresentation&) = delete;
};

#endif
