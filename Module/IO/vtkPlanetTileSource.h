/**
 * @class   vtkPlanetTileSource
 * @brief   tiles of a global map of any size, read with GDAL
 *
 * vtkPlanetTileSource reads the tiles of a tiled planet layer
 * (vtkPlanetMapper::SetLayerTiles) from any raster GDAL opens: GeoTIFF and
 * Cloud Optimized GeoTIFF with internal tiles and overviews, JPEG, PNG,
 * JPEG 2000, PDS, PDS4, ISIS3 cubes, a VRT mosaic of many files, remote
 * files through GDAL's virtual file systems (`/vsicurl/https://...`: only
 * the byte ranges of the tiles read travel), and a TMS folder as
 * `gdal2tiles.py --profile=geodetic` writes it (FileName the folder: its
 * tilemapresource.xml is read, and GDAL's WMS driver reads the z/x/y tiles). A level of detail is read from
 * the file's overview of that size when it has one, else averaged from the
 * full resolution by GDAL (slow for a large map: add overviews with
 * `gdaladdo`, or write a COG with `gdal_translate -of COG`).
 *
 * The map must be global and equirectangular (plate carree): in geographic
 * coordinates, or in the Equirectangular projection with its standard
 * parallel at the equator, as planetary mosaics are, 360 degrees wide and 180
 * high. The georeferencing gives the west edge (-180 or 0 usually); a file
 * without one is taken as a map from -180 if it is twice as wide as high.
 * WestLongitude overrides both. Bands: 1 (grey), 2 (grey and alpha), 3 (RGB)
 * or 4 (RGBA), or one band with a colour table; 8-bit, or 16-bit unsigned
 * scaled to 8 bits. Anything else gets one error from Initialize naming the
 * file and what is wrong.
 *
 * Each reading thread opens the file once for itself (a GDAL dataset serves
 * one thread at a time), and GDAL's messages are caught and passed on with
 * the file and tile they concern.
 *
 * @sa vtkPlanetTileProvider vtkPlanetMapper
 */
#ifndef vtkPlanetTileSource_h
#define vtkPlanetTileSource_h

#include "PlanetShadingIOModule.h" // for export macro
#include "vtkPlanetTileProvider.h"

#include <memory> // for std::unique_ptr

class PLANETSHADINGIO_EXPORT vtkPlanetTileSource : public vtkPlanetTileProvider
{
public:
  static vtkPlanetTileSource* New();
  vtkTypeMacro(vtkPlanetTileSource, vtkPlanetTileProvider);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The raster: a file name, a GDAL path (/vsicurl/..., /vsimem/...) or a TMS folder.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The longitude of the map's west edge in degrees, when the file's
   * georeferencing is absent or wrong (default NaN: from the file). The map
   * must still be 2:1 (within a texel) when the file has no georeferencing.
   */
  vtkSetMacro(WestLongitudeOverride, double);
  vtkGetMacro(WestLongitudeOverride, double);
  ///@}

  /// The GDAL driver that opened the file ("GTiff", ...), after Initialize.
  const char* GetDriverName() const;

  /// The overviews the file has (levels read from it rather than averaged).
  int GetNumberOfOverviews() const;

  std::string GetMapName() override;

protected:
  vtkPlanetTileSource();
  ~vtkPlanetTileSource() override;

  bool OpenMap(std::string& error) override;
  bool ReadLevelRegion(int level, int x, int y, int width, int height, unsigned char* rgba,
                       int rowStride, std::string& error) override;

  char* FileName = nullptr;
  double WestLongitudeOverride;

private:
  vtkPlanetTileSource(const vtkPlanetTileSource&) = delete;
  void operator=(const vtkPlanetTileSource&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
