#include "vtkPlanetTileProvider.h"

#include <algorithm>
#include <cstring>
#include <vector>

constexpr int vtkPlanetTileProvider::TileBorder;

//------------------------------------------------------------------------------
vtkPlanetTileProvider::vtkPlanetTileProvider() = default;
vtkPlanetTileProvider::~vtkPlanetTileProvider() = default;

//------------------------------------------------------------------------------
bool vtkPlanetTileProvider::Initialize()
{
  std::string error;
  const bool ok = this->Initialize(error);
  if (!ok)
  {
    vtkErrorMacro(<< error);
  }
  return ok;
}

bool vtkPlanetTileProvider::Initialize(std::string& error)
{
  if (this->IsInitialized())
  {
    return true;
  }
  this->SetMap(0, 0, 0, -180.0);
  this->InitializeError.clear();
  error.clear();
  this->Initialized = this->OpenMap(error);
  if (this->Initialized && (this->Width < 1 || this->Height < 1))
  {
    error = this->GetMapName() + ": the map has no texels";
    this->Initialized = false;
  }
  if (!this->Initialized)
  {
    this->SetMap(0, 0, 0, -180.0);
    this->InitializeError = error;
  }
  this->InitializeTime = this->GetMTime();
  return this->Initialized;
}

bool vtkPlanetTileProvider::IsInitialized()
{
  return this->Initialized && this->GetMTime() <= this->InitializeTime;
}

//------------------------------------------------------------------------------
void vtkPlanetTileProvider::SetMap(int width, int height, int components, double westLongitude)
{
  this->Width = width;
  this->Height = height;
  this->NumberOfComponents = components;
  this->WestLongitude = westLongitude;
  // Halve down to one texel, as mipmaps; from the first level that fits in
  // two tiles by one, the levels are small enough to keep at all times.
  this->NumberOfLevels = 0;
  this->FirstSmallLevel = 0;
  if (width > 0 && height > 0)
  {
    this->NumberOfLevels = 1;
    while (this->GetLevelWidth(this->NumberOfLevels - 1) > 1 ||
           this->GetLevelHeight(this->NumberOfLevels - 1) > 1)
    {
      ++this->NumberOfLevels;
    }
    while (this->GetLevelWidth(this->FirstSmallLevel) > 2 * this->TileSize ||
           this->GetLevelHeight(this->FirstSmallLevel) > this->TileSize)
    {
      ++this->FirstSmallLevel;
    }
  }
}

//------------------------------------------------------------------------------
namespace
{
int Halved(int size, int level)
{
  // ceil(size / 2^level), as GDAL sizes its overviews
  const long long divisor = 1LL << std::min(level, 40);
  return static_cast<int>((size + divisor - 1) / divisor);
}
} // namespace

int vtkPlanetTileProvider::GetLevelWidth(int level) const
{
  return level >= 0 && this->Width > 0 ? Halved(this->Width, level) : 0;
}

int vtkPlanetTileProvider::GetLevelHeight(int level) const
{
  return level >= 0 && this->Height > 0 ? Halved(this->Height, level) : 0;
}

int vtkPlanetTileProvider::GetNumberOfTilesX(int level) const
{
  return (this->GetLevelWidth(level) + this->TileSize - 1) / this->TileSize;
}

int vtkPlanetTileProvider::GetNumberOfTilesY(int level) const
{
  return (this->GetLevelHeight(level) + this->TileSize - 1) / this->TileSize;
}

int vtkPlanetTileProvider::GetTileBytes() const
{
  const int side = this->TileSize + 2 * TileBorder;
  return side * side * 4;
}

//------------------------------------------------------------------------------
bool vtkPlanetTileProvider::ReadTile(int level, int x, int y, unsigned char* rgba,
                                     std::string& error)
{
  if (!this->Initialized || level < 0 || level >= this->NumberOfLevels || x < 0 ||
      x >= this->GetNumberOfTilesX(level) || y < 0 || y >= this->GetNumberOfTilesY(level))
  {
    error = this->GetMapName() + ": there is no tile (" + std::to_string(x) + ", " +
      std::to_string(y) + ") at level " + std::to_string(level);
    return false;
  }
  const int size = this->TileSize;
  const int side = size + 2 * TileBorder;
  const int width = this->GetLevelWidth(level);
  const int height = this->GetLevelHeight(level);
  // The texels the tile shows, and its border: columns wrap around, rows
  // repeat the pole's.
  const int column0 = x * size - TileBorder;
  const int columns = std::min(size, width - x * size) + 2 * TileBorder;
  const int row0 = y * size - TileBorder;
  const int rows = std::min(size, height - y * size) + 2 * TileBorder;
  const int firstRow = std::max(0, row0);
  const int lastRow = std::min(height, row0 + rows); // one past
  std::vector<unsigned char> band(static_cast<std::size_t>(columns) * (lastRow - firstRow) * 4);
  for (int done = 0; done < columns;)
  {
    const int from = ((column0 + done) % width + width) % width;
    const int run = std::min(width - from, columns - done);
    if (!this->ReadLevelRegion(level, from, firstRow, run, lastRow - firstRow,
                               band.data() + static_cast<std::size_t>(done) * 4, columns, error))
    {
      error += " (tile " + std::to_string(x) + ", " + std::to_string(y) + " of level " +
        std::to_string(level) + ")";
      return false;
    }
    done += run;
  }
  std::memset(rgba, 0, static_cast<std::size_t>(this->GetTileBytes()));
  for (int j = 0; j < rows; ++j)
  {
    const int source = std::min(std::max(row0 + j, firstRow), lastRow - 1) - firstRow;
    std::memcpy(rgba + static_cast<std::size_t>(j) * side * 4,
                band.data() + static_cast<std::size_t>(source) * columns * 4,
                static_cast<std::size_t>(columns) * 4);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPlanetTileProvider::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "Interpolate: " << (this->Interpolate ? "On" : "Off") << "\n";
  os << indent << "Map: " << this->Width << " x " << this->Height << ", "
     << this->NumberOfComponents << " components, west edge at " << this->WestLongitude
     << " degrees\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << " (from " << this->FirstSmallLevel
     << " on, two tiles by one or fewer)\n";
  if (!this->InitializeError.empty())
  {
    os << indent << "InitializeError: " << this->InitializeError << "\n";
  }
}
