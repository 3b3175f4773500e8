// RenderBenchmark: frame times of vtkPlanetMapper's layer sets against VTK's
// stock mapper with one texture and VTK 9.1's built-in normal mapping, on the
// same mesh, in one run, and of the surface-realism options on the full Earth; then image error
// against run time for sphere tessellations of the normal-mapped Moon against a 2048x1024
// reference. Prints Markdown tables. Needs an X server (xvfb-run -a).
//
// Usage: RenderBenchmark TEXTURE_DIR [--quick]
#include "PlanetBenchmark.h"
#include "vtkIcosphereSource.h"
#include "vtkPlanetMapper.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkTexturedSphereSource.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
using planet_benchmark::Clock;
using planet_benchmark::Ms;
using planet_benchmark::ReadTexture;

/// A colour texture whose alpha is the first channel of `mask`'s image.
vtkSmartPointer<vtkTexture> TextureWithAlpha(vtkTexture* colour, vtkTexture* mask)
{
  vtkNew<vtkImageAppendComponents> rgba;
  rgba->AddInputData(colour->GetInput());
  vtkNew<vtkImageExtractComponents> first;
  first->SetInputData(mask->GetInput());
  first->SetComponents(0);
  rgba->AddInputConnection(first->GetOutputPort());
  rgba->Update();
  auto t = vtkSmartPointer<vtkTexture>::New();
  t->SetInputData(rgba->GetOutput());
  t->InterpolateOn();
  t->MipmapOn();
  t->SetUseSRGBColorSpace(true);
  return t;
}

/// A 4x2 texture of one grey level: the same shader as a real layer, but
/// every texel read hits the cache.
vtkSmartPointer<vtkTexture> TinyTexture(bool srgb)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 2, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memset(image->GetScalarPointer(), 100, 4 * 2 * 3);
  auto t = vtkSmartPointer<vtkTexture>::New();
  t->SetInputData(image);
  t->InterpolateOn();
  t->MipmapOn();
  t->SetUseSRGBColorSpace(srgb);
  return t;
}

vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkTexturedSphereSource> s;
  s->SetRadius(1.0);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  vtkNew<vtkTangentSpaceFilter> frames;
  frames->SetInputConnection(s->GetOutputPort());
  frames->GlobalWarningDisplayOff();
  frames->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(frames->GetOutput());
  return pd;
}

/// A field on the mesh's points, named "data" and not the active scalars
/// (so only the variants that select it colour by it): a smooth function of
/// the position with NaN in a polar cap, as a model field over land would be.
void AddDataField(vtkPolyData* mesh)
{
  vtkNew<vtkFloatArray> data;
  data->SetName("data");
  data->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const double* p = mesh->GetPoint(i);
    data->SetValue(i, p[2] > 0.9 ? std::nanf("") : static_cast<float>(0.5 + 0.4 * p[0] * p[1] - 0.3 * p[2]));
  }
  mesh->GetPointData()->AddArray(data);
}

/// Colours `mapper` by the "data" field through a 256-colour table.
void ColourByData(vtkMapper* mapper, bool interpolateBeforeMapping)
{
  vtkNew<vtkLookupTable> table;
  table->SetNumberOfTableValues(256);
  table->SetHueRange(0.66, 0.0);
  table->Build();
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(0.0, 1.0);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("data");
  mapper->SetInterpolateScalarsBeforeMapping(interpolateBeforeMapping);
}

/// One window per run (X servers limit how many GLX windows come and go);
/// each variant gets a fresh actor in it.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkSmartPointer<vtkActor> Actor;
  vtkNew<vtkLight> Sun;

  Scene()
  {
    Sun->SetLightTypeToSceneLight();
    Sun->SetPositional(true);
    Sun->SetConeAngle(180);
    Sun->SetPosition(20, 12, 8);
    Sun->SetFocalPoint(0, 0, 0);
    Renderer->AddLight(Sun);
    vtkCamera* cam = Renderer->GetActiveCamera();
    cam->SetPosition(3.2, 1.5, 1.0);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(30);
    Window->SetOffScreenRendering(1);
    Window->SetMultiSamples(0);
    Window->AddRenderer(Renderer);
  }

  vtkActor* NewActor(int w, int h)
  {
    if (Actor)
    {
      Renderer->RemoveActor(Actor);
      Actor->ReleaseGraphicsResources(Window);
    }
    Actor = vtkSmartPointer<vtkActor>::New();
    Actor->GetProperty()->SetAmbient(0.0);
    Actor->GetProperty()->SetDiffuse(1.0);
    Actor->GetProperty()->SetSpecular(0.1);
    Renderer->AddActor(Actor);
    Renderer->ResetCameraClippingRange();
    Window->SetSize(w, h);
    return Actor;
  }

  void Frame() { planet_benchmark::Frame(Window); }
};

struct Timing
{
  double FirstMs, MedianMs;
};

Timing Time(Scene& s, int frames)
{
  const auto t0 = Clock::now();
  s.Frame();
  const double first = Ms(t0, Clock::now());
  for (int i = 0; i < 3; ++i)
  {
    s.Frame();
  }
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i)
  {
    // Turn the planet a little so that every frame really draws.
    s.Actor->RotateZ(0.5);
    const auto a = Clock::now();
    s.Frame();
    ms.push_back(Ms(a, Clock::now()));
  }
  std::sort(ms.begin(), ms.end());
  return { first, ms[ms.size() / 2] };
}

vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* w)
{
  vtkNew<vtkWindowToImageFilter> g;
  g->SetInput(w);
  g->SetInputBufferTypeToRGB();
  g->ReadFrontBufferOff();
  g->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(g->GetOutput());
  return image;
}

void Difference(vtkImageData* a, vtkImageData* b, double& mean, double& rms, double& over8)
{
  auto* pa = static_cast<unsigned char*>(a->GetScalarPointer());
  auto* pb = static_cast<unsigned char*>(b->GetScalarPointer());
  const vtkIdType n = a->GetNumberOfPoints() * 3;
  double sum = 0, sq = 0;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = std::abs(int(pa[i]) - int(pb[i]));
    sum += d;
    sq += d * d;
    count += d > 8;
  }
  mean = sum / n;
  rms = std::sqrt(sq / n);
  over8 = 100.0 * count / n;
}
} // namespace

int main(int argc, char* argv[])
{
  const auto args = planet_benchmark::ParseArguments(argc, argv, { "--quick" });
  const std::string& dir = args.TextureDir;
  const bool quick = args.Has("--quick");
  const int frames = quick ? 5 : 40;
  const int theta = 512, phi = 256;
  auto mesh = Sphere(theta, phi);
  AddDataField(mesh);
  auto day = ReadTexture(dir, "earth_day.jpg", true);
  auto night = ReadTexture(dir, "earth_night.jpg", true);
  auto clouds = ReadTexture(dir, "earth_clouds.jpg", true);
  auto mask = ReadTexture(dir, "earth_clouds.jpg", false);
  auto moon = ReadTexture(dir, "moon_color.jpg", true);
  auto moonNormal = ReadTexture(dir, "moon_normal.png", false);

  struct Variant
  {
    const char* Name;
    std::function<vtkSmartPointer<vtkMapper>(vtkActor*)> Setup;
  };
  // A vtkPlanetMapper variant with these layers.
  using Layers = std::vector<std::pair<int, vtkTexture*>>;
  using Options = std::function<void(vtkPlanetMapper*)>;
  auto planet = [](Layers layers, bool greenUp = true, Options options = Options())
  {
    return [layers, greenUp, options](vtkActor* a) -> vtkSmartPointer<vtkMapper>
    {
      auto m = vtkSmartPointer<vtkPlanetMapper>::New();
      for (const auto& l : layers)
      {
        vtkPlanetMapper::SetLayerTexture(a->GetProperty(), l.first, l.second);
      }
      m->SetNormalMapGreenUp(greenUp);
      if (options)
      {
        options(m);
      }
      return m;
    };
  };
  const Layers dayLayer{ { vtkPlanetMapper::DAY, day } };
  const Layers dayNight{ { vtkPlanetMapper::DAY, day }, { vtkPlanetMapper::NIGHT, night } };
  Layers dayNightClouds = dayNight;
  dayNightClouds.push_back({ vtkPlanetMapper::CLOUDS, clouds });
  Layers earth = dayNightClouds;
  earth.push_back({ vtkPlanetMapper::CLOUD_MASK, mask });
  // Reference: the full Earth's shader with 4x2 textures, i.e. what four
  // texture reads cost on this renderer when texture memory costs nothing.
  const auto tinyDay = TinyTexture(true), tinyNight = TinyTexture(true),
             tinyClouds = TinyTexture(true), tinyMask = TinyTexture(false);
  const Layers tinyEarth{ { vtkPlanetMapper::DAY, tinyDay },
                          { vtkPlanetMapper::NIGHT, tinyNight },
                          { vtkPlanetMapper::CLOUDS, tinyClouds },
                          { vtkPlanetMapper::CLOUD_MASK, tinyMask } };
  const Layers moonLayers{ { vtkPlanetMapper::DAY, moon },
                           { vtkPlanetMapper::NORMAL_MAP, moonNormal } };
  // Surface realism on the full Earth: the water mask in the day texture's
  // alpha (no extra read), or as a texture of its own (one more read: the
  // same-run bound for every option that needs one, the cloud shadows too).
  auto water = ReadTexture(dir, "earth_water.png", false);
  auto dayWithWater = TextureWithAlpha(day, water);
  Layers earthWaterInDay = earth;
  earthWaterInDay[0].second = dayWithWater;
  Layers earthWaterMask = earth;
  earthWaterMask.push_back({ vtkPlanetMapper::SPECULAR_MASK, water });
  const Options shadows = [](vtkPlanetMapper* m) { m->SetCloudShadowStrength(0.75); };
  const Options shadowsUnpacked = [](vtkPlanetMapper* m)
  {
    m->SetCloudShadowStrength(0.75);
    m->SetPackLayers(false);
  };
  // A night texture sampled unlike the clouds (clamped at the image's edges
  // instead of repeated; after SetLayerTexture, which turns repeat on) cannot
  // take the shadows' density: they read a one-channel map of their own.
  auto clampedNight = ReadTexture(dir, "earth_night.jpg", true);
  Layers earthClampedNight = earth;
  earthClampedNight[1] = { vtkPlanetMapper::NIGHT, clampedNight };
  // The lit side's reads: the day colour and the clouds with their mask, as
  // any layout of the full Earth must read them there; with the cloud shadows
  // a third, their density at the shadow caster (no night layer to share).
  const Layers litSide{ { vtkPlanetMapper::DAY, day },
                        { vtkPlanetMapper::CLOUDS, clouds },
                        { vtkPlanetMapper::CLOUD_MASK, mask } };
  auto withClampedNight = [&](Options options)
  {
    return [&, options](vtkActor* a) -> vtkSmartPointer<vtkMapper>
    {
      auto m = planet(earthClampedNight, true, options)(a);
      clampedNight->SetWrap(vtkTexture::ClampToEdge);
      return m;
    };
  };
  // An ambient term lights the day colour on the unlit side too, so day and
  // night cannot share one read there: the three-read layout, with the same
  // shader otherwise.
  auto withAmbient = [&](Options options)
  {
    return [&, options](vtkActor* a) -> vtkSmartPointer<vtkMapper>
    {
      a->GetProperty()->SetAmbient(0.02);
      return planet(earth, true, options)(a);
    };
  };
  const Options glintFromAlpha = [](vtkPlanetMapper* m) { m->SetGlintFromDayAlpha(true); };
  const Options lunarLambert = [](vtkPlanetMapper* m) { m->SetPhotometryToLunarLambert(); };
  const Options sphericalUV = [](vtkPlanetMapper* m) { m->SetSphericalTextureCoordinates(true); };
  const Options unpacked = [](vtkPlanetMapper* m) { m->SetPackLayers(false); };
  const Options dataBelow = [](vtkPlanetMapper* m) { ColourByData(m, false); };
  const Options dataInterpolated = [](vtkPlanetMapper* m) { ColourByData(m, true); };
  const Options dataAbove = [](vtkPlanetMapper* m)
  {
    ColourByData(m, false);
    m->SetDataLayerMode(vtkPlanetMapper::DATA_ABOVE_CLOUDS);
  };
  const std::vector<Variant> variants = {
    { "stock vtkOpenGLPolyDataMapper, 1 texture",
      [&](vtkActor* a)
      {
        auto m = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
        a->SetTexture(day);
        return m;
      } },
    { "vtkPlanetMapper day only", planet(dayLayer) },
    { "vtkPlanetMapper day + night", planet(dayNight) },
    { "vtkPlanetMapper day + night + clouds (no mask)", planet(dayNightClouds) },
    { "vtkPlanetMapper full Earth (4 layers; the mask in the clouds' alpha, day and night in one "
      "array read)",
      planet(earth) },
    // Stellarium's Moon map stores green pointing down the image.
    { "vtkPlanetMapper Moon, normal-mapped", planet(moonLayers, false) },
    { "VTK 9.1 built-in normal mapping (normalTex + our tangents)",
      [&](vtkActor* a)
      {
        auto m = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
        a->SetTexture(moon);
        a->GetProperty()->SetNormalTexture(moonNormal);
        return m;
      } },
    { "reference: full Earth shader, 4x2-texel textures", planet(tinyEarth) },
    { "full Earth + cloud shadows (density in the night alpha, light 0's read shared)",
      planet(earth, true, shadows) },
    { "full Earth + ocean glint, mask in the day alpha",
      planet(earthWaterInDay, true, glintFromAlpha) },
    { "full Earth + ocean glint, mask texture of its own (packed into the day alpha)",
      planet(earthWaterMask) },
    { "full Earth, Lunar-Lambert photometry", planet(earth, true, lunarLambert) },
    { "full Earth, spherical texture coordinates per fragment", planet(earth, true, sphericalUV) },
    { "full Earth, layers unpacked (SetPackLayers off: 4 texture reads)",
      planet(earth, true, unpacked) },
    { "full Earth + ocean glint, mask texture of its own, unpacked (5 reads)",
      planet(earthWaterMask, true, unpacked) },
    { "full Earth + cloud shadows, density map of its own (night sampled unlike the clouds)",
      withClampedNight(shadows) },
    { "full Earth, night sampled unlike the clouds", withClampedNight(Options()) },
    { "full Earth + cloud shadows, unpacked (the mask read again)",
      planet(earth, true, shadowsUnpacked) },
    { "bound: the lit side's reads (day, clouds + mask: 2 reads)", planet(litSide) },
    { "bound: the lit side's reads with cloud shadows (3 reads)", planet(litSide, true, shadows) },
    { "full Earth, a faint ambient term (the day colour on the unlit side: day and night apart, "
      "3 reads)",
      withAmbient(Options()) },
    { "full Earth + cloud shadows, a faint ambient term", withAmbient(shadows) },
    { "full Earth + data layer (point field through a lookup table, below the clouds)",
      planet(earth, true, dataBelow) },
    { "full Earth + data layer, interpolated before mapping", planet(earth, true, dataInterpolated) },
    { "full Earth + data layer above the clouds", planet(earth, true, dataAbove) },
  };
  enum
  {
    STOCK,
    DAY,
    DAY_NIGHT,
    DAY_NIGHT_CLOUDS,
    EARTH,
    MOON,
    VTK_NORMAL_MAPPING,
    TINY_EARTH,
    EARTH_SHADOWS,
    EARTH_GLINT_ALPHA,
    EARTH_GLINT_MASK,
    EARTH_LUNAR_LAMBERT,
    EARTH_SPHERICAL_UV,
    EARTH_UNPACKED,
    EARTH_GLINT_MASK_UNPACKED,
    EARTH_SHADOWS_MAP,
    EARTH_CLAMPED_NIGHT,
    EARTH_SHADOWS_UNPACKED,
    LIT_SIDE,
    LIT_SIDE_SHADOWS,
    EARTH_AMBIENT,
    EARTH_AMBIENT_SHADOWS,
    EARTH_DATA,
    EARTH_DATA_INTERPOLATED,
    EARTH_DATA_ABOVE
  };

  std::printf(
    "Mesh: vtkTexturedSphereSource %dx%d (%lld triangles) with vtkTangentSpaceFilter frames\n\n",
    theta, phi, static_cast<long long>(mesh->GetNumberOfPolys()));
  std::printf("| variant | size | first frame ms (compile + upload at 800x600; resize at "
              "1920x1080) | median frame ms | frames |\n");
  std::printf("|---|---|---|---|---|\n");
  const int sizes[2][2] = { { 800, 600 }, { 1920, 1080 } };
  // All variants in one window, their frames interleaved (PlanetBenchmark.h).
  std::vector<std::array<double, 2>> median(variants.size());
  Scene scene;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  std::vector<vtkSmartPointer<vtkMapper>> mappers;
  for (const Variant& v : variants)
  {
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->GetProperty()->SetAmbient(0.0);
    actor->GetProperty()->SetDiffuse(1.0);
    actor->GetProperty()->SetSpecular(0.1);
    auto mapper = v.Setup(actor);
    mapper->SetInputDataObject(mesh);
    actor->SetMapper(mapper);
    actor->VisibilityOff();
    scene.Renderer->AddActor(actor);
    actors.push_back(actor);
    mappers.push_back(mapper);
  }
  scene.Renderer->ResetCameraClippingRange();
  auto show = [&](std::size_t k)
  {
    for (std::size_t j = 0; j < actors.size(); ++j)
    {
      actors[j]->SetVisibility(j == k);
    }
    actors[k]->RotateZ(0.5); // every frame really draws
  };
  for (int s = 0; s < 2; ++s)
  {
    scene.Window->SetSize(sizes[s][0], sizes[s][1]);
    const auto timings =
      planet_benchmark::TimeInterleaved(scene.Window, variants.size(), show, frames);
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
      median[v][s] = timings.MedianMs[v];
      std::printf("| %s | %dx%d | %.1f | %.2f | %d |\n", variants[v].Name, sizes[s][0], sizes[s][1],
                  timings.FirstMs[v], median[v][s], frames);
      std::fflush(stdout);
    }
  }
  // What each variant's shader reads (the layer key), to tell the paths apart.
  std::printf("\n| variant | layer key |\n|---|---|\n");
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    auto* pm = vtkPlanetMapper::SafeDownCast(mappers[v]);
    std::string key = pm ? pm->GetLayerKey() : "(VTK's)";
    for (std::size_t at = key.find('|'); at != std::string::npos; at = key.find('|', at + 2))
    {
      key.replace(at, 1, "\\|"); // a Markdown table cell
    }
    std::printf("| %s | %s |\n", variants[v].Name, key.c_str());
  }
  // Shader compile time per variant, without uploads: a second light changes
  // every variant's shader source (VTK and this mapper emit code per light),
  // so the first frame after adding it compiles a new program; the rest of
  // that frame is an ordinary frame, whose median is subtracted.
  scene.Window->SetSize(sizes[0][0], sizes[0][1]);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToSceneLight();
  fill->SetPosition(-20, -5, 3);
  fill->SetFocalPoint(0, 0, 0);
  fill->SetIntensity(0.2);
  scene.Renderer->AddLight(fill);
  std::printf(
    "\n| variant | shader compile ms at 800x600 (first frame with a second light, minus the "
    "median frame) |\n|---|---|\n");
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    show(v);
    const auto t0 = Clock::now();
    scene.Frame();
    std::printf("| %s | %.1f |\n", variants[v].Name, Ms(t0, Clock::now()) - median[v][0]);
  }
  scene.Renderer->RemoveLight(fill);
  for (auto& a : actors)
  {
    scene.Renderer->RemoveActor(a);
  }
  std::printf("\n| ratio (same run) | 800x600 | 1920x1080 | target |\n|---|---|---|---|\n");
  auto ratio = [&](const char* what, int a, int b, const char* target)
  {
    std::printf("| %s | %.2f | %.2f | %s |\n", what, median[a][0] / median[b][0],
                median[a][1] / median[b][1], target);
  };
  ratio("day only / stock", DAY, STOCK, "<= 1.1");
  ratio("day + night / stock", DAY_NIGHT, STOCK, "");
  ratio("day + night + clouds / stock", DAY_NIGHT_CLOUDS, STOCK, "");
  ratio("full Earth / stock", EARTH, STOCK, "<= 1.6");
  ratio("full Earth unpacked (4 reads) / stock", EARTH_UNPACKED, STOCK, "");
  ratio("reference: full Earth shader with 4x2 textures / stock", TINY_EARTH, STOCK, "");
  ratio("Moon / VTK built-in normal mapping", MOON, VTK_NORMAL_MAPPING, "<= 1.2");
  ratio("full Earth, faint ambient (day and night apart: 3 reads) / stock", EARTH_AMBIENT, STOCK,
        "");
  ratio("cloud shadows / full Earth", EARTH_SHADOWS, EARTH, "<= 1.2");
  ratio("cloud shadows / full Earth of 3 reads (faint ambient; shadows there too)",
        EARTH_AMBIENT_SHADOWS, EARTH_AMBIENT, "");
  ratio("cloud shadows, density map of its own / the same Earth without them", EARTH_SHADOWS_MAP,
        EARTH_CLAMPED_NIGHT, "");
  ratio("bound: the lit side's 2 reads / stock (a full Earth of fewer reads)", LIT_SIDE, STOCK, "");
  ratio("bound: the lit side's 3 reads with cloud shadows / its 2 reads", LIT_SIDE_SHADOWS,
        LIT_SIDE, "");
  ratio("cloud shadows, unpacked / full Earth unpacked", EARTH_SHADOWS_UNPACKED, EARTH_UNPACKED,
        "");
  ratio("ocean glint, mask in the day alpha / full Earth", EARTH_GLINT_ALPHA, EARTH, "<= 1.1");
  ratio("ocean glint, mask texture of its own, packed / full Earth", EARTH_GLINT_MASK, EARTH,
        "<= 1.1");
  ratio("bound: ocean glint, mask unpacked (one more read) / full Earth unpacked",
        EARTH_GLINT_MASK_UNPACKED, EARTH_UNPACKED, "");
  ratio("Lunar-Lambert / full Earth (Lambert)", EARTH_LUNAR_LAMBERT, EARTH, "<= 1.1");
  ratio("spherical texture coordinates / full Earth (mesh uv)", EARTH_SPHERICAL_UV, EARTH, "");
  ratio("data layer, below the clouds / full Earth", EARTH_DATA, EARTH, "<= 1.1");
  ratio("data layer, interpolated before mapping / full Earth", EARTH_DATA_INTERPOLATED, EARTH,
        "<= 1.1");
  ratio("data layer, above the clouds / full Earth", EARTH_DATA_ABOVE, EARTH, "<= 1.1");

  // A model grid of the MPAS 30-km mesh's size: an icosphere of 655,362
  // points (subdivision 8; MPAS's cells are the Voronoi cells around them)
  // coloured by a field, as ParaView's Surface representation draws it (VTK's
  // mapper, lit by a light) and with the planet look (the full Earth's layers
  // by spherical texture coordinates and the data layer), interleaved.
  vtkNew<vtkIcosphereSource> grid;
  grid->SetSubdivisions(8);
  grid->Update();
  auto model = vtkSmartPointer<vtkPolyData>::New();
  model->ShallowCopy(grid->GetOutput());
  AddDataField(model);
  std::vector<vtkSmartPointer<vtkActor>> gridActors;
  const char* gridNames[2] = { "stock vtkOpenGLPolyDataMapper coloured by the field (Surface)",
                               "vtkPlanetMapper: full Earth by spherical uv + data layer" };
  for (int k = 0; k < 2; ++k)
  {
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->GetProperty()->SetAmbient(0.0);
    actor->GetProperty()->SetDiffuse(1.0);
    actor->GetProperty()->SetSpecular(0.1);
    vtkSmartPointer<vtkMapper> mapper;
    if (k == 0)
    {
      mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
      ColourByData(mapper, false);
    }
    else
    {
      mapper = planet(earth, true, [](vtkPlanetMapper* m)
        {
          m->SetSphericalTextureCoordinates(true);
          ColourByData(m, false);
        })(actor);
    }
    mapper->SetInputDataObject(model);
    actor->SetMapper(mapper);
    actor->VisibilityOff();
    scene.Renderer->AddActor(actor);
    gridActors.push_back(actor);
  }
  for (auto& a : actors)
  {
    a->VisibilityOff();
  }
  auto showGrid = [&](std::size_t k)
  {
    for (std::size_t j = 0; j < gridActors.size(); ++j)
    {
      gridActors[j]->SetVisibility(j == k);
    }
    gridActors[k]->RotateZ(0.5);
  };
  std::printf("\nModel grid: vtkIcosphereSource subdivision 8, %lld points, %lld triangles, a "
              "point field\n\n| variant | size | median frame ms | / Surface |\n|---|---|---|---|\n",
              static_cast<long long>(model->GetNumberOfPoints()),
              static_cast<long long>(model->GetNumberOfPolys()));
  for (int s = 0; s < 2; ++s)
  {
    scene.Window->SetSize(sizes[s][0], sizes[s][1]);
    const auto t = planet_benchmark::TimeInterleaved(scene.Window, gridActors.size(), showGrid,
                                                     quick ? 3 : 20);
    for (std::size_t k = 0; k < gridActors.size(); ++k)
    {
      std::printf("| %s | %dx%d | %.2f | %.2f |\n", gridNames[k], sizes[s][0], sizes[s][1],
                  t.MedianMs[k], t.MedianMs[k] / t.MedianMs[0]);
    }
    std::fflush(stdout);
  }
  for (auto& a : gridActors)
  {
    scene.Renderer->RemoveActor(a);
  }

  // Error against run time: the normal map carries the detail, so how coarse
  // can the sphere be? Reference: 2048x1024.
  std::printf("\nMoon, normal-mapped, 800x600: image difference against a 2048x1024 sphere\n\n");
  std::printf("| sphere | triangles | median frame ms | mean abs diff (levels) | RMS | %% values "
              "off by > 8 |\n");
  std::printf("|---|---|---|---|---|---|\n");
  auto render = [&](int th, int ph, double& ms, long long& tris)
  {
    auto sphere = Sphere(th, ph);
    tris = sphere->GetNumberOfPolys();
    vtkActor* actor = scene.NewActor(800, 600);
    auto m = planet(moonLayers, false)(actor);
    m->SetInputDataObject(sphere);
    actor->SetMapper(m);
    ms = Time(scene, quick ? 3 : 15).MedianMs;
    actor->SetOrientation(0, 0, 0);
    scene.Frame();
    return Grab(scene.Window);
  };
  double refMs = 0;
  long long refTris = 0;
  auto reference = render(2048, 1024, refMs, refTris);
  const int levels[][2] = { { 32, 16 },   { 64, 32 },   { 128, 64 },
                            { 256, 128 }, { 512, 256 }, { 1024, 512 } };
  for (const auto& l : levels)
  {
    double ms = 0, mean = 0, rms = 0, over = 0;
    long long tris = 0;
    auto image = render(l[0], l[1], ms, tris);
    Difference(image, reference, mean, rms, over);
    std::printf("| %dx%d | %lld | %.2f | %.3f | %.3f | %.3f |\n", l[0], l[1], tris, ms, mean, rms,
                over);
    std::fflush(stdout);
  }
  std::printf("| 2048x1024 (reference) | %lld | %.2f | 0 | 0 | 0 |\n", refTris, refMs);
  return 0;
}
