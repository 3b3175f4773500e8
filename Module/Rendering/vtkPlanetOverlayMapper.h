/**
 * @class   vtkPlanetOverlayMapper
 * @brief   draws lines on a planet (coastlines, borders, a graticule) lit by its sun and seen through its air
 *
 * vtkPlanetOverlayMapper is a vtkOpenGLPolyDataMapper for overlays on the
 * sphere of a planet drawn by vtkPlanetMapper: vtkPlanetShorelineReader's
 * coastlines and borders, vtkPlanetGraticuleSource's meridians and parallels,
 * or any polylines about the model origin. It adds two things to VTK's unlit
 * lines, each only when asked for (without either it draws exactly as
 * vtkOpenGLPolyDataMapper and adds no shader code):
 *
 * - Lit (default off): a line is paint on the ground. Its colour is a
 *   Lambert albedo on the sphere's radial normal, lit by the planet's sun
 *   (SunLight, or the renderer's first switched-on light), so the lines fade
 *   across the terminator with the surface. NightLevel keeps a share of the
 *   colour where the sun is down (default 0: dark as the ground).
 * - Seen through the air (an Atmosphere set, the planet's own): the view ray's
 *   transmittance dims the line and the air's scattered light is added, with
 *   the model of vtkPlanetMapper's aerial perspective (shaders/planet_atmosphere.glsl),
 *   so lines near the limb sink into its haze as the ground does. A lit line
 *   then also gets the sun through the air (it reddens at sunset) and the
 *   air's exposure and tone curve, like the ground; an unlit line keeps its
 *   colour, dimmed, under the displayed glow.
 *
 * The line's colour is VTK's unlit colour (the property's, or the scalars');
 * when the mapper shades it, the actor's Lighting flag does not matter.
 *
 * Depth: lines on the surface fight it for depth where they are steep in
 * view. The mapper's default relative line offset (-2, -4) pulls them
 * towards the camera; VTK applies it when vtkMapper's ResolveCoincidentTopology
 * is PolygonOffset (ParaView's default; call
 * vtkMapper::SetResolveCoincidentTopologyToPolygonOffset() elsewhere), and the
 * planet's own pixels do not move (TestPlanetOverlays).
 *
 * Use: the same actor matrix as the planet's; the planet is the sphere of
 * the atmosphere's ModelRadius about the model origin (the lit lines' normal
 * is the direction from that origin).
 *
 * @sa vtkPlanetMapper vtkPlanetAtmosphere vtkPlanetGraticuleSource vtkPlanetShorelineReader
 */

#ifndef vtkPlanetOverlayMapper_h
#define vtkPlanetOverlayMapper_h

#include "PlanetShadingRenderingModule.h" // for export macro
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr

class vtkLight;
namespace planetshading
{
class AtmosphereTextures;
}
class vtkPlanetAtmosphere;

class PLANETSHADINGRENDERING_EXPORT vtkPlanetOverlayMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkPlanetOverlayMapper* New();
  vtkTypeMacro(vtkPlanetOverlayMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Light the lines by the sun as the ground under them (default off).
   */
  vtkSetMacro(Lit, bool);
  vtkGetMacro(Lit, bool);
  vtkBooleanMacro(Lit, bool);
  ///@}

  ///@{
  /**
   * The share of a lit line's colour kept where the sun is down, 0 to 1
   * (default 0).
   */
  vtkSetClampMacro(NightLevel, double, 0.0, 1.0);
  vtkGetMacro(NightLevel, double);
  ///@}

  ///@{
  /**
   * The planet's atmosphere, through which the lines are seen (default none).
   */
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

protected:
  vtkPlanetOverlayMapper();
  ~vtkPlanetOverlayMapper() override;

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  bool Lit = false;
  double NightLevel = 0.0;
  vtkSmartPointer<vtkPlanetAtmosphere> Atmosphere;
  vtkSmartPointer<vtkLight> SunLight;
  // The PRECOMPUTED atmosphere's tables, and the model the shaders were made for.
  std::unique_ptr<planetshading::AtmosphereTextures> AirTables;
  bool ReportedNoSun = false;

private:
  vtkPlanetOverlayMapper(const vtkPlanetOverlayMapper&) = delete;
  void operator=(const vtkPlanetOverlayMapper&) = delete;
};

#endif
