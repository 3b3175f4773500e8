#include "PlanetZeroedMemory.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace planetshading
{
namespace
{
constexpr std::size_t kHeader = 64;
constexpr std::size_t kHugePage = std::size_t(2) << 20;

struct BlockHeader
{
  void* Base;         // what to free or unmap
  std::size_t Length; // mapping length, 0 for calloc
};
} // namespace

void* AllocateZeroed(std::size_t bytes)
{
  char* block;
  BlockHeader header;
  if (bytes + kHeader < kHugePage)
  {
    header.Base = std::calloc(1, bytes + kHeader);
    header.Length = 0;
    if (!header.Base)
    {
      throw AllocationError(bytes);
    }
    block = static_cast<char*>(header.Base);
  }
  else
  {
    header.Length = bytes + kHeader + kHugePage;
    header.Base =
      mmap(nullptr, header.Length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (header.Base == MAP_FAILED)
    {
      throw AllocationError(bytes);
    }
    const std::uintptr_t aligned =
      (reinterpret_cast<std::uintptr_t>(header.Base) + kHugePage - 1) & ~(kHugePage - 1);
    block = reinterpret_cast<char*>(aligned);
#ifdef MADV_HUGEPAGE
    madvise(block, header.Length - (block - static_cast<char*>(header.Base)), MADV_HUGEPAGE);
#endif
  }
  std::memcpy(block, &header, sizeof(header));
  return block + kHeader;
}

void FreeZeroed(void* p)
{
  if (!p)
  {
    return;
  }
  BlockHeader header;
  std::memcpy(&header, static_cast<char*>(p) - kHeader, sizeof(header));
  if (header.Length == 0)
  {
    std::free(header.Base);
  }
  else
  {
    munmap(header.Base, header.Length);
  }
}
} // namespace planetshading
