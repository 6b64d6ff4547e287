#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "fsmc/io/text_file.hpp"
#include "support/input_error.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc::io {
namespace {

using ::testing::HasSubstr;

TEST(ReadTextFile, ReturnsTheBytesAsTheyAre) {
  const test::ScratchFolder scratch("read-text");
  const std::string bytes = std::string("a\r\nb\0c\n", 7);
  std::ofstream(scratch / "f.bin", std::ios::binary) << bytes;
  EXPECT_EQ(read_text_file((scratch / "f.bin").string()), bytes);
}

TEST(ReadTextFile, AMissingFileIsAnInputErrorNamingIt) {
  EXPECT_THAT(test::input_error_of([] { (void)read_text_file("/nonexistent/f.yaml"); }),
              HasSubstr("/nonexistent/f.yaml: cannot open the file"));
}

// Issue 11, finding 4: `--scenario /dev/zero` read 4 GB, a FIFO blocked forever, a 50 MB YAML
// took 40 s and 3.3 GB before its error.
TEST(ReadTextFile, RefusesWhatIsNotARegularFileAtOnce) {
  const test::ScratchFolder scratch("read-special");
  ASSERT_EQ(::mkfifo((scratch / "fifo").c_str(), 0600), 0);
  for (const std::string& file : {std::string("/dev/zero"), (scratch / "fifo").string(), scratch.string()})
    EXPECT_THAT(test::input_error_of([&] { (void)read_text_file(file); }), HasSubstr(file + ": not a regular file")) << file;
}

TEST(ReadTextFile, RefusesAFileAboveItsLimitBeforeReadingIt) {
  const test::ScratchFolder scratch("read-large");
  {
    std::ofstream out(scratch / "big.yaml", std::ios::binary);
    out.seekp(static_cast<std::streamoff>(2 * max_yaml_file_bytes));  // sparse: no time spent writing
    out.put('\n');
  }
  EXPECT_THAT(test::input_error_of([&] { (void)read_text_file((scratch / "big.yaml").string(), max_yaml_file_bytes); }),
              HasSubstr("big.yaml: the file is 8.0 MB, above the limit of 4.0 MB for this input"));
  EXPECT_EQ(read_text_file((scratch / "big.yaml").string()).size(), 2 * max_yaml_file_bytes + 1) << "a data file may be larger";
}

}  // namespace
}  // namespace fsmc::io
