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
 */

#ifndef vtkPlanetRepresentation_h
#define vtkPlanetRepresentation_h

#include "PlanetParaViewModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkActor.h"                   // for vtkNew<vtkActor>
#include "vtkNew.h"                     // for vtkNew
#include "vtkPlanetAtmosphereMapper.h" // for vtkNew<vtkPlanetAtmosphereMapper>

class vtkPlanetAtmosphere;
class vtkPlanetMapper;
class vtkTexture;

class PLANETPARAVIEW_EXPORT vtkPlanetRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkPlanetRepresentation* New();
  vtkTypeMacro(vtkPlanetRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The layers (null removes one); see vtkPlanetMapper's table.
  void SetDayTexture(vtkTexture* texture);
  void SetNightTexture(vtkTexture* texture);
  void SetCloudTexture(vtkTexture* texture);
  void SetCloudMaskTexture(vtkTexture* texture);
  void SetNormalMapTexture(vtkTexture* texture);
  void SetWaterMaskTexture(vtkTexture* texture);
  ///@}

  ///@{
  /// Forwarded to the shared vtkPlanetMapper settings.
  void SetNightLightGain(double gain);
  void SetTwilightWidth(double width);
  void SetNormalMapStrength(double strength);
  void SetNormalMapGreenUp(int up);
  void SetGlintColor(double r, double g, double b);
  void SetGlintPower(double power);
  void SetGlintFromDayAlpha(int fromAlpha);
  void SetCloudShadowStrength(double strength);
  void SetCloudHeight(double height);
  void SetPlanetRadius(double radius);
  void SetPhotometry(int model);
  void SetSphericalTextureCoordinates(int spherical);
  void SetPackLayers(int pack);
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
   * model units and the exposure.
   */
  void SetAtmosphere(int preset);
  void SetAtmosphereModelRadius(double radius);
  void SetAtmosphereExposure(double exposure);
  ///@}

  ///@{
  /// The glow around the limb with an atmosphere (default on; one process only).
  void SetSkyShell(int on);
  int GetSkyShell() const { return this->SkyShell; }
  ///@}

  ///@{
  /// The sky shell's actor joins and leaves the view with the surface's.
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

private:
  vtkPlanetRepresentation(const vtkPlanetRepresentation&) = delete;
  void operator=(const vtkPlanetRepresentation&) = delete;
};

#endif
