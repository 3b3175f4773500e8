// Zeroed memory for vtkTangentSpaceFilter's large per-point buffers (a
// private unit of the module).
//
// On a virtual machine a fresh page can cost more than the maths
// that fills it, so how the pages arrive matters:
// - Large blocks are mapped, and the kernel populates each thread's ranges in
//   one call (MADV_POPULATE_WRITE, Linux 5.14) instead of one fault per page.
//   Where the kernel offers transparent huge pages for madvise, they are
//   mapped on 2 MiB boundaries in huge pages: one fault per 2 MiB
//   (PLANETSHADING_HUGE_PAGES=0 turns that off). Huge pages and the output
//   written over the work buffer (PlanetFrameOutput.cxx) more than halve a
//   fresh process's run on 1024x512 (`TangentBenchmark --fresh`,
//   docs/benchmarks.md).
// - Mapped are blocks from 32 MiB (which glibc's malloc would map afresh
//   anyway), and in a process's first execution (StartExecution), with huge
//   pages, from 4 MiB.
// - The others come from malloc and are zeroed on all threads: malloc
//   recycles them from one execution to the next without page faults. Not
//   always: glibc maps a block afresh, in small pages, whenever it is as
//   large as the last one it unmapped, as while the last execution's output
//   is still held. So blocks from 4 MiB are populated for writing where they
//   are first taken, with huge pages asked for on them: a page-table walk
//   where malloc recycled them; where it did not, one call, in huge pages
//   where they are offered, instead of a fault per 4 KiB.
// Pages are always written (or populated for writing) before anything reads
// them: calloc's unwritten pages were faulted in as the shared zero page, then
// copied on the first write, with a TLB flush that interrupts every other core
// of the process (with two threads on a virtual machine that doubled the run
// time; huge pages without populating pay that too).
// The blocks can be handed to a vtkFloatArray with FreeZeroed as its free
// function.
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

/// Called once per filter execution, before its first block: from the
/// second execution in a process on, blocks below 32 MiB come from malloc,
/// which recycles them between executions (the first has nothing to recycle,
/// and takes huge pages).
void StartExecution();
/// For tests (TestTangentOutputInPlace): SetMappedBlocks(0) takes every
/// block from malloc, (1) maps every block in small pages, (2) in huge pages
/// (small ones where the kernel refuses), (3) maps in small pages the blocks
/// of `from` bytes and more, (-1) restores the policy above.
void SetMappedBlocks(int mode, std::size_t from = 0);
/// `bytes` of zeroed memory; throws AllocationError when there is none.
/// `written`: the caller writes every byte before it reads any (the output
/// arrays), so a block from malloc is not zeroed first (mapped ones are
/// zero anyway): the output arrays' size less to write per execution.
void* AllocateZeroed(std::size_t bytes, bool written = false);
/// Whether p's block was mapped (and can be cut with SplitZeroed) rather
/// than taken from malloc.
bool IsMappedZeroed(const void* p);
/// Whether AllocateZeroed(bytes) would map a block now (fresh pages) rather
/// than take one from malloc.
bool WouldMap(std::size_t bytes);
/// Frees what AllocateZeroed gave (null is fine): a vtkDataArray free function.
void FreeZeroed(void* p);
/// Keeps the first `bytes` of a mapped block from AllocateZeroed and gives
/// the pages after them back; p stays where it is, to be freed with
/// FreeZeroed. A block from malloc, or one the kernel will not cut, stays whole.
void ShrinkZeroed(void* p, std::size_t bytes);
/// Where `bytes` at the end of p's block would start as a block of their own
/// (see SplitZeroed), or null when p's block was not mapped or that block
/// would not lie wholly after p's first `inUse` bytes.
void* ZeroedTail(void* p, std::size_t inUse, std::size_t bytes);
/// Splits p's block in two: p keeps its first `keep` bytes, and `tail`, from
/// ZeroedTail and after those bytes, becomes a block of its own, freed with
/// FreeZeroed; the pages between the two are given back.
void SplitZeroed(void* p, std::size_t keep, void* tail);

/// A fixed-size, zero-initialised array of a trivially copyable type (not
/// initialised when `written`, see AllocateZeroed).
template <typename T>
class ZeroedArray
{
public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n, bool written = false)
    : Data(static_cast<T*>(AllocateZeroed(std::max<std::size_t>(n, 1) * sizeof(T), written)))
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
