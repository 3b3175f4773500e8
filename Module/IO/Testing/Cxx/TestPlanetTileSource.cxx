// vtkPlanetTileSource on maps written with GDAL's API into /vsimem/: the
// levels and their tiles, texel for texel with the borders (wrapped in
// longitude, repeated at the poles), the overviews' averages, maps of 0 to
// 360 degrees and in metres (Mars), grey, grey + alpha, 16-bit and palette
// maps, a VRT mosaic of two files and a JPEG 2000, one clear error per bad
// file, and the same bytes from 4 threads.
#include "PlanetTestMaps.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlanetTileSource.h"

#include <cpl_vsi.h>
#include <gdal_utils.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <thread>
#include <vector>

namespace
{
int Failures = 0;

void Expect(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures;
  }
}

// The map's texel at level 0, column x from the west, row y from the south.
void Texel(int x, int ySouth, int height, unsigned char rgb[3])
{
  planettest::IndexColour(x, height - 1 - ySouth, rgb);
}

bool Write(const std::string& path, int w, int h, const planettest::MapOptions& options = {})
{
  std::string error;
  const bool ok = planettest::WriteMap(
    path, w, h, [](int x, int y, unsigned char rgb[3]) { planettest::IndexColour(x, y, rgb); },
    options, error);
  Expect(ok, "writing " + path + ": " + error);
  return ok;
}

// Opens `path` and expects an error that names the file and contains `expected`.
void ExpectRefused(const std::string& path, const std::string& expected)
{
  vtkNew<vtkPlanetTileSource> tiles;
  tiles->GlobalWarningDisplayOff(); // the errors are read back below
  tiles->SetFileName(path.c_str());
  const bool opened = tiles->Initialize();
  const std::string& error = tiles->GetInitializeError();
  Expect(!opened && error.find(path) != std::string::npos &&
           error.find(expected) != std::string::npos,
         path + " refused with \"" + expected + "\": got \"" + error + "\"");
  Expect(tiles->GetNumberOfLevels() == 0, path + ": no levels after a failed Initialize");
}

void TestLevelsAndTexels()
{
  const std::string path = "/vsimem/index.tif";
  const int w = 1000, h = 500; // not a multiple of the tile size: partial tiles
  if (!Write(path, w, h))
  {
    return;
  }
  vtkNew<vtkPlanetTileSource> tiles;
  tiles->SetFileName(path.c_str());
  tiles->SetTileSize(128);
  Expect(tiles->Initialize(), "opens " + path + ": " + tiles->GetInitializeError());
  Expect(tiles->GetWidth() == w && tiles->GetHeight() == h && tiles->GetNumberOfComponents() == 3,
         "size and components");
  Expect(tiles->GetWestLongitude() == -180.0, "west edge -180");
  Expect(std::string(tiles->GetDriverName()) == "GTiff", "driver GTiff");
  Expect(tiles->GetNumberOfOverviews() >= 3, "overviews read from the file");
  // 1000x500 -> 500x250 -> 250x125 (fits in two tiles of 128 by one) ... 1x1.
  Expect(tiles->GetNumberOfLevels() == 11 && tiles->GetFirstSmallLevel() == 2,
         "11 levels, small from level 2: got " + std::to_string(tiles->GetNumberOfLevels()) +
           ", " + std::to_string(tiles->GetFirstSmallLevel()));
  Expect(tiles->GetLevelWidth(10) == 1 && tiles->GetLevelHeight(10) == 1, "the last level is 1x1");
  Expect(tiles->GetLevelWidth(2) == 250 && tiles->GetLevelHeight(2) == 125, "level 2 is 250x125");
  Expect(tiles->GetNumberOfTilesX(0) == 8 && tiles->GetNumberOfTilesY(0) == 4, "8x4 tiles at level 0");

  const int b = vtkPlanetTileProvider::TileBorder;
  const int side = 128 + 2 * b;
  std::vector<unsigned char> tile(tiles->GetTileBytes());
  std::string error;
  // Every texel of the corner tiles, the borders included: (0, 0) wraps west
  // and repeats the south pole's row; (7, 3) is partial, wraps east and
  // repeats the north pole's.
  for (const int tx : { 0, 3, 7 })
  {
    for (const int ty : { 0, 3 })
    {
      Expect(tiles->ReadTile(0, tx, ty, tile.data(), error), "reads a tile: " + error);
      const int columns = std::min(128, w - tx * 128) + 2 * b;
      const int rows = std::min(128, h - ty * 128) + 2 * b;
      int wrong = 0;
      for (int j = 0; j < rows; ++j)
      {
        for (int i = 0; i < columns; ++i)
        {
          const int x = ((tx * 128 - b + i) % w + w) % w;
          const int y = std::min(h - 1, std::max(0, ty * 128 - b + j));
          unsigned char rgb[3];
          Texel(x, y, h, rgb);
          const unsigned char* got = &tile[(static_cast<std::size_t>(j) * side + i) * 4];
          wrong += got[0] != rgb[0] || got[1] != rgb[1] || got[2] != rgb[2] || got[3] != 255;
        }
      }
      Expect(wrong == 0, "tile (" + std::to_string(tx) + ", " + std::to_string(ty) + "): " +
               std::to_string(wrong) + " texels differ from the map");
    }
  }
  // Level 1 from the overview: the average of each 2x2 block of level 0.
  Expect(tiles->ReadTile(1, 1, 0, tile.data(), error), "reads a level-1 tile: " + error);
  int far = 0;
  for (int j = b; j < 128 + b; ++j)
  {
    for (int i = b; i < 128 + b; ++i)
    {
      const int x1 = 128 + i - b, y1 = j - b;
      for (int c = 0; c < 3; ++c)
      {
        double sum = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          unsigned char rgb[3];
          Texel(2 * x1 + k % 2, 2 * y1 + k / 2, h, rgb);
          sum += rgb[c];
        }
        far += std::abs(tile[(static_cast<std::size_t>(j) * side + i) * 4 + c] - sum / 4.0) > 1.0;
      }
    }
  }
  Expect(far == 0, "level 1 is the 2x2 average of level 0 (" + std::to_string(far) + " values off)");
  Expect(!tiles->ReadTile(0, 8, 0, tile.data(), error) && error.find("no tile") != std::string::npos,
         "a tile outside the level is refused: " + error);

  // Four threads at once read what one reads.
  std::vector<std::vector<unsigned char>> serial, parallel(32);
  for (int t = 0; t < 32; ++t)
  {
    serial.emplace_back(tiles->GetTileBytes());
    tiles->ReadTile(t % 2, t % 8 / (1 + t % 2), t / 8 / (1 + t % 2), serial.back().data(), error);
  }
  std::atomic<int> failures(0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
  {
    threads.emplace_back(
      [&, k]
      {
        std::string why;
        for (int t = k; t < 32; t += 4)
        {
          parallel[t].resize(tiles->GetTileBytes());
          failures += !tiles->ReadTile(t % 2, t % 8 / (1 + t % 2), t / 8 / (1 + t % 2),
                                       parallel[t].data(), why);
        }
      });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  Expect(failures == 0 && parallel == serial, "4 threads read the same tiles as one");
  VSIUnlink(path.c_str());
}

void TestGeoreferencing()
{
  // 0 to 360 degrees: the west edge is 0.
  planettest::MapOptions east;
  east.West = 0.0;
  Write("/vsimem/east.tif", 512, 256, east);
  vtkNew<vtkPlanetTileSource> tiles;
  tiles->SetFileName("/vsimem/east.tif");
  Expect(tiles->Initialize() && tiles->GetWestLongitude() == 0.0, "a 0-360 map's west edge is 0");
  tiles->SetWestLongitudeOverride(-180.0);
  Expect(tiles->Initialize() && tiles->GetWestLongitude() == -180.0, "WestLongitudeOverride wins");

  // Mars in metres: Equirectangular about the equator, the planet's radius.
  planettest::MapOptions mars;
  const double radius = 3396190.0, half = vtkMath::Pi() * radius;
  mars.Wkt = "+proj=eqc +lat_ts=0 +lat_0=0 +lon_0=0 +x_0=0 +y_0=0 +R=3396190 +units=m +no_defs";
  mars.West = -half;
  mars.Width = 2 * half;
  mars.North = half / 2;
  mars.Height = half;
  Write("/vsimem/mars.tif", 512, 256, mars);
  vtkNew<vtkPlanetTileSource> marsTiles;
  marsTiles->SetFileName("/vsimem/mars.tif");
  Expect(marsTiles->Initialize() && std::abs(marsTiles->GetWestLongitude() + 180.0) < 1e-6,
         "an Equirectangular map in metres: " + marsTiles->GetInitializeError());

  // No georeferencing: 2:1 taken as global, other shapes refused.
  planettest::MapOptions plain;
  plain.Georeferenced = false;
  Write("/vsimem/plain.tif", 512, 256, plain);
  vtkNew<vtkPlanetTileSource> plainTiles;
  plainTiles->SetFileName("/vsimem/plain.tif");
  Expect(plainTiles->Initialize(), "a 2:1 map without georeferencing is global");
  Write("/vsimem/plain3.tif", 600, 200, plain);
  ExpectRefused("/vsimem/plain3.tif", "not 2:1");

  planettest::MapOptions part;
  part.West = -10.0;
  part.Width = 20.0;
  part.North = 50.0;
  part.Height = 10.0;
  Write("/vsimem/part.tif", 512, 256, part);
  ExpectRefused("/vsimem/part.tif", "covers longitudes -10 to 10 and latitudes 40 to 50");

  planettest::MapOptions mercator;
  mercator.Wkt = "EPSG:3857";
  mercator.West = -20037508.34;
  mercator.Width = 2 * 20037508.34;
  mercator.North = 20037508.34;
  mercator.Height = 2 * 20037508.34;
  Write("/vsimem/mercator.tif", 512, 512, mercator);
  ExpectRefused("/vsimem/mercator.tif", "projection Mercator");
  for (const char* path : { "/vsimem/east.tif", "/vsimem/mars.tif", "/vsimem/plain.tif",
                            "/vsimem/plain3.tif", "/vsimem/part.tif", "/vsimem/mercator.tif" })
  {
    VSIUnlink(path);
  }
}

void TestBandsAndTypes()
{
  std::string error;
  // Grey, and grey + alpha.
  for (const int bands : { 1, 2, 4 })
  {
    planettest::MapOptions options;
    options.Bands = bands;
    const std::string path = "/vsimem/bands" + std::to_string(bands) + ".tif";
    Write(path, 512, 256, options);
    vtkNew<vtkPlanetTileSource> tiles;
    tiles->SetFileName(path.c_str());
    std::vector<unsigned char> tile(tiles->GetTileBytes());
    Expect(tiles->Initialize() && tiles->GetNumberOfComponents() == bands &&
             tiles->ReadTile(0, 0, 0, tile.data(), error),
           path + " reads: " + tiles->GetInitializeError() + error);
    // Texel (5, 0) of the map (row 0 from the north, 255 from the south) is
    // in tile (0, 0) at the border + (5, 255).
    const int b = vtkPlanetTileProvider::TileBorder, side = 256 + 2 * b;
    unsigned char rgb[3];
    planettest::IndexColour(5, 0, rgb);
    const unsigned char* got = &tile[(static_cast<std::size_t>(255 + b) * side + 5 + b) * 4];
    const unsigned char want[4][4] = { { rgb[0], rgb[0], rgb[0], 255 }, { rgb[0], rgb[0], rgb[0], rgb[1] },
                                       {}, { rgb[0], rgb[1], rgb[2], 255 } };
    Expect(std::equal(got, got + 4, want[bands - 1]), path + ": grey, grey+alpha or RGBA channels");
    VSIUnlink(path.c_str());
  }
  // 16-bit values scaled to 8 bits; a palette expanded.
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  GDALDatasetH words = GDALCreate(driver, "/vsimem/words.tif", 64, 32, 1, GDT_UInt16, nullptr);
  std::vector<unsigned short> values(64 * 32, 65535);
  values[0] = 257 * 100;
  Expect(GDALDatasetRasterIO(words, GF_Write, 0, 0, 64, 32, values.data(), 64, 32, GDT_UInt16, 1,
                             nullptr, 0, 0, 0) == CE_None, "writes a 16-bit map");
  GDALClose(words);
  vtkNew<vtkPlanetTileSource> wordTiles;
  wordTiles->SetFileName("/vsimem/words.tif");
  wordTiles->SetTileSize(32);
  const int b = vtkPlanetTileProvider::TileBorder;
  std::vector<unsigned char> tile(wordTiles->GetTileBytes());
  // Texel (0, 0) from the north is row 31 from the south: tile (0, 0), border + (0, 31).
  Expect(wordTiles->Initialize() && wordTiles->ReadTile(0, 0, 0, tile.data(), error) &&
           tile[((31 + b) * (32 + 2 * b) + b) * 4] == 100 && tile[(b * (32 + 2 * b) + b) * 4] == 255,
         "16-bit values scaled by 255/65535: " + wordTiles->GetInitializeError() + error);
  GDALDatasetH indexed = GDALCreate(driver, "/vsimem/palette.tif", 64, 32, 1, GDT_Byte, nullptr);
  GDALColorTableH table = GDALCreateColorTable(GPI_RGB);
  const GDALColorEntry blue = { 10, 20, 200, 255 };
  GDALSetColorEntry(table, 7, &blue);
  GDALSetRasterColorTable(GDALGetRasterBand(indexed, 1), table);
  GDALDestroyColorTable(table);
  std::vector<unsigned char> indices(64 * 32, 7);
  Expect(GDALDatasetRasterIO(indexed, GF_Write, 0, 0, 64, 32, indices.data(), 64, 32, GDT_Byte, 1,
                             nullptr, 0, 0, 0) == CE_None, "writes a palette map");
  GDALClose(indexed);
  vtkNew<vtkPlanetTileSource> paletteTiles;
  paletteTiles->SetFileName("/vsimem/palette.tif");
  paletteTiles->SetTileSize(32);
  const unsigned char* texel = &tile[(5 * (32 + 2 * b) + 5) * 4];
  Expect(paletteTiles->Initialize() && paletteTiles->GetNumberOfComponents() == 4 &&
           paletteTiles->ReadTile(0, 0, 0, tile.data(), error) && texel[0] == 10 &&
           texel[1] == 20 && texel[2] == 200 && texel[3] == 255,
         "a palette map reads as its colours: " + paletteTiles->GetInitializeError() + error);

  GDALDatasetH five = GDALCreate(driver, "/vsimem/five.tif", 64, 32, 5, GDT_Byte, nullptr);
  GDALClose(five);
  ExpectRefused("/vsimem/five.tif", "5 bands");
  GDALDatasetH floats = GDALCreate(driver, "/vsimem/float.tif", 64, 32, 1, GDT_Float32, nullptr);
  GDALClose(floats);
  ExpectRefused("/vsimem/float.tif", "Float32");
  for (const char* path : { "/vsimem/words.tif", "/vsimem/palette.tif", "/vsimem/five.tif",
                            "/vsimem/float.tif" })
  {
    VSIUnlink(path);
  }
}

// The texels of tile (x, y) of level 0 against the index map's (height rows).
int WrongTexels(vtkPlanetTileSource* tiles, int x, int y, int width, int height)
{
  std::vector<unsigned char> tile(tiles->GetTileBytes());
  std::string error;
  if (!tiles->ReadTile(0, x, y, tile.data(), error))
  {
    return -1;
  }
  const int size = tiles->GetTileSize(), b = vtkPlanetTileProvider::TileBorder, side = size + 2 * b;
  int wrong = 0;
  for (int j = b; j < b + size; ++j)
  {
    for (int i = b; i < b + size; ++i)
    {
      unsigned char rgb[3];
      Texel((x * size + i - b) % width, std::min(height - 1, y * size + j - b), height, rgb);
      const unsigned char* got = &tile[(static_cast<std::size_t>(j) * side + i) * 4];
      wrong += got[0] != rgb[0] || got[1] != rgb[1] || got[2] != rgb[2];
    }
  }
  return wrong;
}

// A VRT mosaic of two files (the west and east halves) and a lossless JPEG
// 2000 read as the map they make.
void TestFormats()
{
  const int w = 512, h = 256;
  for (int half = 0; half < 2; ++half)
  {
    planettest::MapOptions options;
    options.West = half ? 0.0 : -180.0;
    options.Width = 180.0;
    std::string error;
    const std::string path = "/vsimem/half" + std::to_string(half) + ".tif";
    Expect(planettest::WriteMap(path, w / 2, h,
                                [half](int x, int y, unsigned char rgb[3])
                                { planettest::IndexColour(x + half * 256, y, rgb); },
                                options, error),
           "writes " + path + error);
  }
  const char* halves[] = { "/vsimem/half0.tif", "/vsimem/half1.tif" };
  GDALDatasetH vrt = GDALBuildVRT("/vsimem/mosaic.vrt", 2, nullptr, halves, nullptr, nullptr);
  Expect(vrt != nullptr, "GDAL builds the VRT mosaic");
  if (vrt)
  {
    GDALClose(vrt);
    vtkNew<vtkPlanetTileSource> tiles;
    tiles->SetFileName("/vsimem/mosaic.vrt");
    tiles->SetTileSize(128);
    const bool opened = tiles->Initialize();
    Expect(opened && std::string(tiles->GetDriverName()) == "VRT" && tiles->GetWidth() == w &&
             WrongTexels(tiles, 1, 0, w, h) == 0 && WrongTexels(tiles, 2, 1, w, h) == 0,
           "a VRT mosaic of two files reads as one map, texel for texel: " +
             tiles->GetInitializeError());
  }
  std::string error;
  if (GDALGetDriverByName("JP2OpenJPEG"))
  {
    Write("/vsimem/jp2-source.tif", w, h);
    Expect(planettest::CopyMap("/vsimem/jp2-source.tif", "/vsimem/map.jp2", "JP2OpenJPEG",
                               { "REVERSIBLE=YES", "QUALITY=100", "BLOCKXSIZE=128", "BLOCKYSIZE=128" },
                               error),
           "writes a lossless JPEG 2000: " + error);
    vtkNew<vtkPlanetTileSource> jp2;
    jp2->SetFileName("/vsimem/map.jp2");
    jp2->SetTileSize(128);
    Expect(jp2->Initialize() && WrongTexels(jp2, 3, 1, w, h) == 0,
           "a lossless JPEG 2000 reads texel for texel: " + jp2->GetInitializeError());
    VSIUnlink("/vsimem/jp2-source.tif");
    VSIUnlink("/vsimem/map.jp2");
  }
  for (const char* path : { "/vsimem/half0.tif", "/vsimem/half1.tif", "/vsimem/mosaic.vrt" })
  {
    VSIUnlink(path);
  }
}

void TestBadFiles()
{
  ExpectRefused("/vsimem/missing.tif", "cannot open");
  vtkNew<vtkPlanetTileSource> unnamed;
  unnamed->GlobalWarningDisplayOff();
  Expect(!unnamed->Initialize() && unnamed->GetInitializeError().find("no file name") != std::string::npos,
         "no file name");

  // A COG cut short: the header reads, the tiles past the cut do not.
  if (!Write("/vsimem/whole.tif", 1024, 512))
  {
    return;
  }
  std::string error;
  Expect(planettest::CopyMap("/vsimem/whole.tif", "/vsimem/cog.tif", "COG",
                             { "COMPRESS=DEFLATE", "BLOCKSIZE=256" }, error),
         "writes a COG: " + error);
  vsi_l_offset length = 0;
  GByte* bytes = VSIGetMemFileBuffer("/vsimem/cog.tif", &length, FALSE);
  std::vector<GByte> copy(bytes, bytes + length);
  VSILFILE* cut = VSIFileFromMemBuffer("/vsimem/cut.tif", copy.data(), length / 2, FALSE);
  VSIFCloseL(cut);
  vtkNew<vtkPlanetTileSource> tiles;
  tiles->GlobalWarningDisplayOff();
  tiles->SetFileName("/vsimem/cut.tif");
  tiles->SetTileSize(256);
  if (tiles->Initialize())
  {
    std::vector<unsigned char> tile(tiles->GetTileBytes());
    int failed = 0;
    std::string first;
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 4; ++x)
      {
        error.clear();
        const bool read = tiles->ReadTile(0, x, y, tile.data(), error);
        failed += !read;
        first = first.empty() ? error : first;
      }
    }
    Expect(failed > 0 && first.find("/vsimem/cut.tif") != std::string::npos &&
             first.find("GDAL") != std::string::npos,
           "a truncated COG: its lost tiles fail with GDAL's reason (" + std::to_string(failed) +
             " failed: " + first + ")");
  }
  else
  {
    Expect(tiles->GetInitializeError().find("/vsimem/cut.tif") != std::string::npos,
           "a truncated COG is refused by name");
  }
  for (const char* path : { "/vsimem/whole.tif", "/vsimem/cog.tif", "/vsimem/cut.tif" })
  {
    VSIUnlink(path);
  }
}
} // namespace

int TestPlanetTileSource(int, char*[])
{
  TestLevelsAndTexels();
  TestGeoreferencing();
  TestBandsAndTypes();
  TestFormats();
  TestBadFiles();
  std::cout << (Failures ? "FAILED" : "passed") << ": " << Failures << " failures\n";
  return Failures ? 1 : 0;
}
