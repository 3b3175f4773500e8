// Zeroed memory for vtkTangentSpaceFilter's large per-point buffers (a
// private unit of the module).
//
// Below 32 MiB: malloc, then zeroed on all threads. malloc recycles such
// blocks without page faults, and a fresh page that is written before it is
// read takes one page fault. From 32 MiB, which glibc's malloc would map
// afresh anyway: mmap, with the kernel populating the pages of each thread's
// ranges in one call (MADV_POPULATE_WRITE, Linux 5.14; zeroed writes where it
// cannot), cheaper than faulting them in one by one. (calloc leaves fresh
// pages unwritten; the sums read them first, so each page was faulted in as
// the shared zero page, then copied on the first write, with a TLB flush that
// interrupts every other core of the process: with two threads on a virtual
// machine that doubled the run time. Transparent huge pages were tried too: a
// fresh process paid several times more for its first huge pages than for
// small ones.) The blocks can be handed to a vtkFloatArray with FreeZeroed as
// its free function.
#ifndef PlanetZeroedMemory_h
#define PlanetZeroedMemory_h

#include <algorithm>
#include <cstddef>
#include <new>
#include <utility>

namespace planetshading
{
/// An allocation that failed, with its size (RequestData reports it).
class AllocationError : public std::bad_alloc
{
public:
  explicit AllocationError(std::size_t bytes)
    : Bytes(bytes)
  {
  }
  const char* what() const noexcept override { return "vtkTangentSpaceFilter: out of memory"; }
  std::size_t Bytes;
};

/// `bytes` of zeroed memory; throws AllocationError when there is none.
void* AllocateZeroed(std::size_t bytes);
/// Frees what AllocateZeroed gave (null is fine): a vtkDataArray free function.
void FreeZeroed(void* p);

/// A fixed-size, zero-initialised array of a trivially copyable type.
template <typename T>
class ZeroedArray
{
public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n)
    : Data(static_cast<T*>(AllocateZeroed(std::max<std::size_t>(n, 1) * sizeof(T))))
    , Size(n)
  {
  }
  ZeroedArray(ZeroedArray&& o) noexcept { *this = std::move(o); }
  ZeroedArray& operator=(ZeroedArray&& o) noexcept
  {
    std::swap(Data, o.Data);
    std::swap(Size, o.Size);
    return *this;
  }
  ~ZeroedArray() { FreeZeroed(Data); }
  T& operator[](std::size_t i) { return Data[i]; }
  const T& operator[](std::size_t i) const { return Data[i]; }
  std::size_t size() const { return Size; }
  /// Gives up ownership (to a vtkDataArray with FreeZeroed as free function).
  T* Release()
  {
    T* d = Data;
    Data = nullptr;
    Size = 0;
    return d;
  }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
};
} // namespace planetshading

#endif
