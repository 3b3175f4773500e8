// vtkPlanetMapper on awkward input, measured on pixels and messages:
// - a texture larger than GL_MAX_TEXTURE_SIZE (VTK resamples it);
// - cloud masks with 1, 3 and 4 channels, and 16-bit and float images;
// - 16-bit and float colour layers (sRGB values the GPU does not decode);
// - a mesh without normals (day only: VTK's derivative normals);
// - a texture without an image (no input or no scalars): the layer ignored;
// - the render window closed and opened again (resources released, same image);
// - a shader that fails to compile: one error naming the layer set and quoting
//   the failing line, and VTK's own shading instead of a crash;
// - cloud shadows under every kind of light, their read shared or not.
#include "PlanetTestScene.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <cstdio>
#include <cstring>

using namespace planet_test;

namespace
{
vtkSmartPointer<vtkImageData> Constant(int nc, int value)
{
  return MakeImage(8, 4, nc,
                   [=](double, double, unsigned char* p)
                   {
                     for (int k = 0; k < nc; ++k)
                     {
                       p[k] = static_cast<unsigned char>(k == 3 ? 255 : value);
                     }
                   });
}

/// Constant(nc, value) as a 16-bit (value * 257) or float (value / 255) image.
vtkSmartPointer<vtkImageData> ConstantWide(int nc, int value, int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(8, 4, 1);
  image->AllocateScalars(type, nc);
  const double v = type == VTK_UNSIGNED_SHORT ? value * 257.0 : value / 255.0;
  image->GetPointData()->GetScalars()->Fill(v);
  return image;
}

/// A mapper whose layer code has an error, as a broken snippet would.
class BrokenMapper : public vtkPlanetMapper
{
public:
  static BrokenMapper* New();
  vtkTypeMacro(BrokenMapper, vtkPlanetMapper);

protected:
  std::string GetLayerFragmentCode() override
  {
    return this->Superclass::GetLayerFragmentCode() + "  planetColor = undefinedThing;\n";
  }
};
vtkStandardNewMacro(BrokenMapper);

void HugeTexture()
{
  Scene s(160, 160, 32);
  s.LookFrom(0, 0);
  s.SunFrom(0, 0);
  s.Render();
  const int maxSize =
    vtkTextureObject::GetMaximumTextureSize(vtkOpenGLRenderWindow::SafeDownCast(s.Window));
  std::cout << "  GL_MAX_TEXTURE_SIZE " << maxSize << "\n";
  s.SetLayer(vtkPlanetMapper::DAY,
             MakeImage(maxSize + 64, 4, 3,
                       [](double, double, unsigned char* p)
                       {
                         p[0] = 200;
                         p[1] = 100;
                         p[2] = 50;
                       }));
  auto image = s.Capture();
  Expect(PixelNear(image, 80, 80, 200, 100, 50, 3),
         "a texture wider than GL_MAX_TEXTURE_SIZE is drawn (resampled), not black");
  // Day and night that wide cannot share one array texture: two textures,
  // which VTK resamples, rather than an array the GPU refuses.
  s.SetLayer(vtkPlanetMapper::NIGHT,
             MakeImage(maxSize + 64, 4, 3,
                       [](double, double, unsigned char* p) { p[0] = p[1] = p[2] = 255; }));
  image = s.Capture();
  Expect(s.Mapper->GetLayerKey().find("day's read") == std::string::npos &&
           PixelNear(image, 80, 80, 200, 100, 50, 3),
         "day and night wider than GL_MAX_TEXTURE_SIZE: two textures (resampled), not black");
}

void MaskChannels()
{
  Scene s(120, 120, 32);
  s.LookFrom(0, 0);
  s.SunFrom(30, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 40));
  s.SetLayer(vtkPlanetMapper::CLOUDS, Constant(3, 230));
  vtkSmartPointer<vtkImageData> reference;
  for (int nc : { 1, 3, 4 })
  {
    s.SetLayer(vtkPlanetMapper::CLOUD_MASK, Constant(nc, 128));
    auto image = s.Capture();
    if (!reference)
    {
      reference = image;
      continue;
    }
    Expect(MaxDifference(image, reference, 0) <= 1,
           "a " + std::to_string(nc) + "-channel mask gives the 1-channel mask's image");
  }
  // 16 bits: 128 * 257 / 65535 = 128 / 255.
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, ConstantWide(1, 128, VTK_UNSIGNED_SHORT));
  auto sixteen = s.Capture();
  Expect(MaxDifference(sixteen, reference, 0) <= 2, "a 16-bit mask reads as its value / 65535");
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, ConstantWide(1, 128, VTK_FLOAT));
  auto floating = s.Capture();
  Expect(MaxDifference(floating, reference, 0) <= 2, "a float mask in [0, 1] reads as its value");
}

// Colour layers hold sRGB values whatever their type: 16-bit and float
// images must give the 8-bit image's colours on the lit and the night side.
void WideColourLayers()
{
  Scene s(120, 120, 32);
  s.LookFrom(0, 0);
  s.SunFrom(60, 0); // the terminator crosses the view
  const int values[] = { 150, 200, 220 };
  const int layers[] = { vtkPlanetMapper::DAY, vtkPlanetMapper::NIGHT, vtkPlanetMapper::CLOUDS };
  const char* names[] = { "day", "night", "cloud" };
  for (int i = 0; i < 3; ++i)
  {
    s.SetLayer(layers[i], Constant(3, values[i]));
  }
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, Constant(1, 100));
  auto reference = s.Capture();
  for (int type : { VTK_UNSIGNED_SHORT, VTK_FLOAT })
  {
    const std::string typeName = type == VTK_FLOAT ? "float" : "16-bit";
    for (int i = 0; i < 3; ++i)
    {
      s.SetLayer(layers[i], ConstantWide(3, values[i], type));
      auto image = s.Capture();
      const int d = MaxDifference(image, reference, 0);
      std::cout << "  " << typeName << " " << names[i] << ": max difference " << d << "\n";
      Expect(d <= 2, "a " + typeName + " " + names[i] + " texture gives the 8-bit one's colours");
      s.SetLayer(layers[i], Constant(3, values[i]));
    }
  }
}

void NoNormals()
{
  Scene s(160, 160, 64);
  s.LookFrom(0, 0);
  s.SunFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 180));
  auto with = s.Capture();
  vtkNew<vtkPlanetMapper> bare;
  vtkNew<vtkPolyData> noNormals;
  s.Sphere->Update();
  noNormals->ShallowCopy(s.Sphere->GetOutput());
  noNormals->GetPointData()->SetNormals(nullptr);
  bare->SetInputData(noNormals);
  s.Actor->SetMapper(bare);
  auto without = s.Capture();
  const int c = Pixel(without, 80, 80)[0];
  std::cout << "  centre with normals " << int(Pixel(with, 80, 80)[0]) << ", without " << c << "\n";
  Expect(std::abs(c - Pixel(with, 80, 80)[0]) <= 3,
         "a mesh without normals is lit (facet normals)");
}

/// Lighting off on the property: VTK's unlit shader has no view position or
/// specular colour, which our code must not use; the day colour shows as it
/// is, and every layer, the clouds too, draws.
void LightingOff()
{
  Scene s(120, 120, 32);
  s.LookFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 150));
  s.SetLayer(vtkPlanetMapper::NIGHT, Constant(3, 60));
  s.Actor->GetProperty()->LightingOff();
  auto image = s.Capture();
  std::cout << "  unlit: " << s.Mapper->GetLayerKey() << "\n";
  Expect(PixelNear(image, 60, 60, 150, 150, 150, 1) &&
           s.Mapper->GetLayerKey().find("lights 0x0") != std::string::npos,
         "lighting off: the day colour as it is, no night lights, our shading (not VTK's)");
  s.SetLayer(vtkPlanetMapper::CLOUDS, Constant(3, 255));
  image = s.Capture();
  Expect(PixelNear(image, 60, 60, 255, 255, 255, 1), "lighting off: clouds of density 1 cover it");
}

/// Cloud shadows under every kind of light (VTK's headlight, a directional
/// light, a positional one, two lights), with their density in the night
/// texture's alpha (light 0's read shared with the city lights) and, with a
/// normal map, which forbids the sharing, in a map of its own: every program
/// compiles (no error), the key names the density's path, and the shadows
/// darken the picture.
void CloudShadowsUnderEveryLight()
{
  Scene s(96, 96, 16);
  s.LookFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 180));
  s.SetLayer(vtkPlanetMapper::NIGHT, Constant(3, 60));
  s.SetLayer(vtkPlanetMapper::CLOUDS, Constant(1, 255));
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, Constant(1, 120));
  vtkNew<vtkTest::ErrorObserver> errors;
  s.Mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  const char* kinds[] = { "headlight", "directional", "positional", "two lights" };
  for (bool normalMap : { false, true })
  {
    s.SetLayer(vtkPlanetMapper::NORMAL_MAP, normalMap ? Constant(3, 128) : nullptr);
    for (int kind = 0; kind < 4; ++kind)
    {
      s.Renderer->RemoveAllLights();
      vtkNew<vtkLight> first, second;
      first->DeepCopy(s.Sun); // positional, from (15, 15, 15)
      first->SetPositional(kind >= 2);
      if (kind == 0)
      {
        first->SetLightTypeToHeadlight();
      }
      s.Renderer->AddLight(first);
      if (kind == 3)
      {
        second->DeepCopy(s.Sun);
        second->SetPosition(15, -15, 5);
        s.Renderer->AddLight(second);
      }
      s.Mapper->SetCloudShadowStrength(0.0);
      auto plain = s.Capture();
      s.Mapper->SetCloudShadowStrength(0.8);
      auto shadowed = s.Capture();
      const std::string key = s.Mapper->GetLayerKey();
      const char* path = normalMap ? "cloud shadows(map)" : "cloud shadows(night alpha)";
      Expect(errors->GetErrorMessage().empty() && key.find(path) != std::string::npos &&
               MaxDifference(shadowed, plain, 8) > 8,
             std::string("cloud shadows, ") + kinds[kind] + (normalMap ? ", normal map" : "") +
               ": " + key);
      errors->Clear();
    }
  }
  s.Renderer->RemoveAllLights();
  s.Renderer->AddLight(s.Sun);
}

void MaskWithoutClouds()
{
  Scene s(96, 96, 16);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 180));
  auto plain = s.Capture();
  vtkNew<vtkTest::ErrorObserver> warnings;
  s.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  s.SetLayer(vtkPlanetMapper::CLOUD_MASK, Constant(1, 255));
  auto masked = s.Capture();
  Expect(warnings->GetWarningMessage().find("without a cloud texture") != std::string::npos &&
           !s.Mapper->GetLayerUsed(vtkPlanetMapper::CLOUD_MASK) &&
           MaxDifference(plain, masked, 0) == 0,
         "a cloud mask without clouds: a warning, and ignored");
}

// A texture VTK cannot upload (an image without scalars, or no input): VTK
// reports it; the layer is ignored with a warning instead of drawn black.
void TextureWithoutImage()
{
  Scene s(96, 96, 16);
  s.LookFrom(0, 0);
  s.SunFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 180));
  auto dayOnly = s.Capture();
  vtkNew<vtkTest::ErrorObserver> messages;
  s.Mapper->AddObserver(vtkCommand::WarningEvent, messages);
  for (bool withInput : { true, false })
  {
    vtkNew<vtkImageData> empty; // dimensions, but no scalars
    empty->SetDimensions(8, 4, 1);
    vtkNew<vtkTexture> night;
    night->AddObserver(vtkCommand::ErrorEvent, messages); // VTK's own report
    if (withInput)
    {
      night->SetInputData(empty);
    }
    vtkPlanetMapper::SetLayerTexture(s.Actor->GetProperty(), vtkPlanetMapper::NIGHT, night);
    auto image = s.Capture();
    const std::string what = withInput ? "an image without scalars" : "no input";
    Expect(messages->GetWarningMessage().find("\"planetNight\" is ignored: its texture has no "
                                              "image") != std::string::npos &&
             !s.Mapper->GetLayerUsed(vtkPlanetMapper::NIGHT) &&
             MaxDifference(image, dayOnly, 0) == 0,
           "a night texture with " + what + ": a warning, the layer ignored, the day image");
    messages->Clear();
    vtkPlanetMapper::SetLayerTexture(s.Actor->GetProperty(), vtkPlanetMapper::NIGHT, nullptr);
    s.Render();
  }
}

void CloseAndReopen()
{
  Scene s(160, 160, 32);
  s.LookFrom(0, 0);
  s.SunFrom(40, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 180));
  s.SetLayer(vtkPlanetMapper::NIGHT, Constant(3, 255));
  auto before = s.Capture();
  s.Window->Finalize(); // closes the window: releases textures, buffers, programs
  auto after = s.Capture();
  Expect(MaxDifference(before, after, 0) == 0, "closed and reopened, the same image");
}

void CompileFailure()
{
  // An observer takes the error (VTK's logger would print it as a test failure).
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkSmartPointer<vtkImageData> image;
  std::string t;
  {
    Scene s(64, 64, 16);
    vtkNew<BrokenMapper> broken;
    broken->AddObserver(vtkCommand::ErrorEvent, errors);
    broken->SetInputConnection(s.Frames->GetOutputPort());
    s.Actor->SetMapper(broken);
    s.LookFrom(0, 0);
    s.SunFrom(0, 0);
    s.SetLayer(vtkPlanetMapper::DAY, Constant(3, 180));
    s.SetLayer(vtkPlanetMapper::NIGHT, Constant(3, 255));
    image = s.Capture();
    t = errors->GetErrorMessage();
    errors->Clear();
    s.Render(); // the failed layer set is not compiled again
  }
  t += errors->GetErrorMessage();
  const std::size_t ours =
    t.find("The fragment shader for the layers day+night(day's read)|lights 3x1 does not compile");
  Expect(ours != std::string::npos, "the error names the layer set");
  Expect(ours != std::string::npos && t.find("undefinedThing", ours) != std::string::npos &&
           t.find("(", ours) != std::string::npos,
         "... and carries the compiler's message with the line");
  Expect(ours != std::string::npos && t.find("The fragment shader", ours + 1) == std::string::npos,
         "reported once, not every frame");
  // The compiler names the line ("0:N(col): error ..."); the message quotes it.
  unsigned long line = 0;
  const std::size_t log = t.find("does not compile: ");
  const bool numbered = log != std::string::npos &&
    std::sscanf(t.c_str() + log + std::strlen("does not compile: "), "%*d:%lu(", &line) == 1;
  Expect(numbered &&
           t.find("  line " + std::to_string(line) + ":   planetColor = undefinedThing;") !=
             std::string::npos,
         "... quoting the failing line");
  Expect(Pixel(image, 32, 32)[0] > 0, "no crash: drawn with VTK's own shading instead");
}
} // namespace

int TestPlanetMapperRobustness(int, char*[])
{
  HugeTexture();
  MaskChannels();
  WideColourLayers();
  NoNormals();
  LightingOff();
  CloudShadowsUnderEveryLight();
  MaskWithoutClouds();
  TextureWithoutImage();
  CloseAndReopen();
  CompileFailure();
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
