// A planet scene with an atmosphere, for the atmosphere tests and benchmark:
// planet_test::Scene plus a vtkPlanetAtmosphere on its mapper and a sky shell
// actor, lit by a directional sun (so that the CPU and the GPU agree on its
// direction exactly), and the expected value of a pixel computed on the CPU
// from the same model along the same ray.
#ifndef PlanetAtmosphereScene_h
#define PlanetAtmosphereScene_h

#include "PlanetTestScene.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetAtmosphereMapper.h"

#include <vector>

namespace planet_test
{
struct AtmosphereScene : Scene
{
  vtkNew<vtkPlanetAtmosphere> Atmosphere;
  vtkNew<vtkPlanetAtmosphereMapper> SkyMapper;
  vtkNew<vtkActor> Sky;
  double SunDirection[3] = { 1, 0, 0 };

  explicit AtmosphereScene(int width = 400, int height = 400, int resolution = 128)
    : Scene(width, height, resolution)
  {
    Mapper->SetAtmosphere(Atmosphere);
    SkyMapper->SetAtmosphere(Atmosphere);
    Sky->SetMapper(SkyMapper);
    Renderer->AddActor(Sky);
    Sun->SetPositional(false);
    SunTowards(SunDirection);
  }

  /// A directional sun shining from world direction `towardsSun` (normalised here).
  void SunTowards(const double towardsSun[3])
  {
    std::copy(towardsSun, towardsSun + 3, SunDirection);
    vtkMath::Normalize(SunDirection);
    Sun->SetFocalPoint(0, 0, 0);
    Sun->SetPosition(SunDirection);
  }

  /// The sun above geographic (lon, lat), directional.
  void SunAbove(double lonDeg, double latDeg)
  {
    double d[3];
    GeoDirection(lonDeg, latDeg, d, Rotation);
    SunTowards(d);
  }

  /// The camera at `position` (planet radii) looking at `focal`, view angle in degrees.
  void Camera(const double position[3], const double focal[3], double viewAngle)
  {
    vtkCamera* cam = Renderer->GetActiveCamera();
    cam->SetPosition(position[0], position[1], position[2]);
    cam->SetFocalPoint(focal[0], focal[1], focal[2]);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(viewAngle);
    Renderer->ResetCameraClippingRange();
  }

  /// The world ray through the centre of pixel (x, y) (the planet's actor is
  /// not moved, so world = model = planet radii).
  void PixelRay(int x, int y, double origin[3], double direction[3])
  {
    planet_test::PixelRay(Renderer, x, y, origin, direction);
    Renderer->GetActiveCamera()->GetPosition(origin); // from the eye, as the shaders
  }

  /// What the model says pixel (x, y) shows, linear, before exposure: a grey
  /// Lambert ground of `albedo` under a white sun of irradiance 1, seen
  /// through the air, or the sky over black. `segments` 0: the reference
  /// integrator (viewSteps, sunSteps); otherwise the shaders' algorithm.
  /// `sunAtLowest`: the cosine of the sun's elevation at the ray's lowest
  /// point in the air (or its ground point), to select day-side pixels.
  bool Expected(int x, int y, double albedo, int segments, double radiance[3],
                double* sunAtLowest = nullptr, int viewSteps = 2000, int sunSteps = 200)
  {
    double o[3], d[3], s[3], t[3];
    PixelRay(x, y, o, d);
    const double* sun = SunDirection;
    if (segments > 0)
    {
      Atmosphere->Shader(o, d, 1e30, sun, segments, s, t);
    }
    else
    {
      Atmosphere->Reference(o, d, 1e30, sun, viewSteps, sunSteps, s, t);
    }
    const double b = vtkMath::Dot(o, d), c = vtkMath::Dot(o, o) - 1.0, disc = b * b - c;
    const bool ground = disc > 0.0 && -b - std::sqrt(disc) > 0.0;
    const double tLow = ground ? -b - std::sqrt(disc) : std::max(0.0, -b);
    double low[3] = { o[0] + tLow * d[0], o[1] + tLow * d[1], o[2] + tLow * d[2] };
    const double r = vtkMath::Norm(low);
    if (sunAtLowest)
    {
      *sunAtLowest = vtkMath::Dot(low, sun) / r;
    }
    double surface[3] = { 0, 0, 0 };
    if (ground)
    {
      double ts[3];
      Atmosphere->SunTransmittance(low, sun, segments > 0 ? 0 : sunSteps, ts);
      const double mu0 = std::max(0.0, vtkMath::Dot(low, sun));
      for (int k = 0; k < 3; ++k)
      {
        surface[k] = albedo * mu0 * ts[k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      radiance[k] = surface[k] * t[k] + s[k];
    }
    return ground;
  }

  /// Display levels of a linear radiance after the atmosphere's exposure (clamp curve).
  void Display(const double radiance[3], double levels[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      levels[k] = DisplayLevel(Atmosphere->GetExposure() * radiance[k]);
    }
  }
};

/// Relative RMS and max error of `measured` against `reference` (pairs of values).
struct RelativeError
{
  double Sum2 = 0.0, Max = 0.0;
  int Count = 0;
  void Add(double measured, double reference)
  {
    const double e = (measured - reference) / reference;
    Sum2 += e * e;
    Max = std::max(Max, std::abs(e));
    ++Count;
  }
  double Rms() const { return Count ? std::sqrt(Sum2 / Count) : 0.0; }
};
/// One camera and sun of the reference comparison.
struct AtmosphereView
{
  const char* Name;
  double Camera[3], Focal[3], ViewAngle, Sun[3];
};

/**
 * The reference comparison: day-side pixels (the sun above the horizon at
 * the ray's lowest point; channels between 40 and 250 display levels) of
 * several views, their reference values computed once, and the error of the
 * GPU's pixels (and of the shaders' algorithm on the CPU) against them for
 * any number of view segments.
 */
struct AtmosphereComparison
{
  struct Sample
  {
    int View, X, Y, Channel;
    double Reference; // linear, after exposure
  };
  AtmosphereScene& Scene;
  std::vector<AtmosphereView> Views;
  std::vector<Sample> Samples;
  double Albedo;

  AtmosphereComparison(AtmosphereScene& scene, std::vector<AtmosphereView> views, int stride,
                       double albedo = 0.3)
    : Scene(scene)
    , Views(std::move(views))
    , Albedo(albedo)
  {
    int w = Scene.Window->GetSize()[0], h = Scene.Window->GetSize()[1];
    for (int v = 0; v < static_cast<int>(Views.size()); ++v)
    {
      Show(v);
      for (int y = stride / 2; y < h; y += stride)
      {
        for (int x = stride / 2; x < w; x += stride)
        {
          double radiance[3], sunCosine = -1.0, o[3], d[3];
          Scene.PixelRay(x, y, o, d);
          if (!MeetsAir(o, d))
          {
            continue;
          }
          Scene.Expected(x, y, Albedo, 0, radiance, &sunCosine);
          for (int k = 0; k < 3 && sunCosine > 0.0; ++k)
          {
            const double linear = Scene.Atmosphere->GetExposure() * radiance[k];
            const double level = DisplayLevel(linear);
            if (level >= 40.0 && level <= 250.0)
            {
              Samples.push_back({ v, x, y, k, linear });
            }
          }
        }
      }
    }
  }

  bool MeetsAir(const double o[3], const double d[3])
  {
    const double top = Scene.Atmosphere->GetTopRadius();
    const double b = vtkMath::Dot(o, d), c = vtkMath::Dot(o, o) - top * top;
    return b * b - c > 0.0;
  }

  void Show(int v)
  {
    const AtmosphereView& view = Views[v];
    Scene.Camera(view.Camera, view.Focal, view.ViewAngle);
    Scene.SunTowards(view.Sun);
  }

  /// Errors of the GPU pixels, of the shaders' algorithm on the CPU, and of
  /// the reference itself rounded to display levels (the 8-bit floor), with
  /// `segments` view segments.
  void Measure(int segments, RelativeError& gpu, RelativeError& cpu, RelativeError& floor)
  {
    Scene.Atmosphere->SetViewSamples(segments);
    int shown = -1;
    vtkSmartPointer<vtkImageData> image;
    for (const Sample& s : Samples)
    {
      if (s.View != shown)
      {
        Show(s.View);
        image = Scene.Capture();
        shown = s.View;
      }
      gpu.Add(LinearOfLevel(Pixel(image, s.X, s.Y)[s.Channel]), s.Reference);
      double radiance[3];
      Scene.Expected(s.X, s.Y, Albedo, segments, radiance);
      cpu.Add(Scene.Atmosphere->GetExposure() * radiance[s.Channel], s.Reference);
      floor.Add(LinearOfLevel(std::round(DisplayLevel(s.Reference))), s.Reference);
    }
  }
};

/// The comparison's views: the whole disc at phase 60 degrees (disc centre,
/// ground near the limb, both limbs), the day-side limb and the limb near the
/// terminator close up.
inline std::vector<AtmosphereView> ReferenceViews()
{
  const double s60 = std::sin(vtkMath::RadiansFromDegrees(60.0));
  const double c60 = std::cos(vtkMath::RadiansFromDegrees(60.0));
  return {
    { "disc", { 0, -4.4, 0 }, { 0, 0, 0 }, 30.0, { s60, -c60, 0 } },
    { "day-side limb", { 0, -4.4, 0 }, { 1.0, 0, 0 }, 2.0, { s60, -c60, 0 } },
    { "limb near the terminator", { 0, -4.4, 0 }, { 0, 0, 1.0 }, 2.0, { 0.995, -0.0, 0.1 } },
  };
}
} // namespace planet_test

#endif
