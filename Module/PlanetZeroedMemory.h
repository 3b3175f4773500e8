// Zeroed memory for vtkTangentSpaceFilter's large per-point buffers (a
// private unit of the module).
//
// Large blocks come straight from mmap, zeroed by the kernel and 2 MiB-aligned
// with transparent huge pages requested: on a virtual machine first-touch page
// faults otherwise cost more than the tangent maths. Small ones use calloc
// (recycled by malloc). A 64-byte header records how the block was made, so
// the memory can be handed to a vtkFloatArray with a free function that only
// gets the pointer.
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
