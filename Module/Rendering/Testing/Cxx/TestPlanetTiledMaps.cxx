// Tiled layers from real files through GDAL (vtkPlanetTileSource):
// - exact texels: a 32768 x 16384 map (beyond llvmpipe's 16384 texture
//   limit) whose colour encodes each texel's index, a lossless COG with
//   overviews written once per build folder. Zoomed until a texel covers
//   several pixels, with InterpolateOff, the pixels away from texel edges show
//   the texel that a CPU reference (ray-sphere intersection, longitude and
//   latitude, texel) predicts: at 99.9 % of them at least, at mid latitudes,
//   on the periodic seam and near a pole;
// - no seams: a smooth map tiled equals the same map as one mipmapped
//   texture within 2 levels, on mesh texture coordinates, across tile edges
//   and the map's seam (away from the limb and the poles, where OpenGL and
//   the tiles each choose their own level of detail);
// - a map of 0 to 360 degrees lines up with the same map from -180.
#include "PlanetTestMaps.h"
#include "PlanetTestScene.h"

#include "vtkPlanetTileSource.h"

#include <cpl_vsi.h>

#include <sys/stat.h>

using namespace planet_test;

namespace
{
std::string TemporaryFolder(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      return argv[i + 1];
    }
  }
  return ".";
}

// The index map, written once per build folder (it takes a while).
std::string IndexMap(const std::string& folder, int width, int height)
{
  const std::string path = folder + "/tiled-index-" + std::to_string(width) + "-v1.tif";
  struct stat info;
  if (stat(path.c_str(), &info) == 0)
  {
    return path;
  }
  const std::string plain = path + ".plain.tif";
  std::string error;
  planettest::MapOptions options;
  options.Overviews.clear(); // the COG writer makes them
  options.CreationOptions.push_back("PREDICTOR=2");
  const bool ok = planettest::WriteMap(plain, width, height, planettest::IndexColour, options, error) &&
    planettest::CopyMap(plain, path + ".part", "COG",
                        { "COMPRESS=DEFLATE", "PREDICTOR=YES", "LEVEL=1", "BLOCKSIZE=512",
                          "OVERVIEW_RESAMPLING=NEAREST", "NUM_THREADS=2" },
                        error);
  VSIUnlink(plain.c_str());
  Expect(ok, "writes the index map " + path + (ok ? "" : ": " + error));
  if (ok)
  {
    std::rename((path + ".part").c_str(), path.c_str());
  }
  return ok ? path : std::string();
}

// The share of the disc's pixels, away from texel edges, that show the texel
// a CPU ray-sphere reference predicts.
double ExactTexels(Scene& scene, vtkImageData* image, int width, int height, int& checked)
{
  int* size = scene.Window->GetSize();
  checked = 0;
  int right = 0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      double p[3];
      if (!SurfaceUnderPixel(scene.Renderer, x, y, p))
      {
        continue;
      }
      const double u = std::atan2(p[1], p[0]) / (2.0 * vtkMath::Pi());
      const double column = (u - std::floor(u)) * width;
      const double row = (0.5 + std::asin(std::min(1.0, std::max(-1.0, p[2]))) / vtkMath::Pi()) * height;
      const double fx = column - std::floor(column), fy = row - std::floor(row);
      if (std::min(fx, 1.0 - fx) < 0.15 || std::min(fy, 1.0 - fy) < 0.15)
      {
        continue; // on a texel edge: either texel is right
      }
      unsigned char rgb[3];
      const int southRow = std::min(height - 1, static_cast<int>(row));
      planettest::IndexColour(static_cast<int>(column) % width, height - 1 - southRow, rgb);
      const unsigned char* got = Pixel(image, x, y);
      ++checked;
      right += got[0] == rgb[0] && got[1] == rgb[1] && got[2] == rgb[2];
    }
  }
  return checked ? static_cast<double>(right) / checked : 0.0;
}

void TestExactTexels(const std::string& folder)
{
  const int width = 32768, height = 16384;
  const std::string path = IndexMap(folder, width, height);
  if (path.empty())
  {
    return;
  }
  Scene scene(300, 300, 512);
  scene.Window->SetOffScreenRendering(1);
  scene.Actor->GetProperty()->LightingOff();
  scene.Mapper->SetSphericalTextureCoordinates(true);
  vtkNew<vtkPlanetTileSource> tiles;
  tiles->SetFileName(path.c_str());
  tiles->InterpolateOff();
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  struct
  {
    const char* Where;
    double Lon, Lat, Height; // camera height above the surface, in radii
  } views[] = { { "at 20 N", 10.0, 20.0, 0.03 },
                { "on the seam (180 E)", 179.99, -5.0, 0.03 },
                { "near the north pole (80 N)", 40.0, 80.0, 0.006 } };
  for (const auto& view : views)
  {
    scene.LookFrom(view.Lon, view.Lat, 1.0 + view.Height);
    int renders = 0;
    do
    {
      scene.Mapper->WaitForTiles();
      scene.Render();
    } while (!scene.Mapper->GetTilesComplete() && ++renders < 40);
    auto image = scene.Capture();
    int checked = 0;
    const double share = ExactTexels(scene, image, width, height, checked);
    Expect(scene.Mapper->GetTilesComplete() && checked > 20000 && share >= 0.999,
           std::string("exact texels ") + view.Where + ": " + std::to_string(100.0 * share) +
             " % of " + std::to_string(checked) + " pixels (" +
             std::to_string(scene.Mapper->GetNumberOfTilesRead(vtkPlanetMapper::DAY)) +
             " tiles read)");
  }
}

// A smooth global map: a few waves in longitude and latitude (periodic in longitude).
void Smooth(int x, int y, unsigned char rgb[3], int width, int height)
{
  const double lon = 2.0 * vtkMath::Pi() * (x + 0.5) / width;
  const double lat = vtkMath::Pi() * (y + 0.5) / height;
  rgb[0] = static_cast<unsigned char>(127.5 + 100.0 * std::sin(3.0 * lon) * std::sin(lat));
  rgb[1] = static_cast<unsigned char>(127.5 + 100.0 * std::cos(2.0 * lat + lon));
  rgb[2] = static_cast<unsigned char>(127.5 + 100.0 * std::sin(5.0 * lon + 3.0 * lat) * std::sin(lat));
}

// The pixels where the level of detail is well defined: on the disc, not
// near the limb (the ray meets the surface 15 degrees above grazing or more)
// and not at the poles, where the mesh's u spins round and each
// implementation takes its own level.
std::vector<char> WellDefinedLevels(Scene& scene)
{
  int* size = scene.Window->GetSize();
  std::vector<char> mask(static_cast<std::size_t>(size[0]) * size[1], 0);
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      double p[3], o[3], d[3];
      PixelRay(scene.Renderer, x, y, o, d);
      if (SurfaceUnderPixel(scene.Renderer, x, y, p))
      {
        mask[static_cast<std::size_t>(y) * size[0] + x] =
          -vtkMath::Dot(p, d) > std::sin(vtkMath::RadiansFromDegrees(15.0)) &&
          std::abs(p[2]) < std::sin(vtkMath::RadiansFromDegrees(80.0));
      }
    }
  }
  return mask;
}

void TestNoSeams()
{
  const int width = 4096, height = 2048;
  std::string error;
  const std::string path = "/vsimem/smooth.tif";
  auto colour = [&](int x, int y, unsigned char rgb[3]) { Smooth(x, y, rgb, width, height); };
  planettest::MapOptions options;
  Expect(planettest::WriteMap(path, width, height, colour, options, error), "writes " + path + error);
  // The same map as one texture (rows from the south).
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      colour(x, height - 1 - y, static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0)));
    }
  }
  Scene scene(400, 400, 256);
  scene.Window->SetOffScreenRendering(1);
  scene.SetLayer(vtkPlanetMapper::DAY, image);
  struct
  {
    double Lon, Lat, Distance;
  } views[] = { { 178.0, 10.0, 1.6 }, { -30.0, 40.0, 4.4 }, { 60.0, -20.0, 1.15 } };
  vtkNew<vtkPlanetTileSource> tiles;
  tiles->SetFileName(path.c_str());
  for (const auto& view : views)
  {
    scene.LookFrom(view.Lon, view.Lat, view.Distance);
    scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, nullptr);
    auto plain = scene.Capture();
    scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
    int renders = 0;
    do
    {
      scene.Mapper->WaitForTiles();
      scene.Render();
    } while (!scene.Mapper->GetTilesComplete() && ++renders < 40);
    auto tiled = scene.Capture();
    vtkIdType over = 0;
    const std::vector<char> where = WellDefinedLevels(scene);
    const int worst = MaxDifference(plain, tiled, 2, &over, &where);
    Expect(over == 0, "a smooth map tiled equals it as one texture (limb and poles aside) from (" +
             std::to_string(view.Lon) + ", " + std::to_string(view.Lat) + ", " +
             std::to_string(view.Distance) + "): at most " + std::to_string(worst) +
             " levels apart, " + std::to_string(over) + " pixels over 2");
  }
  // 0 to 360 degrees: the same map turned by half a turn, georeferenced so.
  const std::string east = "/vsimem/smooth-east.tif";
  options.West = 0.0;
  Expect(planettest::WriteMap(east, width, height,
                              [&](int x, int y, unsigned char rgb[3])
                              { Smooth((x + width / 2) % width, y, rgb, width, height); },
                              options, error),
         "writes " + east + error);
  vtkNew<vtkPlanetTileSource> eastTiles;
  eastTiles->SetFileName(east.c_str());
  scene.LookFrom(100.0, 10.0, 2.0);
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, tiles);
  scene.Mapper->WaitForTiles();
  for (int i = 0; i < 40 && (i < 2 || !scene.Mapper->GetTilesComplete()); ++i)
  {
    scene.Mapper->WaitForTiles();
    scene.Render();
  }
  auto west = scene.Capture();
  scene.Mapper->SetLayerTiles(vtkPlanetMapper::DAY, eastTiles);
  for (int i = 0; i < 40 && (i < 2 || !scene.Mapper->GetTilesComplete()); ++i)
  {
    scene.Mapper->WaitForTiles();
    scene.Render();
  }
  auto turned = scene.Capture();
  vtkIdType over = 0;
  const int worst = MaxDifference(west, turned, 1, &over);
  Expect(over == 0, "a 0-360 map lines up with the -180-180 one (at most " +
           std::to_string(worst) + " levels apart)");
  VSIUnlink(path.c_str());
  VSIUnlink(east.c_str());
}
} // namespace

int TestPlanetTiledMaps(int argc, char* argv[])
{
  TestNoSeams();
  TestExactTexels(TemporaryFolder(argc, argv));
  return Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
