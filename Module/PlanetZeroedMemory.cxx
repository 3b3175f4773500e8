#include "PlanetZeroedMemory.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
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
// Threads zero or populate ranges of this many bytes.
constexpr std::size_t kRange = std::size_t(1) << 20;

/// Asks the kernel to map every page of [p, p + bytes) for writing now
/// (MADV_POPULATE_WRITE, Linux 5.14): one call per range instead of one page
/// fault per page, which on this project's virtual machines took a third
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

/// A block of `total` bytes from mmap, or null.
char* MapBlock(std::size_t total)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE) && !defined(PLANET_ADDRESS_SANITIZER)
  void* m = mmap(nullptr, total, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  return m == MAP_FAILED ? nullptr : static_cast<char*>(m);
#else
  (void)total;
  return nullptr;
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

void* AllocateZeroed(std::size_t bytes)
{
  const std::size_t total = bytes + kHeader;
  char* block = total >= kMapped ? MapBlock(total) : nullptr;
  const bool mapped = block != nullptr;
  if (!block)
  {
    block = static_cast<char*>(std::malloc(total));
  }
  if (!block)
  {
    throw AllocationError(bytes);
  }
  if (!ZeroOnAllThreads(block, total, mapped))
  {
    UnmapBlock(block, total);
    throw AllocationError(bytes);
  }
  *reinterpret_cast<std::size_t*>(block) = mapped ? total : 0;
  return block + kHeader;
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
