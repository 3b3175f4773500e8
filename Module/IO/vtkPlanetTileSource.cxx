#include "vtkPlanetTileSource.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include <cpl_error.h>
#include <cpl_minixml.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPlanetTileSource);

namespace
{
// GDAL's messages on this thread, while one exists: GDAL reports through a
// per-thread handler stack, so each read catches its own.
class CaughtMessages
{
public:
  CaughtMessages() { CPLPushErrorHandlerEx(&CaughtMessages::Catch, this); }
  ~CaughtMessages() { CPLPopErrorHandler(); }
  CaughtMessages(const CaughtMessages&) = delete;
  CaughtMessages& operator=(const CaughtMessages&) = delete;

  /// "" or " (GDAL: first message; second ...)".
  std::string Text() const { return this->Messages.empty() ? "" : " (GDAL: " + this->Messages + ")"; }

private:
  static void CPL_STDCALL Catch(CPLErr level, CPLErrorNum, const char* message)
  {
    auto* self = static_cast<CaughtMessages*>(CPLGetErrorHandlerUserData());
    if (self && level >= CE_Warning && message && self->Messages.size() < 2000)
    {
      self->Messages += (self->Messages.empty() ? "" : "; ") + std::string(message);
    }
  }
  std::string Messages;
};

void RegisterDrivers()
{
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

std::string Degrees(double value)
{
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

// The georeferencing's scale to degrees and the longitude of its x = 0, or
// an error for a projection that is not plate carree.
bool DegreesPerUnit(GDALDatasetH dataset, double& scale, double& originLongitude,
                    double& falseEasting, double& falseNorthing, std::string& error)
{
  scale = 1.0;
  originLongitude = falseEasting = falseNorthing = 0.0;
  const char* wkt = GDALGetProjectionRef(dataset);
  if (!wkt || !*wkt)
  {
    return true; // a geotransform alone: taken as degrees
  }
  OGRSpatialReferenceH srs = OSRNewSpatialReference(wkt);
  if (!srs)
  {
    error = "its coordinate system cannot be read";
    return false;
  }
  bool ok = true;
  if (OSRIsProjected(srs))
  {
    const char* projection = OSRGetAttrValue(srs, "PROJECTION", 0);
    const std::string name = projection ? projection : "unknown";
    const double parallel = OSRGetProjParm(srs, SRS_PP_STANDARD_PARALLEL_1, 0.0, nullptr);
    const double origin = OSRGetProjParm(srs, SRS_PP_LATITUDE_OF_ORIGIN, 0.0, nullptr);
    if (name != SRS_PT_EQUIRECTANGULAR || std::abs(parallel) > 1e-9 || std::abs(origin) > 1e-9)
    {
      error = "it is in the projection " + name +
        (name == SRS_PT_EQUIRECTANGULAR ? " with standard parallel " + Degrees(parallel) : "") +
        ": only plate carree maps (geographic, or Equirectangular about the equator) are read";
      ok = false;
    }
    else
    {
      const double metresPerUnit = OSRGetLinearUnits(srs, nullptr);
      const double radius = OSRGetSemiMajor(srs, nullptr);
      scale = metresPerUnit * 180.0 / (vtkMath::Pi() * radius);
      originLongitude = OSRGetProjParm(srs, SRS_PP_CENTRAL_MERIDIAN, 0.0, nullptr);
      falseEasting = OSRGetProjParm(srs, SRS_PP_FALSE_EASTING, 0.0, nullptr);
      falseNorthing = OSRGetProjParm(srs, SRS_PP_FALSE_NORTHING, 0.0, nullptr);
    }
  }
  else if (!OSRIsGeographic(srs))
  {
    error = "its coordinate system is neither geographic nor projected";
    ok = false;
  }
  OSRDestroySpatialReference(srs);
  return ok;
}
// What GDAL opens for `path`: the path itself, or for a TMS folder (a
// tilemapresource.xml, as gdal2tiles.py --profile=geodetic writes) a
// description for GDAL's WMS driver of its z/x/y tiles. False with `error`
// for a folder that is not a geodetic tile map.
bool TileMapTarget(const char* path, std::string& target, std::string& error)
{
  target = path;
  VSIStatBufL stat;
  if (VSIStatL(path, &stat) != 0 || !VSI_ISDIR(stat.st_mode))
  {
    return true;
  }
  const std::string folder = path;
  const std::string resource = folder + "/tilemapresource.xml";
  CPLXMLNode* root = CPLParseXMLFile(resource.c_str());
  if (!root)
  {
    error = "it is a folder without a readable tilemapresource.xml (a TMS tile map)";
    return false;
  }
  const CPLXMLNode* map = CPLGetXMLNode(root, "=TileMap");
  const std::string profile = map ? CPLGetXMLValue(map, "TileSets.profile", "") : "";
  const std::string extension = map ? CPLGetXMLValue(map, "TileFormat.extension", "png") : "png";
  const int tileWidth = map ? std::atoi(CPLGetXMLValue(map, "TileFormat.width", "256")) : 0;
  const int tileHeight = map ? std::atoi(CPLGetXMLValue(map, "TileFormat.height", "256")) : 0;
  int deepest = -1;
  double coarsestUnits = 0.0;
  const CPLXMLNode* sets = map ? CPLGetXMLNode(map, "TileSets") : nullptr;
  for (const CPLXMLNode* set = sets ? sets->psChild : nullptr; set; set = set->psNext)
  {
    if (set->eType == CXT_Element && EQUAL(set->pszValue, "TileSet"))
    {
      const int order = std::atoi(CPLGetXMLValue(set, "order", "-1"));
      deepest = std::max(deepest, order);
      if (order == 0)
      {
        coarsestUnits = CPLAtof(CPLGetXMLValue(set, "units-per-pixel", "0"));
      }
    }
  }
  CPLDestroyXMLNode(root);
  if (profile != "geodetic" || deepest < 0 || coarsestUnits <= 0.0 || tileWidth <= 0 ||
      tileHeight <= 0)
  {
    error = "its tile map (" + resource + ") is not a geodetic one with levels from 0" +
      (profile.empty() ? std::string() : " (profile " + profile + ")") +
      ": only plate carree tile maps are read (gdal2tiles.py --profile=geodetic)";
    return false;
  }
  // Level 0's tiles across the globe: 2 x 1 for --tmscompatible, 1 x 1 (its
  // tile 360 degrees high, half of it empty) otherwise.
  const int across = std::max(1, static_cast<int>(std::lround(360.0 / (coarsestUnits * tileWidth))));
  const int down = std::max(1, static_cast<int>(std::lround(180.0 / (coarsestUnits * tileHeight))));
  std::ostringstream xml;
  xml << "<GDAL_WMS><Service name=\"TMS\"><ServerUrl>file://" << folder << "/${z}/${x}/${y}."
      << extension << "</ServerUrl></Service><DataWindow><UpperLeftX>-180</UpperLeftX>"
      << "<UpperLeftY>90</UpperLeftY><LowerRightX>180</LowerRightX><LowerRightY>-90</LowerRightY>"
      << "<TileLevel>" << deepest << "</TileLevel><TileCountX>" << across << "</TileCountX>"
      << "<TileCountY>" << down << "</TileCountY><YOrigin>bottom</YOrigin></DataWindow>"
      << "<Projection>EPSG:4326</Projection><BlockSizeX>" << tileWidth << "</BlockSizeX>"
      << "<BlockSizeY>" << tileHeight << "</BlockSizeY><BandsCount>4</BandsCount></GDAL_WMS>";
  target = xml.str();
  return true;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkPlanetTileSource::Internals
{
  std::mutex Lock;
  std::vector<GDALDatasetH> Idle; // open datasets no thread is reading
  std::string Target;             // what GDAL opens: the file name, or a TMS folder's WMS XML
  std::string Driver;
  int Overviews = 0;
  int Bands = 0;
  GDALDataType Type = GDT_Byte;
  std::vector<unsigned char> Palette; // RGBA per index, for a band with a colour table

  ~Internals() { this->CloseAll(); }

  void CloseAll()
  {
    for (GDALDatasetH dataset : this->Idle)
    {
      GDALClose(dataset);
    }
    this->Idle.clear();
  }

  GDALDatasetH Acquire()
  {
    {
      std::lock_guard<std::mutex> guard(this->Lock);
      if (!this->Idle.empty())
      {
        GDALDatasetH dataset = this->Idle.back();
        this->Idle.pop_back();
        return dataset;
      }
    }
    return GDALOpenEx(this->Target.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                      nullptr, nullptr, nullptr);
  }

  void Release(GDALDatasetH dataset)
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    this->Idle.push_back(dataset);
  }
};

//------------------------------------------------------------------------------
vtkPlanetTileSource::vtkPlanetTileSource()
  : WestLongitudeOverride(std::numeric_limits<double>::quiet_NaN())
  , Internal(new Internals)
{
}

vtkPlanetTileSource::~vtkPlanetTileSource()
{
  this->SetFileName(nullptr);
}

std::string vtkPlanetTileSource::GetMapName()
{
  return this->FileName ? this->FileName : "(no file name)";
}

const char* vtkPlanetTileSource::GetDriverName() const
{
  return this->Internal->Driver.c_str();
}

int vtkPlanetTileSource::GetNumberOfOverviews() const
{
  return this->Internal->Overviews;
}

//------------------------------------------------------------------------------
bool vtkPlanetTileSource::OpenMap(std::string& error)
{
  Internals& in = *this->Internal;
  in.CloseAll();
  in.Driver.clear();
  in.Overviews = 0;
  in.Palette.clear();
  const std::string name = this->GetMapName();
  if (!this->FileName || !*this->FileName)
  {
    error = "vtkPlanetTileSource: no file name";
    return false;
  }
  RegisterDrivers();
  CaughtMessages messages;
  if (!TileMapTarget(this->FileName, in.Target, error))
  {
    error = name + ": " + error;
    return false;
  }
  GDALDatasetH dataset = in.Acquire();
  if (!dataset)
  {
    error = name + ": GDAL cannot open it as a raster" + messages.Text();
    return false;
  }
  auto fail = [&](const std::string& why)
  {
    error = name + ": " + why + messages.Text();
    GDALClose(dataset);
    return false;
  };
  const int width = GDALGetRasterXSize(dataset);
  const int height = GDALGetRasterYSize(dataset);
  in.Bands = GDALGetRasterCount(dataset);
  if (in.Bands < 1 || in.Bands > 4)
  {
    return fail("it has " + std::to_string(in.Bands) +
                " bands: a map has 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA)");
  }
  GDALRasterBandH first = GDALGetRasterBand(dataset, 1);
  in.Type = GDALGetRasterDataType(first);
  for (int band = 1; band <= in.Bands; ++band)
  {
    const GDALDataType type = GDALGetRasterDataType(GDALGetRasterBand(dataset, band));
    if ((type != GDT_Byte && type != GDT_UInt16) || type != in.Type)
    {
      return fail(std::string("band ") + std::to_string(band) + " holds " +
                  GDALGetDataTypeName(type) +
                  " values: a map's bands are all 8-bit or all 16-bit unsigned integers");
    }
  }
  int components = in.Bands;
  GDALColorTableH table = in.Bands == 1 ? GDALGetRasterColorTable(first) : nullptr;
  if (table)
  {
    if (GDALGetPaletteInterpretation(table) != GPI_RGB || in.Type != GDT_Byte)
    {
      return fail("its colour table is not an 8-bit RGB palette");
    }
    in.Palette.assign(256 * 4, 0);
    for (int i = 0; i < std::min(256, GDALGetColorEntryCount(table)); ++i)
    {
      const GDALColorEntry* entry = GDALGetColorEntry(table, i);
      const short values[4] = { entry->c1, entry->c2, entry->c3, entry->c4 };
      for (int c = 0; c < 4; ++c)
      {
        in.Palette[4 * i + c] = static_cast<unsigned char>(std::min<short>(255, std::max<short>(0, values[c])));
      }
    }
    components = 4;
  }

  double transform[6];
  const bool georeferenced = GDALGetGeoTransform(dataset, transform) == CE_None;
  double west = -180.0;
  if (georeferenced)
  {
    double scale, originLongitude, falseEasting, falseNorthing;
    std::string why;
    if (!DegreesPerUnit(dataset, scale, originLongitude, falseEasting, falseNorthing, why))
    {
      return fail(why);
    }
    if (transform[2] != 0.0 || transform[4] != 0.0)
    {
      return fail("it is rotated or sheared (its geotransform has terms " +
                  Degrees(transform[2]) + " and " + Degrees(transform[4]) +
                  "): a plate carree map has rows along the parallels");
    }
    if (transform[5] >= 0.0)
    {
      return fail("its first row is its southern edge: the map must be north-up");
    }
    const double texelX = transform[1] * scale;
    const double texelY = -transform[5] * scale;
    west = originLongitude + (transform[0] - falseEasting) * scale;
    const double north = (transform[3] - falseNorthing) * scale;
    const double east = west + width * texelX;
    const double south = north - height * texelY;
    if (std::abs(width * texelX - 360.0) > texelX || std::abs(height * texelY - 180.0) > texelY ||
        std::abs(north - 90.0) > texelY)
    {
      return fail("it covers longitudes " + Degrees(west) + " to " + Degrees(east) +
                  " and latitudes " + Degrees(south) + " to " + Degrees(north) +
                  ": a global map covers 360 by 180 degrees, from the north pole");
    }
  }
  else if (std::abs(width - 2 * height) > 1 && std::isnan(this->WestLongitudeOverride))
  {
    return fail("it has no georeferencing and is " + std::to_string(width) + " x " +
                std::to_string(height) + ", not 2:1: it is not a global plate carree map "
                "(set WestLongitudeOverride if it is one)");
  }
  if (!std::isnan(this->WestLongitudeOverride))
  {
    west = this->WestLongitudeOverride;
  }
  in.Overviews = GDALGetOverviewCount(first);
  GDALDriverH driver = GDALGetDatasetDriver(dataset);
  in.Driver = driver ? GDALGetDriverShortName(driver) : "";
  in.Release(dataset);
  this->SetMap(width, height, components, west);
  return true;
}

//------------------------------------------------------------------------------
bool vtkPlanetTileSource::ReadLevelRegion(int level, int x, int y, int width, int height,
                                          unsigned char* rgba, int rowStride, std::string& error)
{
  Internals& in = *this->Internal;
  CaughtMessages messages;
  GDALDatasetH dataset = in.Acquire();
  if (!dataset)
  {
    error = this->GetMapName() + ": GDAL cannot open it again" + messages.Text();
    return false;
  }
  // The region in the full map's texels (GDAL reads the overview of that
  // level when there is one), rows counted from the north.
  const double scaleX = static_cast<double>(this->GetWidth()) / this->GetLevelWidth(level);
  const double scaleY = static_cast<double>(this->GetHeight()) / this->GetLevelHeight(level);
  const int top = this->GetLevelHeight(level) - (y + height);
  GDALRasterIOExtraArg window;
  INIT_RASTERIO_EXTRA_ARG(window);
  window.eResampleAlg = level > 0 ? GRIORA_Average : GRIORA_NearestNeighbour;
  window.bFloatingPointWindowValidity = TRUE;
  window.dfXOff = x * scaleX;
  window.dfYOff = top * scaleY;
  window.dfXSize = width * scaleX;
  window.dfYSize = height * scaleY;
  const int x0 = static_cast<int>(std::floor(window.dfXOff));
  const int y0 = static_cast<int>(std::floor(window.dfYOff));
  const int x1 = std::min(this->GetWidth(), static_cast<int>(std::ceil(window.dfXOff + window.dfXSize)));
  const int y1 = std::min(this->GetHeight(), static_cast<int>(std::ceil(window.dfYOff + window.dfYSize)));

  const std::size_t texels = static_cast<std::size_t>(width) * height;
  std::vector<unsigned char> bytes(texels * 4, 255);
  std::vector<unsigned short> words(in.Type == GDT_UInt16 ? texels : 0);
  // Channels of each band: grey to R (copied to G and B below), grey + alpha to R and A.
  const int channel[2][4] = { { 0, 3, 0, 0 }, { 0, 1, 2, 3 } };
  const int* channels = channel[in.Bands == 2 ? 0 : 1];
  bool ok = true;
  for (int band = 1; band <= in.Bands && ok; ++band)
  {
    GDALRasterBandH handle = GDALGetRasterBand(dataset, band);
    const int c = channels[band - 1];
    const bool sixteen = in.Type == GDT_UInt16;
    void* target = sixteen ? static_cast<void*>(words.data()) : static_cast<void*>(bytes.data() + c);
    ok = GDALRasterIOEx(handle, GF_Read, x0, y0, x1 - x0, y1 - y0, target, width, height,
                        sixteen ? GDT_UInt16 : GDT_Byte, sixteen ? 2 : (in.Palette.empty() ? 4 : 1),
                        sixteen ? 2LL * width : (in.Palette.empty() ? 4LL : 1LL) * width,
                        &window) == CE_None;
    if (ok && sixteen)
    {
      for (std::size_t i = 0; i < texels; ++i)
      {
        bytes[4 * i + c] = static_cast<unsigned char>((words[i] * 255u + 32767u) / 65535u);
      }
    }
  }
  in.Release(dataset);
  if (!ok)
  {
    error = this->GetMapName() + ": GDAL failed to read texels " + std::to_string(x0) + "-" +
      std::to_string(x1 - 1) + " x " + std::to_string(y0) + "-" + std::to_string(y1 - 1) +
      " of the full map" + messages.Text();
    return false;
  }
  if (!in.Palette.empty())
  {
    // The indices were read packed into the first texels' bytes: expand from the end.
    for (std::size_t i = texels; i-- > 0;)
    {
      std::copy_n(in.Palette.data() + 4 * bytes[i], 4, bytes.data() + 4 * i);
    }
  }
  else if (in.Bands <= 2)
  {
    for (std::size_t i = 0; i < texels; ++i)
    {
      bytes[4 * i + 1] = bytes[4 * i + 2] = bytes[4 * i];
    }
  }
  // GDAL's rows run from the north, the tiles' from the south.
  for (int j = 0; j < height; ++j)
  {
    std::copy_n(bytes.data() + static_cast<std::size_t>(height - 1 - j) * width * 4,
                static_cast<std::size_t>(width) * 4,
                rgba + static_cast<std::size_t>(j) * rowStride * 4);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPlanetTileSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "WestLongitudeOverride: " << this->WestLongitudeOverride << "\n";
  os << indent << "Driver: " << this->Internal->Driver << ", "
     << this->Internal->Overviews << " overviews\n";
}
