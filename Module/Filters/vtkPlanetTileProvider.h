/**
 * @class   vtkPlanetTileProvider
 * @brief   a global map cut into tiles at levels of detail, for tiled planet layers
 *
 * vtkPlanetTileProvider is the interface through which a tiled layer of
 * vtkPlanetMapper (vtkPlanetMapper::SetLayerTiles) reads a map too large to
 * be one texture. The map is global and equirectangular: u (columns) from
 * the west edge over 360 degrees, v (rows) from the south pole (v = 0) to
 * the north pole (v = 1), as the layers' textures are. Level 0 is the map,
 * level l is ceil(W / 2^l) x ceil(H / 2^l) texels, down to 1 x 1, as a
 * texture's mipmaps. Each level is cut into tiles of TileSize x TileSize
 * texels from its south-west corner (the last column and row of tiles may be
 * partial). From GetFirstSmallLevel on, a level fits in two tiles by one:
 * renderers keep those levels at all times.
 *
 * ReadTile gives a tile with a border of TileBorder texels on each side, the
 * neighbours' texels, so that a renderer can filter across tile edges: in u
 * the map wraps around (the texel west of column 0 is the last column), in v
 * the edge rows repeat beyond the poles. Tiles are always RGBA, 8 bits per
 * channel; a map of one component is grey (R = G = B) with alpha 255, of two
 * grey and alpha, of three RGB with alpha 255.
 *
 * Subclasses open the map in OpenMap and read a rectangle of one level in
 * ReadLevelRegion; vtkPlanetTileSource (module PlanetShading::IO) reads any
 * raster GDAL reads. ReadTile may be called from several threads at once.
 *
 * @sa vtkPlanetTileSource vtkPlanetMapper
 */
#ifndef vtkPlanetTileProvider_h
#define vtkPlanetTileProvider_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class PLANETSHADINGFILTERS_EXPORT vtkPlanetTileProvider : public vtkObject
{
public:
  vtkTypeMacro(vtkPlanetTileProvider, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Texels of the neighbouring tiles around each tile: enough for bilinear
   * filtering of the tile and of its half-size copy (a renderer's trilinear
   * filtering within one tile).
   */
  static constexpr int TileBorder = 2;

  /**
   * Opens the map if it is not open or a setting changed since, and checks
   * it. Returns false, after one error naming the map and what is wrong, when
   * it cannot be used; the provider then has no levels.
   */
  bool Initialize();

  /// As Initialize, reporting nothing: what is wrong is in `error` (for callers that report it).
  bool Initialize(std::string& error);

  /// Whether the last Initialize succeeded and no setting changed since.
  bool IsInitialized();

  /// What the last failed Initialize reported (empty when it succeeded).
  const std::string& GetInitializeError() const { return this->InitializeError; }

  ///@{
  /// The map's size in texels at level 0, and its components (1 to 4).
  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  int GetNumberOfComponents() const { return this->NumberOfComponents; }
  ///@}

  /**
   * The longitude of the map's west edge in degrees (u = 0), -180 for the
   * usual maps, 0 for maps of 0 to 360 degrees. The renderer turns the map so
   * that the layers line up with textures whose west edge is -180.
   */
  double GetWestLongitude() const { return this->WestLongitude; }

  ///@{
  /// Texels per tile side at every level (default 256), 16 to 2048.
  vtkSetClampMacro(TileSize, int, 16, 2048);
  vtkGetMacro(TileSize, int);
  ///@}

  ///@{
  /**
   * Whether a renderer filters the texels (bilinear within a level,
   * trilinear across levels: default on) or shows each texel as a square of
   * its own colour at the nearest level (off), as vtkTexture::Interpolate.
   */
  vtkSetMacro(Interpolate, bool);
  vtkGetMacro(Interpolate, bool);
  vtkBooleanMacro(Interpolate, bool);
  ///@}

  ///@{
  /// The levels, after a successful Initialize (0 before).
  int GetNumberOfLevels() const { return this->NumberOfLevels; }
  int GetFirstSmallLevel() const { return this->FirstSmallLevel; }
  int GetLevelWidth(int level) const;
  int GetLevelHeight(int level) const;
  int GetNumberOfTilesX(int level) const;
  int GetNumberOfTilesY(int level) const;
  ///@}

  /// Bytes of one tile as ReadTile writes it: (TileSize + 2 TileBorder)^2 RGBA texels.
  int GetTileBytes() const;

  /**
   * Writes tile (x, y) of `level` with its border into `rgba`
   * (GetTileBytes() bytes, rows from the south, TileSize + 2 TileBorder
   * texels each). Returns false with `error` (naming the map and the tile)
   * when the map cannot be read there; `rgba` is then undefined. Safe to call
   * from several threads at once.
   */
  bool ReadTile(int level, int x, int y, unsigned char* rgba, std::string& error);

  /// A short name of the map for messages (the file name for files).
  virtual std::string GetMapName() { return this->GetClassName(); }

protected:
  vtkPlanetTileProvider();
  ~vtkPlanetTileProvider() override;

  /**
   * Opens the map and sets the size, components and west longitude through
   * SetMap. Returns false with `error` (saying what, and naming the map)
   * when it cannot be used.
   */
  virtual bool OpenMap(std::string& error) = 0;

  /**
   * Reads the `width` x `height` texels of `level` whose south-west texel is
   * (x, y), all inside the level, as RGBA bytes, rows from the south, each
   * `rowStride` texels apart. Called from several threads at once.
   */
  virtual bool ReadLevelRegion(int level, int x, int y, int width, int height, unsigned char* rgba,
                               int rowStride, std::string& error) = 0;

  void SetMap(int width, int height, int components, double westLongitude);

  int TileSize = 256;
  bool Interpolate = true;

private:
  vtkPlanetTileProvider(const vtkPlanetTileProvider&) = delete;
  void operator=(const vtkPlanetTileProvider&) = delete;

  int Width = 0;
  int Height = 0;
  int NumberOfComponents = 0;
  double WestLongitude = -180.0;
  int NumberOfLevels = 0;
  int FirstSmallLevel = 0;
  vtkMTimeType InitializeTime = 0;
  bool Initialized = false;
  std::string InitializeError;
};

#endif
