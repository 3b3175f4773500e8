#include "PlanetZeroedMemory.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace planetshading
{
void* AllocateZeroed(std::size_t bytes)
{
  char* p = static_cast<char*>(std::malloc(bytes));
  if (!p)
  {
    throw AllocationError(bytes);
  }
  // Written, not read, first; on all threads, each zeroing a range of pages.
  constexpr std::size_t kRange = std::size_t(1) << 20;
  const vtkIdType ranges = static_cast<vtkIdType>((bytes + kRange - 1) / kRange);
  vtkSMPTools::For(0, ranges,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     const std::size_t from = static_cast<std::size_t>(begin) * kRange;
                     const std::size_t to = std::min<std::size_t>(bytes, end * kRange);
                     std::memset(p + from, 0, to - from);
                   });
  return p;
}

void FreeZeroed(void* p)
{
  std::free(p);
}
} // namespace planetshading
