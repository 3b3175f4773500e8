// Tiled layers (vtkPlanetMapper::SetLayerTiles) on a map of 65536 x 32768
// texels, beyond any texture, made up on the fly by a provider whose every
// level has a colour of its own: the first render shows the coarsest level
// (read when the map opens) and nothing black; the view completes, at the
// level the texels' screen size predicts; the GPU cache stays within its
// budget; tiles that fail to read show their parent level, with one warning
// for them all;
// a map that does not open draws the property's texture with one error; a
// layer without tiles is the same image as before, bit for bit.
#include "PlanetTestScene.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositePlanetMapper.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPlanetTileProvider.h"

#include <atomic>

using namespace planet_test;

namespace
{
// Each level one colour; tiles of `FailLevel` and finer whose x is even fail.
class LevelColours : public vtkPlanetTileProvider
{
public:
  static LevelColours* New();
  vtkTypeMacro(LevelColours, vtkPlanetTileProvider);

  static void Colour(int level, unsigned char rgb[3])
  {
    rgb[0] = static_cast<unsigned char>(20 + 25 * level);
    rgb[1] = static_cast<unsigned char>(230 - 20 * level);
    rgb[2] = static_cast<unsigned char>(level % 2 ? 200 : 60);
  }

  int FailLevel = -1;
  bool Opens = true;
  std::atomic<int> Reads{ 0 };

protected:
  bool OpenMap(std::string& error) override
  {
    this->SetMap(65536, 32768, 3, -180.0);
    error = this->Opens ? "" : "LevelColours: refused to open";
    return this->Opens;
  }
  bool ReadLevelRegion(int level, int x, int, int width, int height, unsigned char* rgba,
                       int rowStride, std::string& error) override
  {
    ++this->Reads;
    if (level <= this->FailLevel && (x / this->TileSize) % 2 == 0)
    {
      error = "LevelColours: level " + std::to_string(level) + " fails here";
      return false;
    }
    unsigned char rgb[3];
    Colour(level, rgb);
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        unsigned char* t = rgba + (static_cast<std::size_t>(j) * rowStride + i) * 4;
        t[0] = rgb[0];
        t[1] = rgb[1];
        t[2] = rgb[2];
        t[3] = 255;
      }
    }
    return true;
  }
};
vtkStandardNewMacro(LevelColours);

// Counts the warnings and errors an object gives.
struct Messages : public vtkCommand
{
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? Errors : Warnings)
      .push_back(data ? static_cast<const char*>(data) : "");
  }
  std::vector<std::string> Warnings, Errors;
};

// The level nearest to the one a fragment at the disc's centre takes: the
// pixel's footprint on the surface in level-0 texels, seen from `distance`
// radii with a 30-degree view angle over `pixels`.
int ExpectedLevel(double distance, int pixels, int width)
{
  const double footprint = (distance - 1.0) * 2.0 * std::tan(vtkMath::RadiansFromDegrees(15.0)) / pixels;
  return static_cast<int>(std::floor(std::log2(footprint * width / (2.0 * vtkMath::Pi())) + 0.5));
}

// One render, as it is (Scene::Capture renders twice: vtkWindowToImageFilter renders again).
vtkSmartPointer<vtkImageData> RenderOnce(Scene& scene)
{
  scene.Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(scene.Window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

// Renders until the view is complete (at most `renders` times).
int RenderUntilComplete(Scene& scene, int renders)
{
  int count = 0;
  do
  {
    scene.Mapper->WaitForTiles();
    scene.Render();
    ++count;
  } while (!scene.Mapper->GetTilesComplete() && count < renders);
  return count;
}

bool SameColour(const unsigned char* pixel, const unsigned char rgb[3], int tolerance)
{
  return std::abs(pixel[0] - rgb[0]) <= tolerance && std::abs(pixel[1] - rgb[1]) <= tolerance &&
    std::abs(pixel[2] - rgb[2]) <= tolerance;
}

void TestLevels()
{
  const int size = 400;
  Scene scene(size, size, 128);
  scene.Window->SetOffScreenRendering(1);
  scene.Actor->GetProperty()->LightingOff(); // the map's colours as they are
  vtkNew<LevelColours> tiles;
  tiles->InterpolateOff(); // one level per fragment: its colour says which
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  scene.Mapper->SetTileCacheSize(256);
  const double distance = 1.351;
  scene.LookFrom(30, 10, distance);

  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
                          { static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(call)); });
  scene.Mapper->AddObserver(vtkCommand::ProgressEvent, onProgress);
  auto first = RenderOnce(scene);
  const int coarsest = tiles->GetFirstSmallLevel(); // the finest of the levels read at open
  unsigned char rgb[3];
  LevelColours::Colour(coarsest, rgb);
  const unsigned char* centre = Pixel(first, size / 2, size / 2);
  Expect(SameColour(centre, rgb, 1),
         "the first render shows the levels read at open (level " + std::to_string(coarsest) + ") (" +
           std::to_string(centre[0]) + " " + std::to_string(centre[1]) + " " +
           std::to_string(centre[2]) + ")");
  Expect(scene.Mapper->GetLayerKey().find("tiled(day)") != std::string::npos,
         "the key names the tiled layer: " + scene.Mapper->GetLayerKey());

  const int renders = RenderUntilComplete(scene, 60);
  Expect(scene.Mapper->GetTilesComplete(),
         "the view completes after " + std::to_string(renders) + " renders (" +
           std::to_string(scene.Mapper->GetNumberOfResidentTiles(vtkPlanetMapper::DAY)) +
           " tiles resident, " +
           std::to_string(scene.Mapper->GetNumberOfTilesRead(vtkPlanetMapper::DAY)) + " read)");
  // (VTK's own pipeline update of the mapper sends a progress of 1 first.)
  const auto waiting = std::find_if(progress.begin(), progress.end(), [](double p) { return p < 1.0; });
  Expect(waiting != progress.end() && progress.back() == 1.0,
         "progress events while tiles are pending (" + std::to_string(progress.size()) +
           " events, from " + (waiting == progress.end() ? "-" : std::to_string(*waiting)) +
           "), then 1");
  auto done = scene.Capture();
  const int level = ExpectedLevel(distance, size, tiles->GetWidth());
  LevelColours::Colour(level, rgb);
  centre = Pixel(done, size / 2, size / 2);
  Expect(SameColour(centre, rgb, 1),
         "the centre shows level " + std::to_string(level) + ", as the texels' screen size says (" +
           std::to_string(centre[0]) + " " + std::to_string(centre[1]) + " " +
           std::to_string(centre[2]) + ")");
  const long long bytes = scene.Mapper->GetTileCacheBytes(vtkPlanetMapper::DAY);
  Expect(bytes > 0 && bytes <= 256LL << 20,
         "the GPU cache is within 256 MiB: " + std::to_string(bytes >> 20) + " MiB");
  // No pixel of the disc black: every fragment found a resident level.
  int black = 0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const unsigned char* p = Pixel(done, x, y);
      black += p[0] + p[1] + p[2] == 0;
    }
  }
  Expect(black == 0, "no black pixel (" + std::to_string(black) + ")");
}

void TestFailures()
{
  const int size = 400;
  Scene scene(size, size, 128);
  scene.Window->SetOffScreenRendering(1);
  scene.Actor->GetProperty()->LightingOff();
  vtkNew<LevelColours> tiles;
  tiles->InterpolateOff();
  tiles->FailLevel = 2; // levels 0-2, even tile columns
  vtkNew<Messages> messages;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, messages);
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  scene.LookFrom(30, 10, 1.351);
  RenderUntilComplete(scene, 60);
  auto image = scene.Capture();
  // Where level 2 failed, level 3 shows; elsewhere level 2.
  unsigned char two[3], three[3];
  LevelColours::Colour(2, two);
  LevelColours::Colour(3, three);
  int twos = 0, threes = 0, other = 0;
  for (int y = 100; y < 300; ++y)
  {
    for (int x = 100; x < 300; ++x)
    {
      const unsigned char* p = Pixel(image, x, y);
      SameColour(p, two, 1) ? ++twos : SameColour(p, three, 1) ? ++threes : ++other;

    }
  }
  Expect(twos > 0 && threes > 0 && other == 0,
         "failed tiles show their parent level: " + std::to_string(twos) + " pixels of level 2, " +
           std::to_string(threes) + " of level 3, " + std::to_string(other) + " other");
  Expect(scene.Mapper->GetNumberOfFailedTiles(vtkPlanetMapper::DAY) > 0, "failed tiles are counted");
  Expect(messages->Warnings.size() == 1,
         "the failures are reported once (" + std::to_string(messages->Warnings.size()) + " warnings)");
  Expect(!messages->Warnings.empty() &&
           messages->Warnings[0].find("level 2 fails here") != std::string::npos &&
           messages->Warnings[0].find("parent level") != std::string::npos,
         "the warning says what failed and what is shown: " +
           (messages->Warnings.empty() ? std::string() : messages->Warnings[0]));
}

// vtkCompositePlanetMapper draws the same tiles (VTK's helper uploads no
// texture coordinates for a property without textures: ours does).
void TestComposite()
{
  const int size = 300;
  Scene scene(size, size, 64);
  scene.Window->SetOffScreenRendering(1);
  scene.Actor->GetProperty()->LightingOff();
  vtkNew<LevelColours> tiles;
  tiles->InterpolateOff();
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  scene.LookFrom(30, 10, 1.351);
  RenderUntilComplete(scene, 60);
  auto single = scene.Capture();
  scene.Frames->Update();
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, scene.Frames->GetOutput());
  vtkNew<vtkCompositePlanetMapper> composite;
  composite->SetInputDataObject(blocks);
  composite->GetPlanetMapper()->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  scene.Actor->SetMapper(composite);
  int renders = 0;
  do
  {
    composite->GetPlanetMapper()->WaitForTiles();
    scene.Render();
  } while (!composite->GetPlanetMapper()->GetTilesComplete() && ++renders < 60);
  auto blocked = scene.Capture();
  Expect(composite->GetPlanetMapper()->GetTilesComplete() && MaxDifference(single, blocked, 1) <= 1,
         "vtkCompositePlanetMapper draws the tiles as vtkPlanetMapper does (" +
           std::to_string(MaxDifference(single, blocked, 1)) + " levels apart)");
}

void TestRefusedMap(int argc, char* argv[])
{
  const int size = 200;
  Scene scene(size, size, 64);
  scene.Window->SetOffScreenRendering(1);
  auto day = ReadImage(argc, argv, "Textures/earth_day.jpg");
  scene.SetLayer(vtkPlanetMapper::DAY, day);
  auto plain = scene.Capture();
  vtkNew<LevelColours> tiles;
  tiles->Opens = false;
  vtkNew<Messages> messages;
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  auto refused = scene.Capture();
  scene.Render();
  Expect(messages->Errors.size() == 1 &&
           messages->Errors[0].find("refused to open") != std::string::npos,
         "a map that does not open: one error (" + std::to_string(messages->Errors.size()) + ")");
  Expect(MaxDifference(plain, refused, 0) == 0, "and the property's texture is drawn instead");
  // A cache too small for the levels kept at all times: one error, no tiles.
  vtkNew<LevelColours> big;
  vtkNew<Messages> small;
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, small);
  scene.Mapper->SetTileCacheSize(4);
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, big);
  auto starved = scene.Capture();
  scene.Render();
  const std::string said = small->Errors.empty() ? "" : small->Errors[0];
  Expect(small->Errors.size() == 1 && said.find("tile cache of 4 MiB holds 9 tiles") != std::string::npos &&
           MaxDifference(plain, starved, 0) == 0,
         "a cache too small for the small levels: one error, the texture drawn (" +
           said.substr(std::min(said.size(), said.find("The tiled"))) + ")");
  scene.Mapper->SetTileCacheSize(256);
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, nullptr);
  auto again = scene.Capture();
  Expect(MaxDifference(plain, again, 0) == 0 &&
           scene.Mapper->GetLayerKey().find("tiled") == std::string::npos,
         "without tiles the image is the texture's, bit for bit");
}
} // namespace

int TestPlanetTiledLayer(int argc, char* argv[])
{
  TestLevels();
  TestFailures();
  TestComposite();
  TestRefusedMap(argc, argv);
  return Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
