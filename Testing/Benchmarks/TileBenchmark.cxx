// Tiled layers against map size, in one run (docs/benchmarks.md):
// 1. the frame with a day layer read from tiles of maps 1k to 64k wide against
//    the same frame with the bundled 1k texture, 800x600 and 1920x1080, the
//    view complete (every tile it asks for resident), interleaved frames
//    (ratios to the faster of two plain-texture variants);
// 2. a jump from the whole globe to a close-up of the 64k map: renders and
//    time until the view is complete, and the slowest frame meanwhile
//    against a steady frame;
// 3. tiles read per second from a COG by vtkPlanetTileSource (1 and 2
//    threads) against GDAL's own RasterIO of the same windows (the reader's
//    bound).
// The tiled maps of (1) and (2) are made up on the fly (a smooth pattern), so
// that the frames measure the virtual texture and not the disk.
//
// Usage: TileBenchmark TEXTURE_DIR [--quick]
#include "PlanetBenchmark.h"
#include "PlanetTestMaps.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkPlanetMapper.h"
#include "vtkPlanetTileProvider.h"
#include "vtkPlanetTileSource.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTexturedSphereSource.h"
#include "vtkObjectFactory.h"

#include <cpl_vsi.h>

#include <atomic>
#include <cmath>
#include <thread>

using namespace planet_benchmark;

namespace
{
// A smooth pattern of any size, computed per texel.
class Pattern : public vtkPlanetTileProvider
{
public:
  static Pattern* New();
  vtkTypeMacro(Pattern, vtkPlanetTileProvider);
  int Size = 1024;

protected:
  bool OpenMap(std::string&) override
  {
    this->SetMap(this->Size, this->Size / 2, 3, -180.0);
    return true;
  }
  bool ReadLevelRegion(int level, int x, int y, int width, int height, unsigned char* rgba,
                       int rowStride, std::string&) override
  {
    const double w = this->GetLevelWidth(level), h = this->GetLevelHeight(level);
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const double lon = 6.2831853 * (x + i + 0.5) / w, lat = 3.1415927 * (y + j + 0.5) / h;
        unsigned char* t = rgba + (static_cast<std::size_t>(j) * rowStride + i) * 4;
        t[0] = static_cast<unsigned char>(127 + 100 * std::sin(7 * lon) * std::sin(lat));
        t[1] = static_cast<unsigned char>(127 + 100 * std::cos(5 * lat + lon));
        t[2] = static_cast<unsigned char>(127 + 100 * std::sin(40 * lon + 30 * lat));
        t[3] = 255;
      }
    }
    return true;
  }
};
vtkStandardNewMacro(Pattern);

struct Planet
{
  vtkNew<vtkPlanetMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkSmartPointer<Pattern> Tiles;
};

void PlaceCamera(vtkRenderer* renderer, double lonDeg, double latDeg, double distance)
{
  const double lon = vtkMath::RadiansFromDegrees(lonDeg + 180.0), lat = vtkMath::RadiansFromDegrees(latDeg);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(distance * std::cos(lat) * std::cos(lon), distance * std::cos(lat) * std::sin(lon),
                      distance * std::sin(lat));
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
}

// Renders until the mapper's view is complete; the number of renders.
int Complete(vtkRenderWindow* window, vtkPlanetMapper* mapper)
{
  int renders = 0;
  do
  {
    mapper->WaitForTiles();
    Frame(window);
    ++renders;
  } while (!mapper->GetTilesComplete() && renders < 2000);
  return renders;
}

void FrameTimes(const Arguments& args, int frames)
{
  const int sizes[] = { 1024, 4096, 16384, 65536 };
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(512);
  sphere->SetPhiResolution(256);
  auto day = ReadTexture(args.TextureDir, "earth_day.jpg", true);
  std::vector<std::unique_ptr<Planet>> planets;
  for (int k = 0; k < 6; ++k)
  {
    planets.emplace_back(new Planet);
    Planet& p = *planets.back();
    p.Mapper->SetInputConnection(sphere->GetOutputPort());
    p.Actor->SetMapper(p.Mapper);
    p.Actor->GetProperty()->SetAmbient(0.0);
    p.Actor->GetProperty()->SetDiffuse(1.0);
    if (k == 0 || k == 5)
    {
      vtkPlanetMapper::SetLayerTexture(p.Actor->GetProperty(), vtkPlanetMapper::DAY, day);
    }
    else
    {
      p.Tiles = vtkSmartPointer<Pattern>::New();
      p.Tiles->Size = sizes[k - 1];
      p.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, p.Tiles);
    }
  }
  // The plain texture first and last: a frame drawn right after a tiled one
  // sometimes runs slower (the plain texture's, not the tiles' path), and the
  // ratios take the faster of the two.
  const char* names[] = { "plain 1k texture", "tiled 1k", "tiled 4k", "tiled 16k", "tiled 64k",
                          "plain 1k again" };
  std::printf("\n1. Frame time, day layer only, the whole globe in view (median of %d interleaved frames)\n",
              frames);
  std::printf("%-18s %14s %8s %14s %8s\n", "map", "800x600 ms", "ratio", "1920x1080 ms", "ratio");
  std::vector<double> medians[2];
  for (int s = 0; s < 2; ++s)
  {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(s == 0 ? 800 : 1920, s == 0 ? 600 : 1080);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->SetPosition(15, 15, 15);
    renderer->AddLight(sun);
    for (auto& p : planets)
    {
      renderer->AddActor(p->Actor);
      p->Actor->VisibilityOff();
    }
    PlaceCamera(renderer, -25, 20, 4.4);
    // Each tiled view complete before it is timed.
    for (auto& p : planets)
    {
      p->Actor->VisibilityOn();
      Complete(window, p->Mapper);
      p->Actor->VisibilityOff();
    }
    int turn = 0;
    const Timings t = TimeInterleaved(window, planets.size(),
                                      [&](std::size_t v)
                                      {
                                        for (std::size_t k = 0; k < planets.size(); ++k)
                                        {
                                          planets[k]->Actor->SetVisibility(k == v);
                                        }
                                        // A tenth of a degree to and fro: every frame draws,
                                        // the same tiles serve.
                                        planets[v]->Actor->SetOrientation(0, 0, (++turn % 2) * 0.1);
                                      },
                                      frames);
    medians[s] = t.MedianMs;
    for (auto& p : planets)
    {
      renderer->RemoveActor(p->Actor);
      p->Actor->ReleaseGraphicsResources(window);
    }
  }
  const double plain[2] = { std::min(medians[0][0], medians[0][5]),
                            std::min(medians[1][0], medians[1][5]) };
  for (std::size_t k = 0; k < planets.size(); ++k)
  {
    std::printf("%-18s %14.2f %8.2f %14.2f %8.2f\n", names[k], medians[0][k],
                medians[0][k] / plain[0], medians[1][k], medians[1][k] / plain[1]);
  }
}

void Jump(int width, int height)
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(512);
  sphere->SetPhiResolution(256);
  Planet p;
  p.Mapper->SetInputConnection(sphere->GetOutputPort());
  p.Actor->SetMapper(p.Mapper);
  p.Tiles = vtkSmartPointer<Pattern>::New();
  p.Tiles->Size = 65536;
  p.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, p.Tiles);
  p.Mapper->SetTileCacheSize(256);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  renderer->AddActor(p.Actor);
  PlaceCamera(renderer, -25, 20, 4.4);
  Complete(window, p.Mapper);
  std::vector<double> steady;
  for (int i = 0; i < 9; ++i)
  {
    const auto a = Clock::now();
    Frame(window);
    steady.push_back(Ms(a, Clock::now()));
  }
  std::sort(steady.begin(), steady.end());
  PlaceCamera(renderer, 10, 45, 1.02);
  const auto start = Clock::now();
  double slowest = 0.0;
  int renders = 0;
  do
  {
    const auto a = Clock::now();
    Frame(window); // never waits for the loaders: what is resident is drawn
    slowest = std::max(slowest, Ms(a, Clock::now()));
    ++renders;
    std::this_thread::sleep_for(std::chrono::milliseconds(5)); // an interactive window's pace
  } while (!p.Mapper->GetTilesComplete() && renders < 5000);
  const double total = Ms(start, Clock::now());
  std::vector<double> close;
  for (int i = 0; i < 9; ++i)
  {
    const auto a = Clock::now();
    Frame(window);
    close.push_back(Ms(a, Clock::now()));
  }
  std::sort(close.begin(), close.end());
  std::printf("\n2. Jump from the globe to a close-up (2%% of a radius up) of the 64k map, %dx%d, "
              "256 MiB cache\n",
              width, height);
  std::printf("  complete after %d renders, %.0f ms; %lld tiles read, %d resident of %d slots, "
              "GPU cache %lld MiB, CPU peak %.1f MiB\n",
              renders, total, p.Mapper->GetNumberOfTilesRead(0), p.Mapper->GetNumberOfResidentTiles(0),
              p.Mapper->GetNumberOfTileSlots(0), p.Mapper->GetTileCacheBytes(0) >> 20,
              p.Mapper->GetPeakTileMemoryBytes(0) / 1048576.0);
  std::printf("  steady frame %.2f ms (globe) and %.2f ms (close-up); slowest frame meanwhile %.2f ms "
              "= %.2fx the close-up's\n",
              steady[steady.size() / 2], close[close.size() / 2], slowest,
              slowest / close[close.size() / 2]);
}

void ReadRates(bool quick)
{
  const int width = quick ? 8192 : 16384, height = width / 2;
  const std::string path = "/vsimem/tile-benchmark.tif";
  std::string error;
  planettest::MapOptions options;
  options.Overviews.clear();
  const std::string plain = "/vsimem/tile-benchmark-plain.tif";
  if (!planettest::WriteMap(plain, width, height,
                            [](int x, int y, unsigned char rgb[3])
                            {
                              rgb[0] = static_cast<unsigned char>(x * 7 + y);
                              rgb[1] = static_cast<unsigned char>((x ^ y) * 3);
                              rgb[2] = static_cast<unsigned char>(std::sin(x * 0.01) * 100 + y % 97);
                            },
                            options, error) ||
      !planettest::CopyMap(plain, path, "COG", { "COMPRESS=DEFLATE", "BLOCKSIZE=256" }, error))
  {
    std::printf("cannot write the COG: %s\n", error.c_str());
    return;
  }
  VSIUnlink(plain.c_str());
  // Each run opens the file afresh: no run reads blocks another decoded.
  int columns = 0, rows = 0;
  {
    vtkNew<vtkPlanetTileSource> probe;
    probe->SetFileName(path.c_str());
    probe->Initialize();
    columns = probe->GetNumberOfTilesX(0);
    rows = probe->GetNumberOfTilesY(0);
  }
  const int count = columns * rows;
  std::printf("\n3. Tiles of 256 texels (and borders) read per second from a %dx%d DEFLATE COG "
              "in memory (/vsimem), level 0, all %d tiles, each run on a freshly opened file\n",
              width, height, count);
  auto gdalAlone = [&]
  {
    // GDAL alone: the same windows (256 + 2 texels) into pixel-interleaved RGBA.
    GDALDatasetH dataset = GDALOpen(path.c_str(), GA_ReadOnly);
    std::vector<unsigned char> buffer(258 * 258 * 4);
    int bands[3] = { 1, 2, 3 };
    const auto a = Clock::now();
    for (int k = 0; k < count; ++k)
    {
      const int x0 = std::max(0, (k % columns) * 256 - 1), y0 = std::max(0, (k / columns) * 256 - 1);
      const int w = std::min(258, width - x0), h = std::min(258, height - y0);
      if (GDALDatasetRasterIO(dataset, GF_Read, x0, y0, w, h, buffer.data(), w, h, GDT_Byte, 3,
                              bands, 4, 4LL * w, 1) != CE_None)
      {
        std::printf("GDAL failed to read\n");
      }
    }
    const double rate = count / (Ms(a, Clock::now()) / 1000.0);
    GDALClose(dataset);
    return rate;
  };
  auto source = [&](int threads)
  {
    vtkNew<vtkPlanetTileSource> tiles;
    tiles->SetFileName(path.c_str());
    tiles->Initialize();
    std::atomic<int> next(0);
    const auto a = Clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back(
        [&]
        {
          std::vector<unsigned char> tile(tiles->GetTileBytes());
          std::string why;
          for (int k = next++; k < count; k = next++)
          {
            tiles->ReadTile(0, k % columns, k / columns, tile.data(), why);
          }
        });
    }
    for (std::thread& thread : pool)
    {
      thread.join();
    }
    return count / (Ms(a, Clock::now()) / 1000.0);
  };
  // Interleaved, best of three each.
  double best[3] = { 0, 0, 0 };
  for (int round = 0; round < 3; ++round)
  {
    best[0] = std::max(best[0], gdalAlone());
    best[1] = std::max(best[1], source(1));
    best[2] = std::max(best[2], source(2));
  }
  std::printf("  GDALDatasetRasterIO, 1 thread:   %8.0f tiles/s (the reader's bound)\n", best[0]);
  std::printf("  vtkPlanetTileSource, 1 thread:   %8.0f tiles/s (%.2fx)\n", best[1], best[1] / best[0]);
  std::printf("  vtkPlanetTileSource, 2 threads:  %8.0f tiles/s (%.2fx)\n", best[2], best[2] / best[0]);
  VSIUnlink(path.c_str());
}
} // namespace

int main(int argc, char* argv[])
{
  const Arguments args = ParseArguments(argc, argv, { "--quick" });
  const bool quick = args.Has("--quick");
  std::printf("TileBenchmark: tiled layers (vtkPlanetMapper::SetLayerTiles) against map size\n");
  FrameTimes(args, quick ? 5 : 15);
  Jump(800, 600);
  ReadRates(quick);
  return 0;
}
