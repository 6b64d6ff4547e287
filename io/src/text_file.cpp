#include "fsmc/io/text_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "fsmc/core/errors.hpp"

namespace fsmc::io {

std::string read_text_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

StagedOutput::StagedOutput(std::filesystem::path directory) : directory_(std::move(directory)) {}

void StagedOutput::add(std::string name, std::string content) {
  files_.emplace_back(std::move(name), std::move(content));
}

void StagedOutput::commit() {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error) throw std::runtime_error(directory_.string() + ": cannot create the folder: " + error.message());

  // The temporaries sit in the target folder so that the final rename cannot cross file systems.
  const std::string suffix = ".partial-" + std::to_string(::getpid());
  std::vector<fs::path> written;
  auto remove_written = [&] {
    std::error_code ignored;
    for (const fs::path& p : written) fs::remove(p, ignored);
  };
  for (const auto& [name, content] : files_) {
    const fs::path temporary = directory_ / (name + suffix);
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) {
      written.push_back(temporary);
      remove_written();
      throw std::runtime_error((directory_ / name).string() + ": cannot write the file");
    }
    written.push_back(temporary);
  }
  // Rename only when every temporary is written. Should a rename still fail, the files already
  // moved into place are removed too, so that the folder holds all the new files or none.
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const fs::path target = directory_ / files_[i].first;
    if (fs::is_directory(target)) error = std::make_error_code(std::errc::is_a_directory);
    else fs::rename(written[i], target, error);
    if (error) {
      std::error_code ignored;
      for (std::size_t j = 0; j < i; ++j) fs::remove(directory_ / files_[j].first, ignored);
      for (std::size_t j = i; j < written.size(); ++j) fs::remove(written[j], ignored);
      throw std::runtime_error(target.string() + ": cannot write the file: " + error.message());
    }
  }
  files_.clear();
}

}  // namespace fsmc::io
