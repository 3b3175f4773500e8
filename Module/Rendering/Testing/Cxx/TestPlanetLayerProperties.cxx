// Properties of the layers measured on pixels (no baselines):
// - clouds: density 1 shows only the clouds, density 0 exactly no clouds,
//   values in between move monotonically from surface to clouds;
// - night lights: none on the lit hemisphere even where the night texture is
//   bright; on the night side the emitted colour is the night texture x gain;
// - colour: a fully lit texel with diffuse 1 reproduces the day texture;
// - normal map: a flat (0.5, 0.5, 1) map draws as no map; flipping the green
//   convention mirrors the relief lighting;
// - layers added and removed between renders rebuild the shader, an unchanged
//   set does not; the tangent attributes are on the GPU only with a normal map;
//   a normal map on a mesh without tangents is ignored with a warning.
#include "PlanetTestScene.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkTestErrorObserver.h"

using namespace planet_test;

namespace
{
vtkSmartPointer<vtkImageData> Constant(int r, int g, int b)
{
  return MakeImage(8, 4, 3,
                   [=](double, double, unsigned char* p)
                   {
                     p[0] = static_cast<unsigned char>(r);
                     p[1] = static_cast<unsigned char>(g);
                     p[2] = static_cast<unsigned char>(b);
                   });
}

vtkSmartPointer<vtkImageData> ConstantGrey(int v)
{
  return MakeImage(8, 4, 1,
                   [=](double, double, unsigned char* p) { p[0] = static_cast<unsigned char>(v); });
}

/// Counts BuildShaders calls to see when the mapper rebuilds its program.
class CountingMapper : public vtkPlanetMapper
{
public:
  static CountingMapper* New();
  vtkTypeMacro(CountingMapper, vtkPlanetMapper);
  int Builds = 0;

protected:
  void BuildShaders(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                    vtkActor* act) override
  {
    ++this->Builds;
    this->Superclass::BuildShaders(shaders, ren, act);
  }
};
vtkStandardNewMacro(CountingMapper);

void CloudDensity()
{
  Scene s(200, 200, 64);
  s.LookFrom(0, 0);
  s.SunFrom(40, 0);
  auto day = Constant(60, 120, 200), night = Constant(255, 220, 120),
       clouds = Constant(230, 230, 230);
  s.SetLayer(vtkPlanetMapper::DAY, day);
  s.SetLayer(vtkPlanetMapper::NIGHT, night);
  auto noClouds = s.Capture();
  s.SetLayer(vtkPlanetMapper::CLOUDS, clouds);
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, ConstantGrey(0));
  auto densityZero = s.Capture();
  Expect(MaxDifference(noClouds, densityZero, 0) <= 1, "density 0 = no cloud layer");

  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, ConstantGrey(255));
  auto densityOne = s.Capture();
  s.SetLayer(vtkPlanetMapper::DAY, nullptr);
  s.SetLayer(vtkPlanetMapper::NIGHT, nullptr);
  auto cloudsAlone = s.Capture();
  Expect(MaxDifference(densityOne, cloudsAlone, 0) <= 1,
         "density 1 = the clouds alone (no surface, no city lights)");
  Expect(MaxDifference(densityOne, noClouds, 0) > 50, "density 1 differs from no clouds");

  // Without a mask the density is the cloud texture's luminance (grey image)
  // or its alpha (4 components): both as a mask of the same value.
  s.SetLayer(vtkPlanetMapper::DAY, day);
  s.SetLayer(vtkPlanetMapper::NIGHT, night);
  s.SetLayer(vtkPlanetMapper::CLOUDS, Constant(128, 128, 128));
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, ConstantGrey(128));
  auto masked = s.Capture();
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, nullptr);
  auto luminance = s.Capture();
  Expect(s.Mapper->GetLayerKey().find("clouds(luminance)") != std::string::npos &&
           MaxDifference(masked, luminance, 0) <= 2,
         "no mask, grey clouds: density = the cloud image's value");
  s.SetLayer(vtkPlanetMapper::CLOUDS,
             MakeImage(8, 4, 4,
                       [](double, double, unsigned char* p)
                       {
                         p[0] = p[1] = p[2] = 128;
                         p[3] = 128;
                       }));
  auto alpha = s.Capture();
  Expect(s.Mapper->GetLayerKey().find("clouds(alpha)") != std::string::npos &&
           MaxDifference(masked, alpha, 0) <= 2,
         "no mask, RGBA clouds: density = alpha");
  s.SetLayer(vtkPlanetMapper::CLOUDS, clouds);

  // Monotonic in between, on a lit pixel (blue surface to white cloud) and on
  // a night pixel (city lights to black clouds).
  s.SetLayer(vtkPlanetMapper::DAY, day);
  s.SetLayer(vtkPlanetMapper::NIGHT, night);
  int lastLit = -1, lastNight = 256;
  bool monotonic = true;
  for (int d : { 0, 64, 128, 192, 255 })
  {
    s.SetLayer(vtkPlanetMapper::CLOUD_MASK, ConstantGrey(d));
    auto image = s.Capture();
    const int lit = Pixel(image, 130, 100)[0]; // sunward of the centre
    const int dark = Pixel(image, 25, 100)[0]; // far on the night side
    monotonic = monotonic && lit >= lastLit && dark <= lastNight;
    lastLit = lit;
    lastNight = dark;
  }
  Expect(monotonic, "partial density moves monotonically from surface to clouds");
}

void NightLights()
{
  Scene s(200, 200, 64);
  s.LookFrom(0, 0);
  s.SunFrom(70, 0);
  // Where the planet is lit: any non-black pixel of a white day texture.
  s.SetLayer(vtkPlanetMapper::DAY, Constant(255, 255, 255));
  auto lit = s.Capture();
  s.SetLayer(vtkPlanetMapper::DAY, Constant(0, 0, 0));
  s.SetLayer(vtkPlanetMapper::NIGHT, Constant(255, 255, 255));
  auto night = s.Capture();
  vtkIdType litPixels = 0, leaks = 0, shown = 0;
  for (int y = 0; y < 200; ++y)
  {
    for (int x = 0; x < 200; ++x)
    {
      const bool isLit = Pixel(lit, x, y)[0] > 0;
      litPixels += isLit;
      leaks += isLit && Pixel(night, x, y)[0] > 0;
      shown += !isLit && Pixel(night, x, y)[0] > 0;
    }
  }
  std::cout << "  lit pixels " << litPixels << ", city light on them " << leaks
            << ", city light elsewhere " << shown << "\n";
  Expect(litPixels > 5000 && leaks == 0, "no city light on the lit hemisphere");
  Expect(shown > 5000, "city lights on the night side");

  // Deep night: the emitted colour is the night texture times its gain
  // (added in linear light, encoded once).
  s.SunFrom(180, 0);
  for (double gain : { 1.0, 2.0 })
  {
    s.Mapper->SetNightLightGain(gain);
    s.SetLayer(vtkPlanetMapper::NIGHT, Constant(100, 60, 20));
    auto image = s.Capture();
    const unsigned char* c = Pixel(image, 100, 100);
    bool ok = true;
    const int texel[3] = { 100, 60, 20 };
    for (int k = 0; k < 3; ++k)
    {
      const double want = planet_test::DisplayLevel(gain * planet_test::LinearOfLevel(texel[k]));
      ok = ok && std::abs(c[k] - want) <= 1.5;
      std::cout << "  gain " << gain << " channel " << k << ": " << int(c[k]) << " want " << want
                << "\n";
    }
    Expect(ok, "night side shows the night texture x gain " + std::to_string(gain));
  }
  s.Mapper->SetNightLightGain(1.0);
}

void Colour()
{
  Scene s(201, 201, 64);
  s.LookFrom(0, 0);
  s.SunFrom(0, 0); // the sun behind the camera: N.L = 1 at the centre
  s.SetLayer(vtkPlanetMapper::DAY, Constant(200, 120, 60));
  auto image = s.Capture();
  Expect(PixelNear(image, 100, 100, 200, 120, 60, 2),
         "a fully lit texel (diffuse 1) reproduces the day colour within 2 levels");
}

void NormalMaps()
{
  Scene s(200, 200, 64);
  s.LookFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(180, 180, 180));
  s.Actor->GetProperty()->SetSpecular(0.3);
  s.Actor->GetProperty()->SetSpecularPower(20);
  s.SunFrom(50, 30);
  auto plain = s.Capture();
  // (0.5, 0.5, 1) in 8 bits: the decoding takes 128 as 0.
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP, Constant(128, 128, 255));
  auto flat = s.Capture();
  vtkIdType over = 0;
  const int worst = MaxDifference(plain, flat, 3, &over);
  std::cout << "  flat map vs none: max " << worst << " levels, " << over << " values over 3\n";
  Expect(s.Mapper->GetLayerUsed(vtkPlanetMapper::NORMAL_MAP), "normal map used");
  Expect(worst <= 2 && over == 0, "a flat (0.5,0.5,1) normal map draws as no normal map");

  // Tilted 30 degrees towards +v (north) in the OpenGL convention.
  const double a = 30.0 * M_PI / 180.0;
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP,
             Constant(128, static_cast<int>(std::round(128 + 127 * std::sin(a))),
                      static_cast<int>(std::round(128 + 127 * std::cos(a)))));
  s.SunFrom(0, 50);
  s.Mapper->SetNormalMapGreenUp(true);
  auto up = s.Capture();
  s.SunFrom(0, -50);
  s.Mapper->SetNormalMapGreenUp(false);
  auto down = s.Capture();
  // `down` mirrored top to bottom should be `up`.
  vtkIdType mismatched = 0;
  int worstMirror = 0;
  double sumUp = 0, sumFlat = 0;
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP, Constant(128, 128, 255));
  s.SunFrom(0, 50);
  auto flatNorth = s.Capture();
  for (int y = 0; y < 200; ++y)
  {
    for (int x = 0; x < 200; ++x)
    {
      const int d = std::abs(Pixel(up, x, y)[0] - Pixel(down, x, 199 - y)[0]);
      worstMirror = std::max(worstMirror, d);
      mismatched += d > 3;
      sumUp += Pixel(up, x, y)[0];
      sumFlat += Pixel(flatNorth, x, y)[0];
    }
  }
  std::cout << "  green flip mirror: max " << worstMirror << ", " << mismatched
            << " pixels over 3; brightness tilted/flat " << sumUp / sumFlat << "\n";
  Expect(mismatched <= 400, "flipping the green convention mirrors the relief lighting");
  Expect(sumUp > 1.1 * sumFlat, "a normal map tilted towards the sun brightens the image");
  s.Mapper->SetNormalMapGreenUp(true);
}

void LayerChanges()
{
  Scene s(160, 160, 32);
  vtkNew<CountingMapper> mapper;
  mapper->SetInputConnection(s.Frames->GetOutputPort());
  s.Actor->SetMapper(mapper);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(200, 200, 200));
  s.Render();
  const int first = mapper->Builds;
  s.Render();
  Expect(first >= 1 && mapper->Builds == first, "an unchanged layer set reuses the program");
  std::cout << "  VBO components: planetTangentMC "
            << mapper->GetVBOs()->GetNumberOfComponents("planetTangentMC") << ", planetBinormalMC "
            << mapper->GetVBOs()->GetNumberOfComponents("planetBinormalMC") << ", tangentMC "
            << mapper->GetVBOs()->GetNumberOfComponents("tangentMC") << "\n";
  Expect(mapper->GetVBOs()->GetNumberOfComponents("planetTangentMC") == 0 &&
           mapper->GetVBOs()->GetNumberOfComponents("planetBinormalMC") == 0 &&
           mapper->GetVBOs()->GetNumberOfComponents("tangentMC") == 0,
         "no tangent data on the GPU without a normal map");
  auto dayOnly = s.Capture();

  s.SetLayer(vtkPlanetMapper::NIGHT, Constant(255, 255, 255));
  s.Render();
  Expect(mapper->Builds > first && mapper->GetLayerKey().find("night") != std::string::npos,
         "adding a layer rebuilds the shader with its code");
  s.SetLayer(vtkPlanetMapper::NIGHT, nullptr);
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP, Constant(128, 128, 255));
  s.Render();
  Expect(mapper->GetVBOs()->GetNumberOfComponents("planetTangentMC") == 3 &&
           mapper->GetVBOs()->GetNumberOfComponents("planetBinormalMC") == 3,
         "tangents and binormals are uploaded with a normal map");
  const int withNormal = mapper->Builds;
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP, nullptr);
  auto again = s.Capture();
  Expect(mapper->Builds > withNormal && mapper->GetLayerKey().find("normal") == std::string::npos,
         "removing the normal map rebuilds without it");
  Expect(mapper->GetVBOs()->GetNumberOfComponents("planetTangentMC") == 0,
         "tangents leave the GPU with the normal map");
  Expect(MaxDifference(dayOnly, again, 0) == 0, "back to the same layers, the same image");

  // A normal map on a mesh without tangents: a warning, and the vertex normal.
  vtkNew<vtkPlanetMapper> bare;
  bare->SetInputConnection(s.Sphere->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> warnings;
  bare->AddObserver(vtkCommand::WarningEvent, warnings);
  s.Actor->SetMapper(bare);
  auto bareNoMap = s.Capture();
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP, Constant(200, 60, 230));
  auto bareWithMap = s.Capture();
  Expect(warnings->GetWarning() &&
           warnings->GetWarningMessage().find("Run vtkTangentSpaceFilter") != std::string::npos,
         "a normal map without tangents warns");
  Expect(!bare->GetLayerUsed(vtkPlanetMapper::NORMAL_MAP) &&
           MaxDifference(bareNoMap, bareWithMap, 0) == 0,
         "... and draws with the vertex normal, as without the map");
}
} // namespace

int TestPlanetLayerProperties(int, char*[])
{
  CloudDensity();
  NightLights();
  Colour();
  NormalMaps();
  LayerChanges();
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
