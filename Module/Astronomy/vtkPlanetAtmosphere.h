/**
 * @class   vtkPlanetAtmosphere
 * @brief   a planet's atmosphere in physical units: single scattering, or precomputed tables of all orders
 *
 * vtkPlanetAtmosphere holds the parameters of an exponential atmosphere and
 * computes, on the CPU in double precision, the light it scatters. Two
 * mappers draw it from the same object: vtkPlanetMapper (SetAtmosphere) lays
 * the aerial perspective over the surface, vtkPlanetAtmosphereMapper draws
 * the sky shell (the glow around the limb against space).
 *
 * The model: Rayleigh scattering (per colour channel, phase 3/(16 pi)
 * (1 + cos^2)) and Mie scattering (grey, Cornette-Shanks phase with asymmetry
 * g, extinction = scattering + absorption), each with a density falling as
 * exp(-height / scale height) up to the top of the atmosphere. Single
 * scattering with extinction along the view ray and along the ray to the sun;
 * the planet's shadow on the air comes from the sun ray's own extinction
 * (Chapman's function below the horizon), so the night-side limb is dark and
 * the air near the terminator reddens by itself. The surface is lit by the
 * sun through the air (its transmittance at the ground point) and seen
 * through it: colour T + S. No multiple scattering and no ozone in this
 * model (SINGLE_SCATTERING, the default): the twilight is darker than
 * nature's. The PRECOMPUTED model (SetScatteringModel) has both, and the
 * sky's light on the ground.
 *
 * The shader integrates with ViewSamples segments whose length grows away
 * from the ray's lowest point, the density's log-mean per segment, the
 * scattering spread over the segment's optical depth, and Chapman's function
 * towards the sun (asymptotic form, exp(y^2) erfc(y) from Boerjesson and
 * Sundberg's approximation). Its error against the reference integrator
 * (2000 view steps, a 200-step march to the sun at each; converged to 2e-5),
 * over 14,181 day-side channel samples of three views (the disc at phase 60
 * degrees, the day-side limb, the limb near the terminator), Earth preset,
 * and the full Earth's frame on llvmpipe, from AtmosphereBenchmark
 * (docs/atmosphere.md has the run, its machine and its command):
 *
 * | view segments | GPU relative RMS | algorithm max | frame, 800x600 / 1920x1080, vs no air |
 * |---|---|---|---|
 * | 4 | 5.5 % | 55 % | 1.71 / 1.99 |
 * | 8 | 1.8 % | 14 % | 1.98 / 2.36 |
 * | 12 | 1.0 % | 6.4 % | 2.26 / 2.74 |
 * | 16 | 0.8 % | 3.6 % | 2.52 / 3.10 |
 * | 32 | 0.6 % | 1.0 % | 3.63 / 4.56 |
 *
 * The default, 12: 8 segments meet the 3 % RMS target over these pixels,
 * most of them on the disc, but not on the day-side limb's rays alone (4.5 %
 * there, 2.1 % at 12: the benchmark's second table), and 12 keep the worst
 * sample under 7 % (14 % at 8) for 14-16 % more frame time; beyond 12 the
 * GPU's RMS error approaches its 8-bit floor (0.6 %) while the time keeps
 * growing. The night side of the limb (the twilight arc, where the planet's
 * shadow crosses the ray) is the weak case: 20 % RMS at 12 segments.
 * The atmosphere is not cheap on a software rasteriser: the aerial
 * perspective runs the integration on every planet pixel (2.09 / 2.47x the
 * full Earth's frame at 12 segments), the sky shell only around the limb
 * (1.19 / 1.29x).
 *
 * Against the real sky (a Monte Carlo reference of all scattering orders
 * with ozone, PlanetMultipleScattering.h) this model's own omissions weigh
 * more: 22 % RMS on the day disc, 29 % on the day limb, 81 % on the
 * twilight arc. ScatteringModel PRECOMPUTED reads tables of all orders
 * instead (PlanetScatteringTables.h; one read of an in-scattering volume per
 * pixel): 2.1 %, 5.9 % and 25 %, for 1.85 / 2.19x the frame without air,
 * less than this model's 2.26 / 2.74x. SINGLE_SCATTERING stays the default
 * for now: the switch changes every existing image with air (the baselines,
 * ParaView's, the README's) and is a change of its own; docs/atmosphere.md,
 * "All scattering orders", has the table.
 *
 * Units: lengths in metres, coefficients per metre at the ground. The
 * planet's scene radius (ModelRadius: the mesh's radius in its actor's model
 * coordinates, about the model origin) maps them onto the scene. The sun is
 * the renderer's first switched-on light (VTK's light 0), its colour times
 * intensity the sun's irradiance in the mapper's display units, in which a
 * white Lambert surface lit at normal incidence has radiance 1.
 *
 * Display: Exposure multiplies the radiance (surface and air) before the tone
 * curve; TONE_CLAMP (default) clamps to [0, 1], so with Exposure 1 a surface
 * looks as without the atmosphere but for the model's own transmittance and
 * in-scattered light; TONE_EXPONENTIAL maps x to 1 - exp(-x) (no clipping of
 * bright limbs; darkens the surface). Then the usual sRGB encoding.
 *
 * Presets: SetEarthPreset() (Bruneton's published values: Rayleigh
 * (5.802, 13.558, 33.1)e-6 per m, 8 km; Mie scattering 3.996e-6, extinction
 * 4.44e-6 per m, 1.2 km, g 0.8) and SetMarsPreset() (OpenSpace's Mars asset:
 * Rayleigh (19.918, 13.57, 5.75)e-6 per m at 680, 550, 440 nm, 10.44 km; Mie
 * 53.6e-6 per m, 3.1 km; this module's choices: single-scattering albedo
 * 0.9, g 0.65). The tops (100 km, 125 km) lie where the limb's glow has
 * faded below one display level, so the shell's edge never shows.
 *
 * Pure arithmetic: no OpenGL, usable and testable without a window.
 *
 * @sa vtkPlanetMapper vtkPlanetAtmosphereMapper
 */

#ifndef vtkPlanetAtmosphere_h
#define vtkPlanetAtmosphere_h

#include "PlanetShadingAstronomyModule.h" // for export macro
#include "vtkObject.h"

class vtkActor;
class vtkLight;
class vtkRenderer;

class PLANETSHADINGASTRONOMY_EXPORT vtkPlanetAtmosphere : public vtkObject
{
public:
  static vtkPlanetAtmosphere* New();
  vtkTypeMacro(vtkPlanetAtmosphere, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Presets (see the class description); each sets every physical parameter.
  void SetEarthPreset();
  void SetMarsPreset();
  ///@}

  ///@{
  /// The planet's physical radius and the height of the top of the atmosphere (m).
  vtkSetClampMacro(PlanetRadius, double, 1.0, 1e12);
  vtkGetMacro(PlanetRadius, double);
  vtkSetClampMacro(AtmosphereHeight, double, 1.0, 1e12);
  vtkGetMacro(AtmosphereHeight, double);
  ///@}

  ///@{
  /// Rayleigh scattering at the ground (per m, red, green, blue) and its scale height (m).
  vtkSetVector3Macro(RayleighScattering, double);
  vtkGetVector3Macro(RayleighScattering, double);
  vtkSetClampMacro(RayleighScaleHeight, double, 1.0, 1e12);
  vtkGetMacro(RayleighScaleHeight, double);
  ///@}

  ///@{
  /// Mie scattering and extinction at the ground (per m, grey), scale height
  /// (m) and the phase function's asymmetry g (-0.99 to 0.99).
  vtkSetClampMacro(MieScattering, double, 0.0, 1.0);
  vtkGetMacro(MieScattering, double);
  vtkSetClampMacro(MieExtinction, double, 0.0, 1.0);
  vtkGetMacro(MieExtinction, double);
  vtkSetClampMacro(MieScaleHeight, double, 1.0, 1e12);
  vtkGetMacro(MieScaleHeight, double);
  vtkSetClampMacro(MieAsymmetry, double, -0.99, 0.99);
  vtkGetMacro(MieAsymmetry, double);
  ///@}

  ///@{
  /**
   * Ozone's absorption at its densest (per m, red, green, blue), a layer
   * rising from 0 at 10 km to its maximum at 25 km and back to 0 at 40 km
   * (Bruneton 2017). Default, and in the Earth preset, Bruneton's 300 Dobson
   * units at 680, 550 and 440 nm: (0.650, 1.881, 0.085)e-6 per m; 0 in the
   * Mars preset. Only the PRECOMPUTED model has ozone.
   */
  void SetOzoneAbsorption(double red, double green, double blue);
  void SetOzoneAbsorption(const double rgb[3])
  {
    this->SetOzoneAbsorption(rgb[0], rgb[1], rgb[2]);
  }
  vtkGetVector3Macro(OzoneAbsorption, double);
  ///@}

  enum ScatteringModels
  {
    SINGLE_SCATTERING = 0, ///< the march above: single scattering, no ozone, the sun alone on the ground
    PRECOMPUTED = 1        ///< tables: all orders, ozone, the sky's light on the ground
  };

  ///@{
  /**
   * The shaders' model (default SINGLE_SCATTERING). PRECOMPUTED reads tables
   * made on the CPU whenever a physical parameter changes (a few hundred ms;
   * PlanetScatteringTables.h): the transmittance to the top, Hillaire 2020's
   * multiple scattering of all orders and the sky's irradiance on the
   * ground, so the twilight keeps its light and blue, and the surface and
   * clouds get the sky's light besides the sun's. Its error against a Monte
   * Carlo reference of all orders is in docs/atmosphere.md (AtmosphereBenchmark).
   */
  vtkSetClampMacro(ScatteringModel, int, SINGLE_SCATTERING, PRECOMPUTED);
  vtkGetMacro(ScatteringModel, int);
  void SetScatteringModelToSingleScattering() { this->SetScatteringModel(SINGLE_SCATTERING); }
  void SetScatteringModelToPrecomputed() { this->SetScatteringModel(PRECOMPUTED); }
  ///@}

  ///@{
  /**
   * The ground's albedo in the PRECOMPUTED tables' multiple scattering (the
   * light the ground sends back into the air; default 0.3).
   */
  vtkSetClampMacro(GroundAlbedo, double, 0.0, 1.0);
  vtkGetMacro(GroundAlbedo, double);
  ///@}

  ///@{
  /// The planet's radius in its actor's model coordinates (default 1).
  vtkSetClampMacro(ModelRadius, double, 1e-30, 1e30);
  vtkGetMacro(ModelRadius, double);
  ///@}

  ///@{
  /**
   * Take ModelRadius from the planet's mesh (default off): each render, the
   * vtkPlanetMapper drawing this atmosphere sets it to the mesh's radius (half
   * its largest extent), so a 6371 km Earth from a model's grid, a unit
   * sphere or ParaView's radius-0.5 Sphere each get their air, and the sky
   * shell (vtkPlanetAtmosphereMapper) follows. Off, a mesh whose radius is
   * more than 2 % from ModelRadius gets one warning.
   */
  vtkSetMacro(ModelRadiusFromData, bool);
  vtkGetMacro(ModelRadiusFromData, bool);
  vtkBooleanMacro(ModelRadiusFromData, bool);
  ///@}

  ///@{
  /// Segments along each view ray in the shaders (default 12; 1 to 64).
  vtkSetClampMacro(ViewSamples, int, 1, 64);
  vtkGetMacro(ViewSamples, int);
  ///@}

  enum ToneCurves
  {
    TONE_CLAMP = 0,      ///< min(x, 1): the surface as without air, but for T and S
    TONE_EXPONENTIAL = 1 ///< 1 - exp(-x)
  };

  ///@{
  /// Exposure (default 1) and tone curve (default TONE_CLAMP), see above.
  vtkSetClampMacro(Exposure, double, 0.0, 1e6);
  vtkGetMacro(Exposure, double);
  vtkSetClampMacro(ToneCurve, int, TONE_CLAMP, TONE_EXPONENTIAL);
  vtkGetMacro(ToneCurve, int);
  ///@}

  /// Radius of the top of the atmosphere in planet radii (1 + height / radius).
  double GetTopRadius() const { return 1.0 + this->AtmosphereHeight / this->PlanetRadius; }

  /**
   * The light the air scatters towards `origin` along the ray origin + t
   * direction, 0 <= t <= tMax (the ground ends it too), for a sun of
   * irradiance 1 along `sun` (unit vector towards it): in-scattered radiance
   * (display units) and the view ray's transmittance. Positions and tMax in
   * planet radii from the planet's centre; `direction` and `sun` unit.
   * Reference(): many steps (viewSteps along the ray, sunSteps towards the
   * sun at each); Shader(): the shaders' algorithm with `segments`.
   */
  void Reference(const double origin[3], const double direction[3], double tMax,
                 const double sun[3], int viewSteps, int sunSteps, double inscattered[3],
                 double transmittance[3]) const;
  void Shader(const double origin[3], const double direction[3], double tMax, const double sun[3],
              int segments, double inscattered[3], double transmittance[3]) const;

  /// Transmittance from point p (planet radii) to the sun: marched with
  /// `steps`, or (steps 0) by the shaders' Chapman approximation.
  void SunTransmittance(const double p[3], const double sun[3], int steps, double t[3]) const;

  ///@{
  /// The phase functions (per steradian): Rayleigh 3/(16 pi) (1 + c^2) and
  /// Cornette-Shanks' 3/(8 pi) (1 - g^2)(1 + c^2) / ((2 + g^2)(1 + g^2 - 2 g c)^1.5).
  static double RayleighPhase(double cosAngle);
  static double MiePhase(double cosAngle, double g);
  ///@}

  /**
   * The sun for `actor` in `renderer`: `sun` when it is given and on, else
   * the first switched-on light; its direction in the actor's model
   * coordinates (unit, towards the light; a positional light is seen from the
   * model's origin) and its colour times intensity. False when no light is on.
   */
  static bool GetSun(vtkRenderer* renderer, vtkActor* actor, double directionMC[3],
                     double colour[3], vtkLight* sun = nullptr);

protected:
  vtkPlanetAtmosphere();
  ~vtkPlanetAtmosphere() override = default;

  double PlanetRadius = 6371e3;
  double AtmosphereHeight = 100e3;
  double RayleighScattering[3] = { 5.802e-6, 13.558e-6, 33.1e-6 };
  double RayleighScaleHeight = 8000.0;
  double MieScattering = 3.996e-6;
  double MieExtinction = 4.44e-6;
  double MieScaleHeight = 1200.0;
  double MieAsymmetry = 0.8;
  double OzoneAbsorption[3] = { 0.650e-6, 1.881e-6, 0.085e-6 };
  int ScatteringModel = SINGLE_SCATTERING;
  double GroundAlbedo = 0.3;
  double ModelRadius = 1.0;
  bool ModelRadiusFromData = false;
  int ViewSamples = 12;
  double Exposure = 1.0;
  int ToneCurve = TONE_CLAMP;

private:
  vtkPlanetAtmosphere(const vtkPlanetAtmosphere&) = delete;
  void operator=(const vtkPlanetAtmosphere&) = delete;
};

#endif
