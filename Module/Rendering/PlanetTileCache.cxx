#include "PlanetTileCache.h"

#include "vtkObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlanetTileProvider.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace planetshading
{
namespace
{
constexpr int MaximumLevels = 24; // the shader's @T@Levels array

using Key = std::uint64_t;
constexpr Key Free = ~Key(0); // a slot without a tile
Key MakeKey(int level, int x, int y)
{
  return (static_cast<Key>(level) << 48) | (static_cast<Key>(y) << 24) | static_cast<Key>(x);
}
int LevelOf(Key key) { return static_cast<int>(key >> 48); }
int YOf(Key key) { return static_cast<int>((key >> 24) & 0xffffff); }
int XOf(Key key) { return static_cast<int>(key & 0xffffff); }

struct ReadTile
{
  Key Tile;
  bool Ok;
  std::string Error;
  std::vector<unsigned char> Texels; // the slot, then its half-size copy
};

// Appends the half-size copy of a `side` x `side` RGBA slot (2x2 averages,
// as GDAL's averaged overviews): the cache's second mip level, so that one
// trilinear read blends a tile's level with the next coarser one.
void AppendHalfSize(std::vector<unsigned char>& texels, int side)
{
  const int half = side / 2;
  texels.resize(static_cast<std::size_t>(side) * side * 4 + static_cast<std::size_t>(half) * half * 4);
  const unsigned char* full = texels.data();
  unsigned char* out = texels.data() + static_cast<std::size_t>(side) * side * 4;
  for (int y = 0; y < half; ++y)
  {
    const unsigned char* row0 = full + static_cast<std::size_t>(2 * y) * side * 4;
    const unsigned char* row1 = row0 + static_cast<std::size_t>(side) * 4;
    for (int x = 0; x < half; ++x)
    {
      for (int c = 0; c < 4; ++c)
      {
        const int sum = row0[8 * x + c] + row0[8 * x + 4 + c] + row1[8 * x + c] + row1[8 * x + 4 + c];
        out[(static_cast<std::size_t>(y) * half + x) * 4 + c] = static_cast<unsigned char>((sum + 2) / 4);
      }
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
struct TileCache::Internals
{
  // What to show, and the budgets.
  vtkSmartPointer<vtkPlanetTileProvider> Provider;
  bool SRGB = true;
  std::size_t GPUBudget = 0;
  std::size_t CPUBudget = 0;
  int UploadsPerRender = 8;
  int ThreadCount = 2;
  bool Open = false;       // the provider opened and the layout below is its
  bool Refused = false;    // reported that the layer cannot be drawn; until reconfigured
  vtkMTimeType OpenedAt = 0;

  // The layout: levels, page table, cache slots.
  int Levels = 0;
  int TileSize = 0;
  int SlotSide = 0;
  std::vector<std::array<float, 3>> LevelInfo; // texels x, y, first page row
  std::vector<int> FirstRow;
  int PageWidth = 0;
  int PageHeight = 0;
  int SlotsX = 0;
  int SlotsY = 0;

  // OpenGL.
  vtkOpenGLRenderWindow* Context = nullptr;
  vtkSmartPointer<vtkTextureObject> Cache;
  vtkSmartPointer<vtkTextureObject> Pages;
  GLuint Requests = 0;
  int ImageUnit = -1;
  std::vector<unsigned char> PageTable;
  bool PagesChanged = false;
  std::vector<std::uint32_t> Readback;
  std::uint32_t Stamp = 0; // what this render's fragments write

  // Residency.
  std::unordered_map<Key, int> SlotOf;
  std::vector<Key> KeyOf;           // per slot; Free when empty
  std::vector<std::uint32_t> LastUsed; // per slot: the stamp that last asked for it
  std::vector<char> Pinned;         // per slot: a small level's (kept)
  std::unordered_map<Key, double> FailedAt;
  bool Failing = false; // reported a failure, and no failed tile has read since
  std::unordered_set<Key> Retried; // failed tiles queued again
  int FailuresSinceReport = 0;
  double RetryAfter = 10.0; // seconds before a failed tile is read again
  int Wanted = 0;
  int Pending = 0;
  int FailedInView = 0; // tiles the last render asked for that failed
  long long Uploaded = 0;


  // The loader threads, and what they share with the render thread.
  mutable std::mutex Lock;
  std::condition_variable Work;
  mutable std::condition_variable Done;
  std::deque<Key> Queue;
  std::unordered_set<Key> InFlight; // queued, being read, or read and not uploaded
  std::deque<ReadTile> Ready;
  std::size_t ReadyBytes = 0;
  std::size_t PeakReadyBytes = 0;
  int Busy = 0;
  long long Read = 0;
  bool Stop = false;
  std::vector<std::thread> Workers;

  ~Internals() { this->StopWorkers(); }

  void StartWorkers()
  {
    this->Stop = false;
    for (int i = 0; i < this->ThreadCount; ++i)
    {
      this->Workers.emplace_back([this] { this->Load(); });
    }
  }

  void StopWorkers()
  {
    {
      std::lock_guard<std::mutex> guard(this->Lock);
      this->Stop = true;
    }
    this->Work.notify_all();
    for (std::thread& worker : this->Workers)
    {
      worker.join();
    }
    this->Workers.clear();
    this->Queue.clear();
    this->Ready.clear();
    this->InFlight.clear();
    this->ReadyBytes = 0;
  }

  // A loader thread: reads the queue's first tile while the tiles waiting
  // for upload stay within the CPU budget.
  void Load()
  {
    std::unique_lock<std::mutex> lock(this->Lock);
    for (;;)
    {
      this->Work.wait(lock, [this] {
        return this->Stop || (!this->Queue.empty() && this->ReadyBytes < this->CPUBudget);
      });
      if (this->Stop)
      {
        return;
      }
      const Key tile = this->Queue.front();
      this->Queue.pop_front();
      ++this->Busy;
      lock.unlock();
      ReadTile result{ tile, false, std::string(), {} };
      result.Texels.resize(this->Provider->GetTileBytes());
      result.Ok = this->Provider->ReadTile(LevelOf(tile), XOf(tile), YOf(tile),
                                           result.Texels.data(), result.Error);
      if (result.Ok)
      {
        AppendHalfSize(result.Texels, this->SlotSide);
      }
      lock.lock();
      --this->Busy;
      ++this->Read;
      this->ReadyBytes += result.Texels.size();
      this->PeakReadyBytes = std::max(this->PeakReadyBytes, this->ReadyBytes);
      this->Ready.push_back(std::move(result));
      this->Done.notify_all();
    }
  }

  // The layout of the opened map within the budgets; false with `error`.
  bool Layout(std::string& error)
  {
    vtkPlanetTileProvider* p = this->Provider;
    this->Levels = p->GetNumberOfLevels();
    this->TileSize = p->GetTileSize();
    this->SlotSide = this->TileSize + 2 * vtkPlanetTileProvider::TileBorder;
    if (this->Levels > MaximumLevels)
    {
      error = p->GetMapName() + " has " + std::to_string(this->Levels) + " levels of " +
        std::to_string(this->TileSize) + "-texel tiles, more than the " +
        std::to_string(MaximumLevels) + " the shader takes: use larger tiles";
      return false;
    }
    this->LevelInfo.clear();
    this->FirstRow.clear();
    this->PageWidth = p->GetNumberOfTilesX(0);
    this->PageHeight = 0;
    for (int level = 0; level < this->Levels; ++level)
    {
      this->FirstRow.push_back(this->PageHeight);
      this->LevelInfo.push_back({ static_cast<float>(p->GetLevelWidth(level)),
                                  static_cast<float>(p->GetLevelHeight(level)),
                                  static_cast<float>(this->PageHeight) });
      this->PageHeight += p->GetNumberOfTilesY(level);
    }
    // A slot and its half-size copy.
    const std::size_t slotBytes = static_cast<std::size_t>(this->SlotSide) * this->SlotSide * 5;
    int small = 0; // tiles of the levels kept at all times
    for (int level = p->GetFirstSmallLevel(); level < this->Levels; ++level)
    {
      small += p->GetNumberOfTilesX(level) * p->GetNumberOfTilesY(level);
    }
    // A square of slots within the budget and the largest texture; at most
    // 256 a side (the page table's 8-bit slot numbers).
    const int maxSide = this->Context ? vtkTextureObject::GetMaximumTextureSize(this->Context) : 16384;
    const int side = std::min({ 255, maxSide / this->SlotSide,
                                static_cast<int>(std::sqrt(static_cast<double>(this->GPUBudget) / slotBytes)) });
    this->SlotsX = this->SlotsY = std::max(0, side);
    if (this->SlotsX * this->SlotsY < small + 8)
    {
      error = "the tile cache of " + std::to_string(this->GPUBudget >> 20) + " MiB holds " +
        std::to_string(this->SlotsX * this->SlotsY) + " tiles, fewer than the " +
        std::to_string(small) + " of its coarse levels and 8 more";
      return false;
    }
    return true;
  }

  bool CreateTextures(std::string& error)
  {
    if (!glBindImageTexture || !glMemoryBarrier)
    {
      error = "this OpenGL has no image load/store (OpenGL 4.2, ARB_shader_image_load_store), "
              "which tiled layers need to find the tiles a view shows";
      return false;
    }
    this->Cache = vtkSmartPointer<vtkTextureObject>::New();
    this->Cache->SetContext(this->Context);
    this->Cache->SetInternalFormat(this->SRGB ? GL_SRGB8_ALPHA8 : GL_RGBA8);
    // Two mip levels: each slot, and its half-size copy (AppendHalfSize).
    this->Cache->SetMinificationFilter(vtkTextureObject::LinearMipmapLinear);
    this->Cache->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Cache->SetBaseLevel(0);
    this->Cache->SetMaxLevel(1);
    this->Cache->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Cache->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Pages = vtkSmartPointer<vtkTextureObject>::New();
    this->Pages->SetContext(this->Context);
    this->Pages->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Pages->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->PageTable.assign(static_cast<std::size_t>(this->PageWidth) * this->PageHeight * 4, 0);
    if (!this->Cache->Allocate2D(this->SlotsX * this->SlotSide, this->SlotsY * this->SlotSide, 4,
                                 VTK_UNSIGNED_CHAR, 0) ||
        !this->Cache->Allocate2D(this->SlotsX * this->SlotSide / 2, this->SlotsY * this->SlotSide / 2,
                                 4, VTK_UNSIGNED_CHAR, 1) ||
        !this->Pages->Create2DFromRaw(this->PageWidth, this->PageHeight, 4, VTK_UNSIGNED_CHAR,
                                      this->PageTable.data()))
    {
      error = "the tile cache's textures could not be made";
      return false;
    }
    this->Readback.assign(static_cast<std::size_t>(this->PageWidth) * this->PageHeight, 0);
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glGenTextures(1, &this->Requests);
    glBindTexture(GL_TEXTURE_2D, this->Requests);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, this->PageWidth, this->PageHeight, 0, GL_RED_INTEGER,
                 GL_UNSIGNED_INT, this->Readback.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
    const int slots = this->SlotsX * this->SlotsY;
    this->KeyOf.assign(slots, Free);
    this->LastUsed.assign(slots, 0);
    this->Pinned.assign(slots, 0);
    this->SlotOf.clear();
    this->Stamp = 0;
    return true;
  }

  void ReleaseTextures(vtkWindow* window)
  {
    if (this->Cache)
    {
      this->Cache->ReleaseGraphicsResources(window);
      this->Pages->ReleaseGraphicsResources(window);
    }
    if (this->Requests && this->Context)
    {
      glDeleteTextures(1, &this->Requests);
    }
    this->Requests = 0;
    this->Cache = nullptr;
    this->Pages = nullptr;
    this->Context = nullptr;
    this->SlotOf.clear();
  }

  // The slot for a new tile: a free one, else the one asked for longest ago
  // and not by the last two renders, never a small level's. -1: all in use.
  int TakeSlot()
  {
    int best = -1;
    for (int slot = 0; slot < static_cast<int>(this->KeyOf.size()); ++slot)
    {
      if (this->KeyOf[slot] == Free)
      {
        return slot;
      }
      if (!this->Pinned[slot] && this->LastUsed[slot] + 1 < this->Stamp &&
          (best < 0 || this->LastUsed[slot] < this->LastUsed[best]))
      {
        best = slot;
      }
    }
    if (best >= 0)
    {
      this->SetPage(this->KeyOf[best], -1);
      this->SlotOf.erase(this->KeyOf[best]);
      this->KeyOf[best] = Free;
    }
    return best;
  }

  void SetPage(Key tile, int slot)
  {
    const std::size_t at = (static_cast<std::size_t>(this->FirstRow[LevelOf(tile)] + YOf(tile)) *
                              this->PageWidth + XOf(tile)) * 4;
    this->PageTable[at + 0] = static_cast<unsigned char>(slot < 0 ? 0 : slot % this->SlotsX);
    this->PageTable[at + 1] = static_cast<unsigned char>(slot < 0 ? 0 : slot / this->SlotsX);
    this->PageTable[at + 3] = slot < 0 ? 0 : 255;
    this->PagesChanged = true;
  }

  void Upload(Key tile, const unsigned char* texels, bool pinned)
  {
    const int slot = this->TakeSlot();
    if (slot < 0)
    {
      return; // every slot shows something the view asks for: the ancestor stays
    }
    this->Cache->Bind();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const int side = this->SlotSide, half = side / 2;
    const int x = slot % this->SlotsX, y = slot / this->SlotsX;
    glTexSubImage2D(GL_TEXTURE_2D, 0, x * side, y * side, side, side, GL_RGBA, GL_UNSIGNED_BYTE,
                    texels);
    glTexSubImage2D(GL_TEXTURE_2D, 1, x * half, y * half, half, half, GL_RGBA, GL_UNSIGNED_BYTE,
                    texels + static_cast<std::size_t>(side) * side * 4);
    this->KeyOf[slot] = tile;
    this->SlotOf[tile] = slot;
    this->LastUsed[slot] = this->Stamp;
    this->Pinned[slot] = pinned;
    this->SetPage(tile, slot);
    ++this->Uploaded;
  }

  // One warning when reads start failing (a server gone, a corrupt file):
  // the first failure's reason; the next ones are counted until a read
  // succeeds, which says so with their number.
  void ReportFailure(vtkObject* reporter, const std::string& error)
  {
    ++this->FailuresSinceReport;
    if (!this->Failing)
    {
      vtkWarningWithObjectMacro(reporter, << error << ": its parent level is shown there, and "
                                          << "it is read again in " << this->RetryAfter
                                          << " s (further failures are counted until a read "
                                             "succeeds).");
      this->Failing = true;
      this->FailuresSinceReport = 0;
    }
  }

  // A tile that had failed read: the map reads again (tiles GDAL had cached
  // may read while the others fail, and say nothing).
  void ReportRecovery(vtkObject* reporter, Key tile)
  {
    if (this->Retried.erase(tile) && this->Failing)
    {
      vtkWarningWithObjectMacro(reporter, << this->Provider->GetMapName()
                                          << " reads again, after " << this->FailuresSinceReport
                                          << " more failed tiles.");
      this->Failing = false;
      this->FailuresSinceReport = 0;
    }
  }

  // The small levels, read now and kept: every fragment can fall back to them.
  bool LoadSmallLevels(std::string& error)
  {
    std::vector<unsigned char> texels;
    for (int level = this->Provider->GetFirstSmallLevel(); level < this->Levels; ++level)
    {
      for (int y = 0; y < this->Provider->GetNumberOfTilesY(level); ++y)
      {
        for (int x = 0; x < this->Provider->GetNumberOfTilesX(level); ++x)
        {
          std::string why;
          texels.resize(this->Provider->GetTileBytes());
          const bool read = this->Provider->ReadTile(level, x, y, texels.data(), why);
          AppendHalfSize(texels, this->SlotSide);
          if (!read)
          {
            error = "its coarse levels cannot be read: " + why;
            return false;
          }
          this->Upload(MakeKey(level, x, y), texels.data(), true);
          std::lock_guard<std::mutex> guard(this->Lock);
          ++this->Read;
        }
      }
    }
    return true;
  }

  // The tiles the last render's fragments stamped.
  std::vector<Key> ReadRequests()
  {
    std::vector<Key> wanted;
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glBindTexture(GL_TEXTURE_2D, this->Requests);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, this->Readback.data());
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
    for (int level = 0; level < this->Levels; ++level)
    {
      const int columns = this->Provider->GetNumberOfTilesX(level);
      const int rows = this->Provider->GetNumberOfTilesY(level);
      for (int y = 0; y < rows; ++y)
      {
        const std::uint32_t* row =
          this->Readback.data() + static_cast<std::size_t>(this->FirstRow[level] + y) * this->PageWidth;
        for (int x = 0; x < columns; ++x)
        {
          if (row[x] == this->Stamp)
          {
            wanted.push_back(MakeKey(level, x, y));
          }
        }
      }
    }
    return wanted;
  }

  // The tile of the next coarser level under the centre of `tile`, or Free
  // at the coarsest level.
  Key Parent(Key tile) const
  {
    const int level = LevelOf(tile);
    if (level + 1 >= this->Levels)
    {
      return Free;
    }
    const double ratioX = static_cast<double>(this->LevelInfo[level + 1][0]) / this->LevelInfo[level][0];
    const double ratioY = static_cast<double>(this->LevelInfo[level + 1][1]) / this->LevelInfo[level][1];
    const int x = static_cast<int>((XOf(tile) + 0.5) * this->TileSize * ratioX) / this->TileSize;
    const int y = static_cast<int>((YOf(tile) + 0.5) * this->TileSize * ratioY) / this->TileSize;
    return MakeKey(level + 1, x, y);
  }

  // Marks the wanted resident tiles as used, and queues the others, coarse
  // levels first (they show sooner and stand in for their descendants).
  void AskFor(const std::vector<Key>& wanted, double now)
  {
    std::vector<Key> missing;
    this->FailedInView = 0;
    for (Key tile : wanted)
    {
      auto resident = this->SlotOf.find(tile);
      if (resident != this->SlotOf.end())
      {
        this->LastUsed[resident->second] = this->Stamp;
        continue;
      }
      auto failed = this->FailedAt.find(tile);
      if (failed != this->FailedAt.end())
      {
        ++this->FailedInView;
        if (now - failed->second < this->RetryAfter)
        {
          // Its parent stands in for it: ask for that (the fragments ask for
          // the level they show, not its ancestors).
          const Key parent = this->Parent(tile);
          if (parent != Free && !this->SlotOf.count(parent))
          {
            missing.push_back(parent);
          }
          continue;
        }
        this->FailedAt.erase(failed);
        this->Retried.insert(tile);
      }
      missing.push_back(tile);
    }
    std::sort(missing.begin(), missing.end(),
              [](Key a, Key b) { return LevelOf(a) != LevelOf(b) ? LevelOf(a) > LevelOf(b) : a < b; });
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
    this->Wanted = static_cast<int>(wanted.size());
    this->Pending = static_cast<int>(missing.size());
    std::lock_guard<std::mutex> guard(this->Lock);
    // What the view no longer asks for leaves the queue.
    for (Key tile : this->Queue)
    {
      this->InFlight.erase(tile);
    }
    this->Queue.clear();
    for (Key tile : missing)
    {
      if (this->InFlight.insert(tile).second)
      {
        this->Queue.push_back(tile);
      }
    }
    this->Work.notify_all();
  }

  void UploadReady(vtkObject* reporter, double now)
  {
    std::vector<ReadTile> batch;
    {
      std::lock_guard<std::mutex> guard(this->Lock);
      while (!this->Ready.empty() && static_cast<int>(batch.size()) < this->UploadsPerRender)
      {
        batch.push_back(std::move(this->Ready.front()));
        this->Ready.pop_front();
        this->ReadyBytes -= batch.back().Texels.size();
        this->InFlight.erase(batch.back().Tile);
      }
    }
    this->Work.notify_all(); // room in the CPU budget again
    for (ReadTile& tile : batch)
    {
      if (!tile.Ok)
      {
        this->FailedAt[tile.Tile] = now;
        this->ReportFailure(reporter, tile.Error);
        continue;
      }
      this->ReportRecovery(reporter, tile.Tile);
      if (!this->SlotOf.count(tile.Tile))
      {
        this->Upload(tile.Tile, tile.Texels.data(), false);
      }
    }
  }
};

//------------------------------------------------------------------------------
TileCache::TileCache()
  : Internal(new Internals)
{
}

TileCache::~TileCache() = default;

void TileCache::Configure(vtkPlanetTileProvider* provider, bool srgb, std::size_t gpuBytes,
                          std::size_t cpuBytes, int uploadsPerRender, int threads,
                          double retryAfter)
{
  Internals& in = *this->Internal;
  in.RetryAfter = retryAfter; // takes effect at once, without starting over
  if (in.Provider == provider && in.SRGB == srgb && in.GPUBudget == gpuBytes &&
      in.CPUBudget == cpuBytes && in.UploadsPerRender == uploadsPerRender &&
      in.ThreadCount == threads)
  {
    return;
  }
  in.StopWorkers();
  in.ReleaseTextures(in.Context);
  in.Provider = provider;
  in.SRGB = srgb;
  in.GPUBudget = gpuBytes;
  in.CPUBudget = cpuBytes;
  in.UploadsPerRender = std::max(1, uploadsPerRender);
  in.ThreadCount = std::max(1, threads);
  in.Open = false;
  in.Refused = false;
}

bool TileCache::BeginRender(vtkOpenGLRenderWindow* window, vtkObject* reporter)
{
  Internals& in = *this->Internal;
  if (!in.Provider)
  {
    return false;
  }
  // A map opened again (a new file, tile size, ...) starts over.
  if (in.Open && (!in.Provider->IsInitialized() || in.Provider->GetMTime() != in.OpenedAt))
  {
    in.StopWorkers();
    in.ReleaseTextures(in.Context);
    in.Open = false;
    in.Refused = false;
  }
  if (in.Refused)
  {
    return false;
  }
  if (window != in.Context && in.Context)
  {
    in.ReleaseTextures(in.Context);
  }
  std::string error;
  if (!in.Open || !in.Cache)
  {
    in.Context = window;
    if (!in.Provider->Initialize(error))
    {
      error = "it does not open: " + error;
    }
    else if (in.Layout(error) && in.CreateTextures(error) && in.LoadSmallLevels(error))
    {
      if (!in.Open)
      {
        in.FailedAt.clear();
        in.Failing = false;
        in.FailuresSinceReport = 0;
        in.Retried.clear();
        in.StartWorkers();
      }
      in.Open = true;
      in.OpenedAt = in.Provider->GetMTime();
    }
    if (!error.empty())
    {
      vtkErrorWithObjectMacro(reporter, "The tiled layer of " << in.Provider->GetMapName()
                                                              << " is not drawn: " << error << ".");
      in.ReleaseTextures(window);
      in.Refused = true;
      return false;
    }
  }
  in.UploadReady(reporter, vtkTimerLog::GetUniversalTime());
  if (in.PagesChanged)
  {
    in.Pages->Bind();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, in.PageWidth, in.PageHeight, GL_RGBA,
                    GL_UNSIGNED_BYTE, in.PageTable.data());
    in.PagesChanged = false;
  }
  ++in.Stamp;
  return true;
}

void TileCache::EndRender()
{
  Internals& in = *this->Internal;
  if (in.Cache)
  {
    in.AskFor(in.ReadRequests(), vtkTimerLog::GetUniversalTime());
  }
}

void TileCache::Activate(int imageUnit)
{
  Internals& in = *this->Internal;
  if (!in.Cache)
  {
    return;
  }
  in.Cache->Activate();
  in.Pages->Activate();
  in.ImageUnit = imageUnit;
  glBindImageTexture(imageUnit, in.Requests, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
}

void TileCache::Deactivate()
{
  Internals& in = *this->Internal;
  if (!in.Cache)
  {
    return;
  }
  in.Cache->Deactivate();
  in.Pages->Deactivate();
  glBindImageTexture(in.ImageUnit, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
}

void TileCache::SetUniforms(vtkShaderProgram* program, const std::string& prefix) const
{
  const Internals& in = *this->Internal;
  if (!in.Cache || !program->IsUniformUsed((prefix + "Cache").c_str()))
  {
    return;
  }
  program->SetUniformi((prefix + "Cache").c_str(), in.Cache->GetTextureUnit());
  program->SetUniformi((prefix + "Pages").c_str(), in.Pages->GetTextureUnit());
  program->SetUniformi((prefix + "Requests").c_str(), in.ImageUnit);
  std::array<float, 3> levels[MaximumLevels] = {};
  std::copy(in.LevelInfo.begin(), in.LevelInfo.end(), levels);
  program->SetUniform3fv((prefix + "Levels").c_str(), MaximumLevels,
                         reinterpret_cast<const float(*)[3]>(levels));
  program->SetUniformi((prefix + "LevelCount").c_str(), in.Levels);
  program->SetUniformi((prefix + "Stamp").c_str(), static_cast<int>(in.Stamp));
  program->SetUniformf((prefix + "TileSize").c_str(), static_cast<float>(in.TileSize));
  const float texels[2] = { static_cast<float>(in.SlotsX * in.SlotSide),
                            static_cast<float>(in.SlotsY * in.SlotSide) };
  program->SetUniform2f((prefix + "CacheTexels").c_str(), texels);
  // The layers' u = 0 is 180 W; the map's u = 0 its west edge.
  program->SetUniformf((prefix + "UOffset").c_str(),
                       static_cast<float>((-180.0 - in.Provider->GetWestLongitude()) / 360.0));
  program->SetUniformi((prefix + "Nearest").c_str(), in.Provider->GetInterpolate() ? 0 : 1);
}

TileStatistics TileCache::GetStatistics() const
{
  const Internals& in = *this->Internal;
  TileStatistics s;
  s.Resident = static_cast<int>(in.SlotOf.size());
  s.Wanted = in.Wanted;
  s.Pending = in.Pending;
  s.Failed = in.FailedInView;
  s.Slots = in.SlotsX * in.SlotsY;
  s.Uploaded = in.Uploaded;
  if (in.Cache)
  {
    s.GPUBytes = static_cast<std::size_t>(s.Slots) * in.SlotSide * in.SlotSide * 5 +
      static_cast<std::size_t>(in.PageWidth) * in.PageHeight * 8;
  }
  std::lock_guard<std::mutex> guard(in.Lock);
  s.Read = in.Read;
  s.CPUBytes = in.ReadyBytes;
  s.PeakCPUBytes = in.PeakReadyBytes;
  return s;
}

void TileCache::WaitForLoads() const
{
  const Internals& in = *this->Internal;
  std::unique_lock<std::mutex> lock(in.Lock);
  in.Done.wait(lock, [&in] {
    return in.Busy == 0 && (in.Queue.empty() || in.ReadyBytes >= in.CPUBudget);
  });
}

void TileCache::ReleaseGraphicsResources(vtkWindow* window)
{
  // The GPU's copies are gone: the small levels are read again at the next render.
  this->Internal->ReleaseTextures(window);
}
} // namespace planetshading
