#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fsmc/io/text_file.hpp"

namespace fsmc::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("fsmc-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(StagedOutput, WritesEveryFileIntoANewFolder) {
  const fs::path dir = fresh_folder("staged") / "nested";
  StagedOutput out(dir);
  out.add("a.txt", "alpha\n");
  out.add("b.csv", "x,y\n1,2\n");
  out.commit();
  EXPECT_EQ(read_text_file((dir / "a.txt").string()), "alpha\n");
  EXPECT_EQ(read_text_file((dir / "b.csv").string()), "x,y\n1,2\n");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u) << "temporaries left behind";
  fs::remove_all(dir.parent_path());
}

TEST(StagedOutput, AFailureLeavesNoFileBehind) {
  const fs::path dir = fresh_folder("staged-fail");
  fs::create_directories(dir);
  fs::create_directories(dir / "b.csv");  // a folder where a file must go: its rename fails
  StagedOutput out(dir);
  out.add("a.txt", "alpha\n");
  out.add("b.csv", "x,y\n");
  EXPECT_THROW(out.commit(), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "a.txt"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);  // only the folder that was there
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fsmc::io
