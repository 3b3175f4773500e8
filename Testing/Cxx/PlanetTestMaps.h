// Global maps written with GDAL's API for the tiled layers' tests: a tiled,
// compressed GeoTIFF written strip by strip (so a map of billions of texels
// needs little memory), with overviews, or copied into another format.
#ifndef PlanetTestMaps_h
#define PlanetTestMaps_h

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace planettest
{
/// The colour (RGB) of texel (x, y) of a map, y counted from the north.
using TexelColour = std::function<void(int x, int y, unsigned char rgb[3])>;

/// The texel-index colour: x and y modulo 4096 in 24 bits.
inline void IndexColour(int x, int y, unsigned char rgb[3])
{
  rgb[0] = static_cast<unsigned char>(x & 255);
  rgb[1] = static_cast<unsigned char>(((x >> 8) & 15) | ((y & 15) << 4));
  rgb[2] = static_cast<unsigned char>((y >> 4) & 255);
}

struct MapOptions
{
  int Bands = 3;
  double West = -180.0;       ///< georeferencing: the west edge
  double Width = 360.0;       ///< degrees covered
  double North = 90.0;
  double Height = 180.0;
  bool Georeferenced = true;
  std::string Wkt = "EPSG:4326"; ///< any user input GDAL's SetFromUserInput takes
  std::string Overviews = "AVERAGE"; ///< resampling of the overviews, or "" for none
  std::vector<std::string> CreationOptions = { "TILED=YES", "BLOCKXSIZE=256", "BLOCKYSIZE=256",
                                               "COMPRESS=DEFLATE", "ZLEVEL=1" };
};

/// Writes a GeoTIFF of `width` x `height` texels; returns false with `error`.
inline bool WriteMap(const std::string& path, int width, int height, const TexelColour& colour,
                     const MapOptions& options, std::string& error)
{
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  char** create = nullptr;
  for (const std::string& option : options.CreationOptions)
  {
    create = CSLAddString(create, option.c_str());
  }
  if (static_cast<double>(width) * height * options.Bands > 3.9e9)
  {
    create = CSLAddString(create, "BIGTIFF=YES");
  }
  GDALDatasetH dataset =
    GDALCreate(driver, path.c_str(), width, height, options.Bands, GDT_Byte, create);
  CSLDestroy(create);
  if (!dataset)
  {
    error = "cannot create " + path + ": " + CPLGetLastErrorMsg();
    return false;
  }
  if (options.Georeferenced)
  {
    double transform[6] = { options.West, options.Width / width, 0.0, options.North, 0.0,
                            -options.Height / height };
    GDALSetGeoTransform(dataset, transform);
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    char* wkt = nullptr;
    if (OSRSetFromUserInput(srs, options.Wkt.c_str()) == OGRERR_NONE && OSRExportToWkt(srs, &wkt) == OGRERR_NONE)
    {
      GDALSetProjection(dataset, wkt);
    }
    CPLFree(wkt);
    OSRDestroySpatialReference(srs);
  }
  const int strip = 256;
  std::vector<unsigned char> rows(static_cast<std::size_t>(width) * strip * options.Bands);
  bool ok = true;
  for (int y0 = 0; y0 < height && ok; y0 += strip)
  {
    const int count = std::min(strip, height - y0);
    for (int j = 0; j < count; ++j)
    {
      for (int x = 0; x < width; ++x)
      {
        unsigned char rgb[3];
        colour(x, y0 + j, rgb);
        unsigned char* texel = rows.data() + (static_cast<std::size_t>(j) * width + x) * options.Bands;
        for (int b = 0; b < options.Bands; ++b)
        {
          texel[b] = b < 3 ? rgb[b] : 255;
        }
      }
    }
    ok = GDALDatasetRasterIO(dataset, GF_Write, 0, y0, width, count, rows.data(), width, count,
                             GDT_Byte, options.Bands, nullptr, options.Bands,
                             static_cast<GSpacing>(width) * options.Bands, 1) == CE_None;
  }
  if (ok && !options.Overviews.empty())
  {
    std::vector<int> factors;
    for (int f = 2; width / f >= 64 || height / f >= 64; f *= 2)
    {
      factors.push_back(f);
    }
    ok = factors.empty() ||
      GDALBuildOverviews(dataset, options.Overviews.c_str(), static_cast<int>(factors.size()),
                         factors.data(), 0, nullptr, nullptr, nullptr) == CE_None;
  }
  if (!ok)
  {
    error = "cannot write " + path + ": " + CPLGetLastErrorMsg();
  }
  GDALClose(dataset);
  return ok;
}

/// Copies `source` into `path` with another GDAL driver ("COG", "PNG", "JPEG", ...).
inline bool CopyMap(const std::string& source, const std::string& path, const char* driverName,
                    const std::vector<std::string>& options, std::string& error)
{
  GDALAllRegister();
  GDALDatasetH input = GDALOpen(source.c_str(), GA_ReadOnly);
  GDALDriverH driver = GDALGetDriverByName(driverName);
  char** create = nullptr;
  for (const std::string& option : options)
  {
    create = CSLAddString(create, option.c_str());
  }
  GDALDatasetH output = input && driver
    ? GDALCreateCopy(driver, path.c_str(), input, FALSE, create, nullptr, nullptr)
    : nullptr;
  CSLDestroy(create);
  if (!output)
  {
    error = "cannot copy " + source + " to " + path + " (" + driverName + "): " + CPLGetLastErrorMsg();
  }
  if (output)
  {
    GDALClose(output);
  }
  if (input)
  {
    GDALClose(input);
  }
  return output != nullptr;
}
} // namespace planettest

#endif
