// Whole-file reading and all-or-nothing writing of output files.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fsmc::io {

//! The file's bytes; InputError "<file>: cannot open the file" when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& file);

//! Files that appear together or not at all: add() keeps contents in memory, commit() writes each
//! to a temporary name in the target folder (created if needed) and only when every one is
//! written renames them into place. A failure leaves no new file behind and throws
//! std::runtime_error naming the file.
class StagedOutput {
public:
  explicit StagedOutput(std::filesystem::path directory);
  void add(std::string name, std::string content);
  void commit();
  [[nodiscard]] const std::filesystem::path& directory() const noexcept { return directory_; }

private:
  std::filesystem::path directory_;
  std::vector<std::pair<std::string, std::string>> files_;
};

}  // namespace fsmc::io
