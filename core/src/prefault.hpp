// Internal to core: the kernel maps a long series' pages before the run writes them.
//
// A paper run writes 4-6 MB into memory it has just allocated (references, trace, disturbance),
// and the first write to each 4 kB page is a page fault, a large share of the run
// (BM_TouchFreshPages measures it). One madvise(MADV_POPULATE_WRITE) over a series maps its
// pages in one call, for less, and changes no byte of memory (pages already mapped
// are left as they are, so the neighbours of a series in the heap are untouched). It is a hint:
// where the kernel or the C library does not know it (Linux before 5.14, other systems), nothing
// happens and the pages fault in as they are written, as before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace fsmc::detail {

//! Asks for the pages of [data, data + bytes) to be mapped writable now. Below 64 kB, or where
//! the hint does not exist, it does nothing; it never fails.
inline void prefault(const void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::size_t worth_a_call = std::size_t{64} << 10;
  if (data == nullptr || bytes < worth_a_call) return;
  static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  // madvise wants a page-aligned start; the pages shared with neighbouring allocations are mapped
  // already or are mapped without being written.
  const auto begin = reinterpret_cast<std::uintptr_t>(data) / page * page;
  const auto end = reinterpret_cast<std::uintptr_t>(data) + bytes;
  (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
  (void)data;
  (void)bytes;
#endif
}

//! Room for `n` elements in `series`, its pages mapped (prefault above), before it is written.
//! A series that has the room already (a trace reused from run to run) is left alone: its pages
//! were mapped when it was first sized, and asking again would walk them for nothing.
template <class T>
void reserve_mapped(std::vector<T>& series, std::size_t n) {
  if (series.capacity() >= n) return;
  series.reserve(n);
  prefault(series.data(), series.capacity() * sizeof(T));
}

//! A series of `n` copies of `value` whose pages were mapped before it was filled.
template <class T>
[[nodiscard]] std::vector<T> mapped_series(std::size_t n, const T& value = T{}) {
  std::vector<T> series;
  reserve_mapped(series, n);
  series.resize(n, value);
  return series;
}

}  // namespace fsmc::detail
