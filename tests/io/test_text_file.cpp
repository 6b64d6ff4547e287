#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fsmc::io
