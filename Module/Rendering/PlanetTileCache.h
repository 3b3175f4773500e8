// The GPU side of one tiled layer (vtkPlanetMapper::SetLayerTiles), a
// private unit of the module: virtual texturing with a page table, a cache
// texture of fixed size and a request image (shaders/planet_tiles.glsl).
//
// Each render of the mapper begins with BeginRender, on the render thread:
// it uploads at most UploadsPerRender of the tiles the loader threads have
// read (evicting the least recently asked for) and updates the page table.
// EndRender, after the draws, reads back which tiles the render's fragments
// asked for and queues the missing ones for the loader threads, so that
// after a render the statistics say whether it showed all it asked for. A
// render never waits for a read, except for the small levels (two tiles by
// one and coarser), read once when the map is opened, which every fragment
// can fall back to.
#ifndef PlanetTileCache_h
#define PlanetTileCache_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

class vtkObject;
class vtkOpenGLRenderWindow;
class vtkPlanetTileProvider;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace planetshading
{
/// Counts of a tiled layer, for the viewer's legend and the tests.
struct TileStatistics
{
  int Resident = 0;         ///< tiles in the GPU cache
  int Wanted = 0;           ///< asked for by the last render
  int Pending = 0;          ///< asked for by the last render, not resident yet
  int Failed = 0;           ///< asked for by the last render, could not be read (an ancestor is shown)
  int Slots = 0;            ///< tiles the GPU cache holds
  long long Read = 0;       ///< tiles read since the map was opened
  long long Uploaded = 0;   ///< tiles uploaded since the map was opened
  std::size_t GPUBytes = 0; ///< the cache, page table and request image
  std::size_t CPUBytes = 0; ///< tiles read and waiting for upload, now
  std::size_t PeakCPUBytes = 0;
};

class TileCache
{
public:
  TileCache();
  ~TileCache();
  TileCache(const TileCache&) = delete;
  TileCache& operator=(const TileCache&) = delete;

  /**
   * The map and how it is sampled: sRGB for a colour layer. Budgets in
   * bytes: the GPU cache, the tiles read and waiting; tiles uploaded per
   * render; loader threads; seconds before a failed tile is read again. A
   * change of map or budget starts over.
   */
  void Configure(vtkPlanetTileProvider* provider, bool srgb, std::size_t gpuBytes,
                 std::size_t cpuBytes, int uploadsPerRender, int threads, double retryAfter);

  /**
   * Opens the map when needed and prepares this render (see above). False,
   * after one error through `reporter`, when the layer cannot be drawn (the
   * map does not open, the cache cannot hold its small levels, or OpenGL
   * lacks image load/store).
   */
  bool BeginRender(vtkOpenGLRenderWindow* window, vtkObject* reporter);

  /// After the render's draws (only after a BeginRender that returned true).
  void EndRender();

  ///@{
  /// Binds the textures and the request image around a draw (`imageUnit` per layer).
  void Activate(int imageUnit);
  void Deactivate();
  ///@}

  /// The uniforms of the program's tiled layer whose names start with `prefix`.
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix) const;

  TileStatistics GetStatistics() const;

  /// Blocks until the loader threads are idle (tests and batch renders).
  void WaitForLoads() const;

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};
} // namespace planetshading

#endif
