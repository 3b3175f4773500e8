// libFuzzer target: vtkPlanetTileSource on whatever bytes, as a file GDAL
// opens from memory (/vsimem/). GDAL parses untrusted files and the source
// must survive whatever it returns: an error, or a map whose level-0 tiles
// (the first, the last and one between) and, for small maps, coarse tiles
// read or fail with a message. Seeds: scripts/sanitize-and-fuzz.sh writes
// small GeoTIFF, COG and PNG maps with GDAL's tools.
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPlanetTileSource.h"

#include <cpl_conv.h>
#include <cpl_vsi.h>

#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = []
  {
    vtkObject::GlobalWarningDisplayOff();
    CPLSetConfigOption("GDAL_CACHEMAX", "16"); // MiB: a bomb's blocks stay bounded
    CPLSetConfigOption("CPL_DEBUG", "OFF");
    return true;
  }();
  (void)quiet;
  const char* path = "/vsimem/fuzz-map";
  std::vector<uint8_t> copy(data, data + size); // GDAL reads it in place
  VSIFCloseL(VSIFileFromMemBuffer(path, copy.data(), copy.size(), FALSE));
  {
    vtkNew<vtkPlanetTileSource> tiles;
    tiles->SetFileName(path);
    tiles->SetTileSize(64);
    std::string error;
    // Refuse maps whose coarse levels would be averaged from billions of
    // texels (a file without overviews): that is slow, not wrong.
    if (tiles->Initialize(error) &&
        static_cast<double>(tiles->GetWidth()) * tiles->GetHeight() < 1e8)
    {
      std::vector<unsigned char> tile(tiles->GetTileBytes());
      const int columns = tiles->GetNumberOfTilesX(0), rows = tiles->GetNumberOfTilesY(0);
      const int picks[3][2] = { { 0, 0 }, { columns - 1, rows - 1 }, { columns / 2, rows / 3 } };
      for (const auto& pick : picks)
      {
        tiles->ReadTile(0, pick[0], pick[1], tile.data(), error);
      }
      if (static_cast<double>(tiles->GetWidth()) * tiles->GetHeight() < 1e6)
      {
        const int last = tiles->GetNumberOfLevels() - 1;
        tiles->ReadTile(last, 0, 0, tile.data(), error);
        tiles->ReadTile(tiles->GetFirstSmallLevel(), 0, 0, tile.data(), error);
      }
    }
  }
  VSIUnlink(path);
  return 0;
}
