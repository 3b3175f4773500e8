#include "PlanetZeroedMemory.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

// AddressSanitizer watches malloc's blocks, not mmap's: under it every block
// comes from malloc.
#if defined(__SANITIZE_ADDRESS__)
#define PLANET_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PLANET_ADDRESS_SANITIZER 1
#endif
#endif

namespace planetshading
{
namespace
{
// Each block starts with a header holding its mapped length (0: from malloc),
// so FreeZeroed, which gets only the data pointer, knows how to free it.
constexpr std::size_t kHeader = 64;
// Blocks this large come from mmap with their pages populated by the kernel
// (below). glibc's malloc maps blocks this large afresh anyway: its mmap
// threshold grows to 32 MiB as large blocks are freed.
constexpr std::size_t kMapped = std::size_t(32) << 20;
// Where the kernel offers transparent huge pages for madvise, blocks from
// this size on are mapped on 2 MiB boundaries in huge pages instead: one
// fault per 2 MiB instead of per 4 KiB.
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kHugeBlock = std::size_t(4) << 20;
// Threads zero or populate ranges of this many bytes: one huge page.
constexpr std::size_t kRange = kHugePage;

/// Whether blocks come in huge pages: the kernel offers them for madvise
/// ("always" or "madvise" in /sys/kernel/mm/transparent_hugepage/enabled),
/// and PLANETSHADING_HUGE_PAGES is not 0 (TangentBenchmark --fresh runs
/// both ways, side by side).
std::atomic<int> ForcedMapping(-1); // SetMappedBlocks
std::atomic<std::size_t> ForcedFrom(0);

bool HugePages()
{
  if (ForcedMapping.load() >= 1)
  {
    return ForcedMapping.load() == 2;
  }
  static const bool huge = []
  {
    const char* env = std::getenv("PLANETSHADING_HUGE_PAGES");
    if (env && std::string(env) == "0")
    {
      return false;
    }
    std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(setting, line);
    return line.find("[always]") != std::string::npos ||
      line.find("[madvise]") != std::string::npos;
  }();
  return huge;
}

/// Filter executions so far (StartExecution).
std::atomic<int> Executions(0);

/// From which size blocks are mapped: in huge pages from 4 MiB in a
/// process's first execution, else from 32 MiB.
std::size_t MappedFrom()
{
  if (ForcedMapping.load() >= 0)
  {
    const int mode = ForcedMapping.load();
    return mode == 0 ? ~std::size_t(0) : mode == 3 ? ForcedFrom.load() : 0;
  }
  return HugePages() && Executions.load() <= 1 ? kHugeBlock : kMapped;
}

/// Asks the kernel to map every page of [p, p + bytes) for writing now
/// (MADV_POPULATE_WRITE, Linux 5.14): one call per range instead of one page
/// fault per page, which on a virtual machine can take a third
/// less time for the same pages. False where the kernel cannot.
bool PopulatePages(char* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  return madvise(p, bytes, MADV_POPULATE_WRITE) == 0;
#else
  (void)p;
  (void)bytes;
  return false;
#endif
}

/// Zeroes [p, p + bytes) on all threads, written, not read, first; pages
/// fresh from mmap are zero already and are only populated. False when the
/// kernel refused to populate a mapped range for want of memory.
bool ZeroOnAllThreads(char* p, std::size_t bytes, bool mapped)
{
  const vtkIdType ranges = static_cast<vtkIdType>((bytes + kRange - 1) / kRange);
  std::atomic<bool> outOfMemory(false);
  vtkSMPTools::For(0, ranges,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     const std::size_t from = static_cast<std::size_t>(begin) * kRange;
                     const std::size_t to = std::min<std::size_t>(bytes, end * kRange);
                     if (mapped && PopulatePages(p + from, to - from))
                     {
                       return;
                     }
                     if (mapped && errno == ENOMEM)
                     {
                       outOfMemory = true; // writing the pages would meet the same limit
                       return;
                     }
                     std::memset(p + from, 0, to - from);
                   });
  return !outOfMemory;
}

/// A block of at least `total` bytes from mmap, or null; `total` becomes its
/// length, a multiple of the page size. In huge pages where HugePages(): its
/// start and length are multiples of 2 MiB, so that every page of it can be
/// huge.
char* MapBlock(std::size_t& total)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE) && !defined(PLANET_ADDRESS_SANITIZER)
  // Whole pages: the kernel maps no less, and SplitZeroed cuts on pages.
  const bool huge = HugePages();
  const std::size_t page = huge ? kHugePage : static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t length = (total + page - 1) / page * page;
  const std::size_t slack = huge ? kHugePage : 0;
  void* m =
    mmap(nullptr, length + slack, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED)
  {
    return nullptr;
  }
  char* block = static_cast<char*>(m);
  if (huge)
  {
    const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(m);
    char* aligned = block + ((kHugePage - at % kHugePage) % kHugePage);
    if (aligned > block)
    {
      munmap(block, aligned - block);
    }
    if (aligned < block + slack)
    {
      munmap(aligned + length, block + slack - aligned);
    }
    block = aligned;
    madvise(block, length, MADV_HUGEPAGE); // a hint: small pages if refused
  }
  total = length;
  return block;
#else
  (void)total;
  return nullptr;
#endif
}

/// For a block of `total` bytes from malloc, from 4 MiB, unless malloc
/// recycled it (its first and last pages are resident): huge pages asked for
/// on its whole 2 MiB ranges where they are offered, and every page of it
/// populated for writing (PlanetZeroedMemory.h).
void PopulateFromMalloc(char* block, std::size_t total)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE) && !defined(PLANET_ADDRESS_SANITIZER)
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  auto within = [block, total](std::size_t unit, char*& from, char*& to)
  {
    const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(block);
    from = block + (unit - at % unit) % unit;
    to = block + (at + total) / unit * unit - at;
    return to > from;
  };
  char *from, *to;
  if (total < kHugeBlock || !within(page, from, to))
  {
    return;
  }
  unsigned char first = 0, last = 0;
  if (mincore(from, page, &first) == 0 && mincore(to - page, page, &last) == 0 &&
      (first & last & 1))
  {
    return; // recycled: the pages are there
  }
  char *hugeFrom, *hugeTo;
  if (HugePages() && within(kHugePage, hugeFrom, hugeTo))
  {
    madvise(hugeFrom, hugeTo - hugeFrom, MADV_HUGEPAGE); // a hint
  }
  PopulatePages(from, to - from); // else the pages fault in as they are written
#else
  (void)block;
  (void)total;
#endif
}

void UnmapBlock(char* block, std::size_t total)
{
#if defined(__linux__)
  munmap(block, total);
#else
  (void)block;
  (void)total;
#endif
}
} // namespace

void SetMappedBlocks(int mode, std::size_t from)
{
  ForcedFrom = from;
  ForcedMapping = mode;
}

void StartExecution()
{
  ++Executions;
}

void* AllocateZeroed(std::size_t bytes, bool written)
{
  std::size_t total = bytes + kHeader;
  char* block = WouldMap(bytes) ? MapBlock(total) : nullptr;
  const bool mapped = block != nullptr;
  if (!block)
  {
    block = static_cast<char*>(std::malloc(total));
  }
  if (!block)
  {
    throw AllocationError(bytes);
  }
  if (!mapped)
  {
    PopulateFromMalloc(block, total);
  }
  if (!(written && !mapped) && !ZeroOnAllThreads(block, total, mapped))
  {
    UnmapBlock(block, total);
    throw AllocationError(bytes);
  }
  *reinterpret_cast<std::size_t*>(block) = mapped ? total : 0;
  return block + kHeader;
}

void ShrinkZeroed(void* p, std::size_t bytes)
{
#if defined(__linux__)
  char* block = static_cast<char*>(p) - kHeader;
  std::size_t& mappedLength = *reinterpret_cast<std::size_t*>(block);
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t kept = (bytes + kHeader + page - 1) / page * page;
  if (mappedLength && kept < mappedLength && munmap(block + kept, mappedLength - kept) == 0)
  {
    mappedLength = kept;
  }
#else
  (void)p;
  (void)bytes;
#endif
}

bool WouldMap(std::size_t bytes)
{
  return bytes + kHeader >= MappedFrom();
}

bool IsMappedZeroed(const void* p)
{
  return *reinterpret_cast<const std::size_t*>(static_cast<const char*>(p) - kHeader) != 0;
}

void* ZeroedTail(void* p, std::size_t inUse, std::size_t bytes)
{
#if defined(__linux__)
  char* block = static_cast<char*>(p) - kHeader;
  const std::size_t mappedLength = *reinterpret_cast<std::size_t*>(block);
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t tailLength = (bytes + kHeader + page - 1) / page * page;
  if (!mappedLength || tailLength > mappedLength)
  {
    return nullptr;
  }
  // Page-aligned: so are the block and its length (MapBlock).
  char* tailBlock = block + mappedLength - tailLength;
  return tailBlock >= static_cast<char*>(p) + inUse ? tailBlock + kHeader : nullptr;
#else
  (void)p;
  (void)inUse;
  (void)bytes;
  return nullptr;
#endif
}

void SplitZeroed(void* p, std::size_t keep, void* tail)
{
  char* block = static_cast<char*>(p) - kHeader;
  char* tailBlock = static_cast<char*>(tail) - kHeader;
  std::size_t& mappedLength = *reinterpret_cast<std::size_t*>(block);
  *reinterpret_cast<std::size_t*>(tailBlock) =
    static_cast<std::size_t>(block + mappedLength - tailBlock);
  mappedLength = static_cast<std::size_t>(tailBlock - block);
  ShrinkZeroed(p, keep); // gives back the pages between
}

void FreeZeroed(void* p)
{
  if (!p)
  {
    return;
  }
  char* block = static_cast<char*>(p) - kHeader;
  const std::size_t mappedLength = *reinterpret_cast<std::size_t*>(block);
  if (mappedLength)
  {
    UnmapBlock(block, mappedLength);
  }
  else
  {
    std::free(block);
  }
}
} // namespace planetshading
