// core's page prefault (core/src/prefault.hpp): a hint that maps a series' pages before the run
// writes them. What must hold: it changes no byte of memory (its range is widened to whole pages,
// so it also covers its neighbours' bytes), the series it builds hold what was asked, and on a
// kernel that knows MADV_POPULATE_WRITE the pages are resident afterwards (mincore).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

#include "prefault.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace {

using fsmc::detail::mapped_series;
using fsmc::detail::prefault;
using fsmc::detail::reserve_mapped;

TEST(Prefault, ChangesNoByteOfTheRangeOrOfItsNeighbours) {
  // One block: the middle is "the series", the bytes either side stand for its neighbours on the
  // same pages. Odd offsets, so that the widened range starts and ends inside written data.
  std::vector<unsigned char> block(1 << 20);
  std::iota(block.begin(), block.end(), static_cast<unsigned char>(7));
  const std::vector<unsigned char> before = block;
  prefault(block.data() + 4097 + 13, (512 << 10) + 5);
  prefault(block.data(), block.size());
  prefault(nullptr, 1 << 20);         // nothing to map
  prefault(block.data() + 100, 100);  // too small to be worth a call
  EXPECT_EQ(block, before);
}

TEST(Prefault, MappedSeriesHoldWhatWasAsked) {
  const std::vector<double> zeros = mapped_series<double>(100000);
  ASSERT_EQ(zeros.size(), 100000u);
  for (const double x : zeros) ASSERT_EQ(x, 0.0);
  const std::vector<int> sevens = mapped_series<int>(70000, 7);
  ASSERT_EQ(sevens.size(), 70000u);
  for (const int x : sevens) ASSERT_EQ(x, 7);
  EXPECT_TRUE(mapped_series<double>(0).empty());

  std::vector<double> grown{1.0, 2.0, 3.0};
  reserve_mapped(grown, 50000);
  EXPECT_GE(grown.capacity(), 50000u);
  EXPECT_EQ(grown, (std::vector<double>{1.0, 2.0, 3.0}));  // reserving keeps the contents
}

#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
TEST(Prefault, FreshPagesAreResidentAfterwards) {
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t pages = 64;
  void* region = mmap(nullptr, pages * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(region, MAP_FAILED);
  std::vector<unsigned char> resident(pages);
  const auto count_resident = [&] {
    EXPECT_EQ(mincore(region, pages * page, resident.data()), 0);
    std::size_t n = 0;
    for (const unsigned char r : resident) n += r & 1u;
    return n;
  };
  ASSERT_EQ(count_resident(), 0u) << "a fresh anonymous mapping has no page yet";
  // A neighbour's bytes on the first page, written before: they must survive the prefault, and
  // the pages never written must read as zero, as unwritten anonymous memory does.
  auto* bytes = static_cast<unsigned char*>(region);
  std::memset(bytes, 0xA5, page / 2);
  prefault(bytes + page / 2, pages * page - page / 2);
  const std::size_t after = count_resident();
  for (std::size_t i = 0; i < page / 2; ++i) ASSERT_EQ(bytes[i], 0xA5) << "byte " << i;
  for (std::size_t i = page / 2; i < pages * page; ++i) ASSERT_EQ(bytes[i], 0) << "byte " << i;
  // A kernel older than 5.14 refuses the hint (EINVAL): then nothing may have changed.
  const bool known = madvise(region, page, MADV_POPULATE_WRITE) == 0;
  munmap(region, pages * page);
  if (!known) GTEST_SKIP() << "this kernel does not know MADV_POPULATE_WRITE";
  EXPECT_EQ(after, pages);
}
#endif

}  // namespace
