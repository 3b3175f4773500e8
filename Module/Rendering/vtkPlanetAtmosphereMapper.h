/**
 * @class   vtkPlanetAtmosphereMapper
 * @brief   draws the sky shell of a vtkPlanetAtmosphere: the glow around the limb
 *
 * vtkPlanetAtmosphereMapper draws the air around a planet against whatever
 * lies behind it: for every pixel whose view ray passes through the
 * atmosphere beside the planet, the light the air scatters towards the
 * camera (S) over what lies behind dimmed by the air's transmittance (T).
 * It uses the same model, parameters and sun as vtkPlanetMapper's aerial
 * perspective (vtkPlanetAtmosphere), so the limb and the surface under it
 * agree.
 *
 * Why a shell and not a screen-space pass: a shell is an ordinary actor, so
 * it sorts, clips, picks off and renders in VTK's translucent pass with the
 * other props and needs no render pass of its own; only the pixels around
 * the planet run the integration. The mapper makes its own geometry, an
 * icosphere enclosing the atmosphere's top (do not connect an input), and
 * draws its back faces: they exist whether the camera is outside or inside
 * the shell, and the planet hides them where it is in front, where
 * vtkPlanetMapper draws the air over the surface instead. Each pixel
 * integrates its whole view ray through the analytic sphere of the top; the
 * glow fades to nothing before it (see vtkPlanetAtmosphere's presets), so the
 * shell's edge never shows.
 *
 * Blending: colour = S and alpha = 1 - T (T's mean over the channels),
 * premultiplied: with VTK's alpha blending the mapper sets the blend function
 * to (ONE, ONE_MINUS_SRC_ALPHA) while it draws; with depth peeling, which
 * premultiplies itself, it outputs S / alpha. VTK's framebuffer holds display
 * (sRGB) values, so over a black sky the result is exact and over other props
 * the blend happens on display values. An object inside the atmosphere in
 * front of its far side hides the shell there (the air between the camera
 * and the object is then missing).
 *
 * Use: one actor with this mapper, placed and scaled like the planet's actor
 * (the planet is the sphere of the atmosphere's ModelRadius about the model
 * origin); the actor is always translucent. The sun is SunLight, or the
 * renderer's first switched-on light.
 *
 * @sa vtkPlanetAtmosphere vtkPlanetMapper
 */

#ifndef vtkPlanetAtmosphereMapper_h
#define vtkPlanetAtmosphereMapper_h

#include "PlanetShadingRenderingModule.h" // for export macro
#include "vtkNew.h"              // for vtkNew
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr

class vtkLight;
namespace planetshading
{
class AtmosphereTextures;
}
class vtkPlanetAtmosphere;
class vtkPoints;
class vtkPolyData;

class PLANETSHADINGRENDERING_EXPORT vtkPlanetAtmosphereMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkPlanetAtmosphereMapper* New();
  vtkTypeMacro(vtkPlanetAtmosphereMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The atmosphere to draw (nothing is drawn without one).
  void SetAtmosphere(vtkPlanetAtmosphere* atmosphere);
  vtkPlanetAtmosphere* GetAtmosphere() const;
  ///@}

  ///@{
  /**
   * The sun (default none: the renderer's first switched-on light), as the
   * planet's vtkPlanetMapper::SetSunLight: give both the same light.
   */
  void SetSunLight(vtkLight* light);
  vtkLight* GetSunLight() const;
  ///@}

  ///@{
  /// Always translucent: the sky is drawn over what lies behind it.
  bool HasOpaqueGeometry() override { return false; }
  bool HasTranslucentPolygonalGeometry() override { return true; }
  ///@}

  /// The shell's radius in model coordinates (it encloses the atmosphere's top).
  double GetShellRadius();

protected:
  vtkPlanetAtmosphereMapper();
  ~vtkPlanetAtmosphereMapper() override;

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  /// Scales the shell to the atmosphere's top when that has changed.
  void UpdateShell();
  /// Whether VTK's current pass premultiplies colours itself (depth peeling).
  static bool PassPremultiplies(vtkActor* act);

  vtkSmartPointer<vtkPlanetAtmosphere> Atmosphere;
  vtkSmartPointer<vtkLight> SunLight;
  // The PRECOMPUTED atmosphere's tables, and the model the shaders were made for.
  std::unique_ptr<planetshading::AtmosphereTextures> AirTables;
  vtkNew<vtkPolyData> Shell;
  vtkSmartPointer<vtkPoints> UnitShell; // on the unit sphere
  double UnitShellInnerRadius = 1.0;    // nearest approach of its faces to the centre
  double ShellRadius = 0.0;
  bool Premultiplied = true;
  bool ReportedMissingAtmosphere = false;

private:
  vtkPlanetAtmosphereMapper(const vtkPlanetAtmosphereMapper&) = delete;
  void operator=(const vtkPlanetAtmosphereMapper&) = delete;
};

#endif
