// The atmosphere's error against its run time, in one table: for each number
// of view segments, the relative error of the GPU's pixels (and of the
// shaders' algorithm on the CPU) against the reference integrator at the
// day-side pixels of TestPlanetAtmosphereReference's three views, and the
// frame time of the full Earth with the atmosphere (aerial perspective and
// sky shell) against the same Earth without it, frames interleaved so that
// the machine's noise hits every variant alike. Then the error against the
// light of all scattering orders (the Monte Carlo reference, ozone in the
// air) of today's single scattering and of the precomputed tables' march,
// by kind of ray, with the tables' build time. Then the cost of overlay
// lines lit and seen through the air (vtkPlanetOverlayMapper) over the same
// Earth with its air, against VTK's unlit lines.
//
// Usage: AtmosphereBenchmark TEXTURE_DIR [--quick] [--no-errors]
#include "PlanetAtmosphereScene.h"
#include "PlanetBenchmark.h"
#include "PlanetMultipleScattering.h"
#include "PlanetScatteringTables.h"

#include "vtkJPEGReader.h"
#include "vtkPlanetGraticuleSource.h"
#include "vtkPlanetOverlayMapper.h"
#include "vtkPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>

#include "vtkSMPTools.h"

namespace
{
using planet_benchmark::Clock;
using planet_benchmark::Ms;
using planet_benchmark::ReadTexture;

/// One variant of the timing: a planet actor, with the aerial perspective
/// and/or a sky actor.
struct Variant
{
  int Segments; // 0: no atmosphere
  bool Aerial, Shell;
  bool Precomputed = false;
  vtkSmartPointer<vtkActor> Planet, Sky;
  vtkSmartPointer<vtkPlanetAtmosphere> Air;
};
/**
 * The shaders' algorithm on the CPU against the reference by kind of ray:
 * rays onto the disc, limb rays on the day side and on the night side (the
 * sun below the horizon at the ray's lowest point), at 24 angles around the
 * disc, from 4.4 radii, sun at phase 30, 60 and 90 degrees; radiance of a
 * grey ground of albedo 0.15 seen through the air, or the sky.
 */
void PrintErrorByRayKind(const std::vector<int>& segments)
{
  vtkNew<vtkPlanetAtmosphere> air;
  struct Ray
  {
    double O[3], D[3];
    int Kind; // 0 disc, 1 day-side limb, 2 night-side limb
    double Sun[3];
  };
  std::vector<Ray> rays;
  for (double phase : { 30.0, 60.0, 90.0 })
  {
    const double a = vtkMath::RadiansFromDegrees(phase);
    const double sun[3] = { std::sin(a), -std::cos(a), 0.0 };
    for (int k = 0; k < 24; ++k)
    {
      const double phi = k * 2.0 * vtkMath::Pi() / 24;
      std::vector<double> impacts = { 0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995 };
      for (int j = 0; j < 10; ++j)
      {
        impacts.push_back(1.001 + j * 0.003);
      }
      for (double b : impacts)
      {
        Ray r{
          { b * std::cos(phi), -4.4, b * std::sin(phi) }, { 0, 1, 0 }, 0, { sun[0], sun[1], sun[2] }
        };
        if (b > 1.0)
        {
          const double lowest[3] = { std::cos(phi), 0.0, std::sin(phi) };
          r.Kind = vtkMath::Dot(lowest, sun) > 0.0 ? 1 : 2;
        }
        rays.push_back(r);
      }
    }
  }
  const char* kinds[3] = { "disc (ground)", "day-side limb", "night-side limb" };
  std::vector<std::array<double, 3>> reference;
  for (const Ray& r : rays)
  {
    double s[3], t[3], v[3];
    air->Reference(r.O, r.D, 1e30, r.Sun, 2000, 200, s, t);
    for (int k = 0; k < 3; ++k)
    {
      v[k] = (r.Kind == 0 ? 0.15 * t[k] : 0.0) + s[k];
    }
    reference.push_back({ v[0], v[1], v[2] });
  }
  std::printf("\nThe algorithm (CPU) against the reference by kind of ray: relative RMS / max over "
              "values above 0.01 (%zu rays, phases 30, 60, 90 degrees)\n\n| view segments |",
              rays.size());
  for (const char* k : kinds)
  {
    std::printf(" %s |", k);
  }
  std::printf("\n|---|---|---|---|\n");
  for (int n : segments)
  {
    planet_test::RelativeError e[3];
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
      double s[3], t[3];
      air->Shader(rays[i].O, rays[i].D, 1e30, rays[i].Sun, n, s, t);
      for (int k = 0; k < 3; ++k)
      {
        const double value = (rays[i].Kind == 0 ? 0.15 * t[k] : 0.0) + s[k];
        if (reference[i][k] > 0.01)
        {
          e[rays[i].Kind].Add(value, reference[i][k]);
        }
      }
    }
    std::printf("| %d |", n);
    for (const auto& kind : e)
    {
      std::printf(" %.2f %% / %.1f %% |", 100 * kind.Rms(), 100 * kind.Max);
    }
    std::printf("\n");
  }
}

/// One ray of the all-orders comparison.
struct OrdersRay
{
  double O[3], D[3], Sun[3];
  int Kind; // 0 day disc, 1 day limb, 2 twilight arc, 3 ground view at sunset, 4 ground at the terminator
};

/// A ray from 4.4 radii along -y tangent at height h (planet radii), the
/// sun at zenith angle `zenith` (degrees) from its tangent point, turned
/// about the tangent point's vertical by `azimuth`.
OrdersRay LimbRay(double h, double zenith, double azimuth, int kind)
{
  OrdersRay r{ { 0, -4.4, 0 }, {}, {}, kind };
  const double s = (1.0 + h) / 4.4, c = std::sqrt(1.0 - s * s);
  r.D[0] = 0;
  r.D[1] = c;
  r.D[2] = s;
  const double up[3] = { 0, -s, c }; // the tangent point's vertical
  const double z = vtkMath::RadiansFromDegrees(zenith), a = vtkMath::RadiansFromDegrees(azimuth);
  for (int k = 0; k < 3; ++k)
  {
    const double side[3] = { 1, 0, 0 };
    r.Sun[k] = std::cos(z) * up[k] + std::sin(z) * (std::cos(a) * r.D[k] + std::sin(a) * side[k]);
  }
  return r;
}

std::vector<OrdersRay> OrdersRays(bool quick)
{
  std::vector<OrdersRay> rays;
  const int step = quick ? 2 : 1;
  // The disc from 4.4 radii: ground points at several sun heights.
  for (int i = 0; i < 14; i += step)
  {
    // Ten sun heights over the day side, then four around the terminator.
    const double zenith = i < 8 ? 10.0 + 10.0 * i : 84.0 + 2.0 * (i - 8);
    const double b = 0.1 + 0.06 * i, sunZenith = vtkMath::RadiansFromDegrees(zenith);
    OrdersRay r{ { b, -4.4, 0.0 }, { 0, 1, 0 }, { 0, 0, 0 }, i < 8 ? 0 : 4 };
    const double g[3] = { b, -std::sqrt(1.0 - b * b), 0.0 };
    // The sun in the plane of the ground point's vertical and z.
    for (int k = 0; k < 3; ++k)
    {
      r.Sun[k] = std::cos(sunZenith) * g[k];
    }
    r.Sun[2] = std::sin(sunZenith);
    rays.push_back(r);
  }
  for (double h : { 0.0008, 0.002, 0.004, 0.007 })
  {
    for (int i = 0; i < 6; i += step)
    {
      rays.push_back(LimbRay(h, 20.0 + 12.0 * i, 60.0 * i, 1));
    }
    for (int i = 0; i < 6; i += step)
    {
      rays.push_back(LimbRay(h, 90.5 + 1.0 * i, 45.0 * i, 2));
    }
  }
  // From 2 m above the ground, the sun 2 degrees above the horizon along +x.
  const double sunElevation = vtkMath::RadiansFromDegrees(2.0);
  for (double elevation : { 3.0, 10.0, 30.0, 60.0, 90.0 })
  {
    for (double azimuth : { 0.0, 90.0, 180.0 })
    {
      if (quick && azimuth == 90.0)
      {
        continue;
      }
      const double e = vtkMath::RadiansFromDegrees(elevation), a = vtkMath::RadiansFromDegrees(azimuth);
      rays.push_back({ { 0, 0, 1.0 + 2.0 / 6371e3 },
                       { std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e) },
                       { std::cos(sunElevation), 0, std::sin(sunElevation) }, 3 });
    }
  }
  return rays;
}

/**
 * Against all orders: the Monte Carlo reference with ozone over a grey ground
 * of albedo 0.3, today's shader algorithm (single scattering, no ozone, the
 * ground lit by the sun alone) and the tables' march at several segment
 * counts; relative RMS / max over the channels of each kind of ray above a
 * floor of 0.002 (about display level 20 at exposure 2). The tables' build
 * time is the median of 3 builds.
 */
void PrintErrorAgainstAllOrders(const std::vector<int>& segments, bool quick)
{
  vtkNew<vtkPlanetAtmosphere> air;
  const planetshading::AtmosphereMedium today = planetshading::MediumOf(air);
  planetshading::AtmosphereMedium real = today;
  const double ozone[3] = { 0.650e-6, 1.881e-6, 0.085e-6 }; // per metre, Bruneton 2017
  for (int k = 0; k < 3; ++k)
  {
    real.OzoneAbsorption[k] = ozone[k] * air->GetPlanetRadius();
  }
  constexpr double albedo = 0.3, floor = 0.002;
  const std::vector<OrdersRay> rays = OrdersRays(quick);
  std::vector<planetshading::MultipleScatteringSample> reference(rays.size());
  const auto t0 = Clock::now();
  vtkSMPTools::For(0, static_cast<vtkIdType>(rays.size()), [&](vtkIdType a, vtkIdType b) {
    for (vtkIdType i = a; i < b; ++i)
    {
      planetshading::MultipleScatteringOptions options;
      options.Paths = quick ? 48 : 192;
      options.GroundPaths = quick ? 512 : 4096;
      options.Seed = 1 + i;
      reference[i] = planetshading::ReferenceMultiple(real, albedo, rays[i].O, rays[i].D,
                                                      rays[i].Sun, options);
    }
  });
  const double referenceSeconds = Ms(t0, Clock::now()) / 1000.0;
  std::vector<double> builds;
  planetshading::ScatteringTables tables;
  for (int i = 0; i < 3; ++i)
  {
    const auto b0 = Clock::now();
    planetshading::BuildScatteringTables(real, albedo, tables);
    builds.push_back(Ms(b0, Clock::now()));
  }
  std::sort(builds.begin(), builds.end());

  const char* kinds[5] = { "day disc", "day limb", "twilight arc", "ground view at sunset",
                           "ground at the terminator" };
  auto row = [&](const char* name, const std::function<void(const OrdersRay&, double[3])>& model)
  {
    planet_test::RelativeError e[5];
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
      double v[3];
      model(rays[i], v);
      for (int k = 0; k < 3; ++k)
      {
        if (reference[i].Radiance[k] > floor)
        {
          e[rays[i].Kind].Add(v[k], reference[i].Radiance[k]);
        }
      }
    }
    std::printf("| %s |", name);
    for (const auto& kind : e)
    {
      std::printf(" %.1f %% / %.0f %% |", 100 * kind.Rms(), 100 * kind.Max);
    }
    std::printf("\n");
  };
  planet_test::RelativeError noise[5];
  for (std::size_t i = 0; i < rays.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (reference[i].Radiance[k] > floor)
      {
        noise[rays[i].Kind].Add(reference[i].Radiance[k] + reference[i].StandardError[k],
                                reference[i].Radiance[k]);
      }
    }
  }
  std::printf("\nAgainst the light of all scattering orders (Monte Carlo reference with ozone, a "
              "ground of albedo 0.3; %zu rays, %.1f s): relative RMS / max over channels above "
              "%.3f\n\n| model |", rays.size(), referenceSeconds, floor);
  for (const char* k : kinds)
  {
    std::printf(" %s |", k);
  }
  std::printf("\n|---|---|---|---|---|---|\n| the reference's standard error |");
  for (const auto& kind : noise)
  {
    std::printf(" %.1f %% / %.0f %% |", 100 * kind.Rms(), 100 * kind.Max);
  }
  std::printf("\n");
  const int todaySegments = air->GetViewSamples();
  row("today: single scattering, no ozone, sun-lit ground (12 segments)",
      [&](const OrdersRay& r, double v[3])
      {
        const planetshading::AtmosphereSample s =
          planetshading::LikeShader(today, r.O, r.D, 1e30, r.Sun, todaySegments);
        for (int k = 0; k < 3; ++k)
        {
          v[k] = s.Inscattered[k];
        }
        double near, far;
        if (planetshading::SphereRoots(r.O, r.D, 1.0, near, far) && near > 0.0)
        {
          const double g[3] = { r.O[0] + near * r.D[0], r.O[1] + near * r.D[1], r.O[2] + near * r.D[2] };
          double sunT[3];
          planetshading::SunTransmittanceChapman(today, g, r.Sun, sunT);
          const double mu0 = std::max(0.0, vtkMath::Dot(g, r.Sun));
          for (int k = 0; k < 3; ++k)
          {
            v[k] += albedo * mu0 * sunT[k] * s.Transmittance[k];
          }
        }
      });
  row("precomputed, the shader's: one read of the in-scattering volume",
      [&](const OrdersRay& r, double v[3])
      { planetshading::PixelWithVolume(real, tables, r.O, r.D, r.Sun, v); });
  for (int n : segments)
  {
    const std::string name = "a march through the 2D tables, " + std::to_string(n) + " segments";
    row(name.c_str(), [&](const OrdersRay& r, double v[3])
        { planetshading::MarchWithTables(real, tables, r.O, r.D, r.Sun, n, v); });
  }
  std::printf("\nTables: transmittance %dx%d, multiple scattering %dx%d (%d directions x %d steps), "
              "irradiance %dx%d, in-scattering volume %dx%dx%dx%d (nu, mu_s, mu, r; %d steps); "
              "built in %.0f ms (median of 3, vtkSMPTools)\n",
              tables.TransmittanceMu, tables.TransmittanceR, tables.MultipleMuS, tables.MultipleR,
              tables.MultipleDirections, tables.MultipleSteps, tables.IrradianceMuS,
              tables.IrradianceR, tables.VolumeNu, tables.VolumeMuS, tables.VolumeMu,
              tables.VolumeR, tables.VolumeSteps, builds[1]);
}

/**
 * Overlay lines (a 5-degree graticule, 1.5 px wide) over a planet with its
 * air, drawn by VTK's mapper and by vtkPlanetOverlayMapper lit, through the
 * air, and both: the median frame of each, interleaved, at both sizes.
 */
void PrintOverlayCost(vtkRenderWindow* window, vtkRenderer* renderer, const Variant& earth,
                      int frames, const int sizes[2][2])
{
  vtkNew<vtkPlanetGraticuleSource> graticule;
  graticule->SetSpacing(5.0);
  graticule->SetStep(0.25);
  struct Lines
  {
    const char* Name;
    bool Lit, Air;
    vtkSmartPointer<vtkActor> Actor;
  };
  std::vector<Lines> lines = { { "VTK's unlit lines (vtkPolyDataMapper)", false, false },
                               { "lit", true, false },
                               { "seen through the air", false, true },
                               { "lit and seen through the air", true, true } };
  for (Lines& l : lines)
  {
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    if (l.Lit || l.Air)
    {
      auto overlay = vtkSmartPointer<vtkPlanetOverlayMapper>::New();
      overlay->SetLit(l.Lit);
      overlay->SetAtmosphere(l.Air ? earth.Air.GetPointer() : nullptr);
      mapper = overlay;
    }
    else
    {
      mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2, -4);
    }
    mapper->SetInputConnection(graticule->GetOutputPort());
    mapper->ScalarVisibilityOff();
    l.Actor = vtkSmartPointer<vtkActor>::New();
    l.Actor->SetMapper(mapper);
    l.Actor->GetProperty()->SetColor(1.0, 0.85, 0.35);
    l.Actor->GetProperty()->SetLineWidth(1.5);
    l.Actor->GetProperty()->LightingOff();
    renderer->AddActor(l.Actor);
  }
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  earth.Planet->VisibilityOn();
  earth.Sky->VisibilityOn();
  auto show = [&](std::size_t k)
  {
    for (std::size_t j = 0; j < lines.size(); ++j)
    {
      lines[j].Actor->SetVisibility(j == k);
    }
    earth.Planet->RotateZ(0.5);
    lines[k].Actor->RotateZ(0.5);
  };
  std::vector<std::array<double, 2>> median(lines.size());
  for (int s = 0; s < 2; ++s)
  {
    window->SetSize(sizes[s][0], sizes[s][1]);
    const auto timings = planet_benchmark::TimeInterleaved(window, lines.size(), show, frames);
    for (std::size_t v = 0; v < lines.size(); ++v)
    {
      median[v][s] = timings.MedianMs[v];
    }
  }
  std::printf("\nOverlay lines over the full Earth with its air (%d view segments): a 5-degree "
              "graticule (%lld points), median frame (%d frames, interleaved)\n\n",
              earth.Segments, static_cast<long long>(graticule->GetOutput()->GetNumberOfPoints()),
              frames);
  std::printf("| lines | frame ms 800x600 | / VTK's | frame ms 1920x1080 | / VTK's |\n"
              "|---|---|---|---|---|\n");
  for (std::size_t v = 0; v < lines.size(); ++v)
  {
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f |\n", lines[v].Name, median[v][0],
                median[v][0] / median[0][0], median[v][1], median[v][1] / median[0][1]);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  const auto args = planet_benchmark::ParseArguments(argc, argv, { "--quick", "--no-errors" });
  const std::string& dir = args.TextureDir;
  const bool quick = args.Has("--quick"), withErrors = !args.Has("--no-errors");
  const int frames = quick ? 5 : 30;
  const std::vector<int> segments = { 4, 6, 8, 12, 16, 24, 32 };

  // Errors: the reference comparison's scene and pixels.
  std::vector<std::array<double, 6>> errors(segments.size(), std::array<double, 6>{});
  std::size_t samples = 0;
  if (withErrors)
  {
    errors.clear();
    planet_test::AtmosphereScene scene(400, 400, 256);
    scene.Actor->GetProperty()->SetColor(0.3, 0.3, 0.3);
    scene.Atmosphere->SetExposure(2.0);
    scene.Window->SetOffScreenRendering(1);
    planet_test::AtmosphereComparison comparison(scene, planet_test::ReferenceViews(),
                                                 quick ? 24 : 8);
    samples = comparison.Samples.size();
    for (int n : segments)
    {
      planet_test::RelativeError gpu, cpu, floor;
      comparison.Measure(n, gpu, cpu, floor);
      errors.push_back({ gpu.Rms(), gpu.Max, cpu.Rms(), cpu.Max, floor.Rms(), floor.Max });
    }
  }

  // Frame times: the full Earth (4 layers) on a 512x256 sphere, with and without air.
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(512);
  sphere->SetPhiResolution(256);
  sphere->Update();
  auto day = ReadTexture(dir, "earth_day.jpg", true), night = ReadTexture(dir, "earth_night.jpg", true);
  auto clouds = ReadTexture(dir, "earth_clouds.jpg", true),
       mask = ReadTexture(dir, "earth_clouds.jpg", false);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(20, 12, 8);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(3.2, 1.5, 1.0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);

  const int defaultSegments = vtkNew<vtkPlanetAtmosphere>()->GetViewSamples();
  std::vector<Variant> variants;
  variants.push_back({ 0, false, false });
  for (int n : segments)
  {
    variants.push_back({ n, true, true });
  }
  variants.push_back({ defaultSegments, true, false }); // the parts of the default's cost
  variants.push_back({ defaultSegments, false, true });
  const std::size_t firstPrecomputed = variants.size();
  const std::vector<int> precomputedSegments = { defaultSegments }; // the volume has no segments
  for (int n : precomputedSegments)
  {
    variants.push_back({ n, true, true, true });
  }
  for (Variant& v : variants)
  {
    const int n = v.Segments;
    v.Planet = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPlanetMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    v.Planet->SetMapper(mapper);
    vtkProperty* p = v.Planet->GetProperty();
    p->SetAmbient(0.0);
    p->SetDiffuse(1.0);
    p->SetSpecular(0.1);
    vtkPlanetMapper::SetLayerTexture(p, vtkPlanetMapper::DAY, day);
    vtkPlanetMapper::SetLayerTexture(p, vtkPlanetMapper::NIGHT, night);
    vtkPlanetMapper::SetLayerTexture(p, vtkPlanetMapper::CLOUDS, clouds);
    vtkPlanetMapper::SetLayerTexture(p, vtkPlanetMapper::CLOUD_MASK, mask);
    renderer->AddActor(v.Planet);
    if (n > 0)
    {
      v.Air = vtkSmartPointer<vtkPlanetAtmosphere>::New();
      v.Air->SetViewSamples(n);
      if (v.Precomputed)
      {
        v.Air->SetScatteringModelToPrecomputed();
      }
    }
    if (v.Aerial)
    {
      mapper->SetAtmosphere(v.Air);
    }
    if (v.Shell)
    {
      vtkNew<vtkPlanetAtmosphereMapper> skyMapper;
      skyMapper->SetAtmosphere(v.Air);
      v.Sky = vtkSmartPointer<vtkActor>::New();
      v.Sky->SetMapper(skyMapper);
      renderer->AddActor(v.Sky);
    }
  }
  renderer->ResetCameraClippingRange();
  auto show = [&](std::size_t k)
  {
    for (std::size_t j = 0; j < variants.size(); ++j)
    {
      variants[j].Planet->SetVisibility(j == k);
      if (variants[j].Sky)
      {
        variants[j].Sky->SetVisibility(j == k);
      }
    }
    variants[k].Planet->RotateZ(0.5); // every frame really draws
  };
  const int sizes[2][2] = { { 800, 600 }, { 1920, 1080 } };
  std::vector<std::array<double, 2>> median(variants.size());
  for (int s = 0; s < 2; ++s)
  {
    window->SetSize(sizes[s][0], sizes[s][1]);
    const auto timings = planet_benchmark::TimeInterleaved(window, variants.size(), show, frames);
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
      median[v][s] = timings.MedianMs[v];
    }
  }

  std::printf("Atmosphere (Earth preset): error against the reference integrator (2000 view x "
              "200 sun steps) at %zu day-side channel samples of 3 views, and the full Earth's "
              "median frame (%d frames, interleaved) with the atmosphere\n\n",
              samples, frames);
  std::printf(
    "| view segments | GPU relative RMS | GPU max | algorithm (CPU) RMS | algorithm max | "
    "frame ms 800x600 | / no air | frame ms 1920x1080 | / no air |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| no atmosphere | | | | | %.2f | 1.00 | %.2f | 1.00 |\n", median[0][0],
              median[0][1]);
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const auto& e = errors[i];
    const auto& m = median[i + 1];
    std::printf("| %d%s | %.2f %% | %.1f %% | %.2f %% | %.1f %% | %.2f | %.2f | %.2f | %.2f |\n",
                segments[i], segments[i] == defaultSegments ? " (default)" : "", 100 * e[0],
                100 * e[1], 100 * e[2], 100 * e[3], m[0], m[0] / median[0][0], m[1],
                m[1] / median[0][1]);
  }
  const std::size_t parts = segments.size() + 1;
  const char* partNames[2] = { "aerial perspective only (no sky shell)",
                               "sky shell only (no aerial perspective)" };
  for (std::size_t k = 0; k < 2; ++k)
  {
    const auto& m = median[parts + k];
    std::printf("| %d, %s | | | | | %.2f | %.2f | %.2f | %.2f |\n", defaultSegments, partNames[k],
                m[0], m[0] / median[0][0], m[1], m[1] / median[0][1]);
  }
  for (std::size_t k = 0; k < precomputedSegments.size(); ++k)
  {
    const auto& m = median[firstPrecomputed + k];
    std::printf("| precomputed (one read of the in-scattering volume) | | | | | %.2f | %.2f | "
                "%.2f | %.2f |\n",
                m[0], m[0] / median[0][0], m[1], m[1] / median[0][1]);
  }
  std::printf("\n8-bit floor (the reference itself rounded to display levels): RMS %.2f %%, max "
              "%.1f %%\n",
              100 * errors[0][4], 100 * errors[0][5]);
  PrintErrorByRayKind(segments);
  PrintErrorAgainstAllOrders({ 8, 12, 16, 24 }, quick);
  for (Variant& v : variants)
  {
    v.Planet->VisibilityOff();
    if (v.Sky)
    {
      v.Sky->VisibilityOff();
    }
  }
  const auto byDefault = std::find_if(variants.begin(), variants.end(), [&](const Variant& v)
                                      { return v.Segments == defaultSegments && v.Aerial && v.Shell && !v.Precomputed; });
  PrintOverlayCost(window, renderer, *byDefault, frames, sizes);
  return 0;
}
