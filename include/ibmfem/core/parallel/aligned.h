#pragma once
// Storage on whole cache lines: a std::vector whose data start on a 64-byte boundary, so that rows laid
// out in multiples of 8 doubles each start a line and the row kernels' vector loads never straddle two
// (the grid fields, fluid/grid.h). Padding the fast Poisson solver's lines the same way was measured
// and gained nothing on bench_fluid (6.33-6.46 against 6.35-6.42 ns/cell-step at 1 thread), so it is not done.

#include <cstddef>
#include <new>
#include <vector>

namespace ibmfem {

constexpr std::size_t kCacheLine = 64;  ///< bytes

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kCacheLine))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(kCacheLine)); }
  bool operator==(const CacheLineAllocator&) const { return true; }
  bool operator!=(const CacheLineAllocator&) const { return false; }
};

using AlignedVector = std::vector<double, CacheLineAllocator<double>>;

/// n rounded up to a whole number of cache lines of doubles.
inline int wholeLines(int n) { return (n + 7) / 8 * 8; }

}  // namespace ibmfem
