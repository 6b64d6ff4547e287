// The single files a command writes beside the output folder (output_folder.hpp): their checks
// before anything is written, and their replacement by a temporary and a rename each.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/output_folder.hpp"
#include "output_paths.hpp"
#include "whole_file_writer.hpp"

namespace fsmc::io {

namespace {

namespace fs = std::filesystem;
using detail::folder_of;
using detail::quoted_path;
using detail::resolved;

std::string temporary_prefix(const fs::path& file) { return "." + file.filename().string() + ".fuzzysmc-tmp-"; }

}  // namespace

void check_output_file(const fs::path& file, std::span<const fs::path> inputs, std::string_view option) {
  const std::string name = std::string(option) + " " + quoted_path(file);
  if (file.empty()) throw InputError(std::string(option) + ": expected a file name, got ''");
  if (!file.has_filename() || file.filename() == "." || file.filename() == "..")
    throw InputError(name + ": expected a file name, not a folder");
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (status.type() == fs::file_type::directory) throw InputError(name + ": is a folder, not a file");
  if (fs::exists(status) && status.type() != fs::file_type::regular)
    throw InputError(name + ": is not a regular file (a device, a pipe, ...); nothing was written");
  for (const fs::path& input : inputs)
    if (!input.empty() && fs::exists(status) && fs::equivalent(file, input, error))
      throw InputError(name + ": is an input of this run; choose another file");
}

void check_output_files(std::span<const NamedOutput> outputs, std::span<const fs::path> inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    check_output_file(outputs[i].file, inputs, outputs[i].option);
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code error;
      if (resolved(outputs[i].file) == resolved(outputs[j].file) || fs::equivalent(outputs[i].file, outputs[j].file, error))
        throw InputError(std::string(outputs[i].option) + " " + quoted_path(outputs[i].file) + ": is also the " +
                         std::string(outputs[j].option) + " file; give each its own name");
    }
  }
}

void replace_files(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<fs::path> temporaries;
  auto remove_temporaries = [&] {
    std::error_code ignored;
    for (const fs::path& t : temporaries) fs::remove(t, ignored);
  };
  try {
    for (const auto& [file, content] : files) {
      const fs::path folder = folder_of(file);
      std::error_code error;
      fs::create_directories(folder, error);
      if (error) throw OutputError(folder.string() + ": cannot create the folder: " + error.message());
      remove_stale_entries(folder, temporary_prefix(file));
      temporaries.push_back(folder / (temporary_prefix(file) + std::to_string(::getpid())));
      detail::write_whole_file(temporaries.back(), content, file);
    }
    for (std::size_t i = 0; i < files.size(); ++i)
      if (::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0)
        throw OutputError(files[i].first.string() + ": cannot write the file: " + std::strerror(errno));
  } catch (...) {
    remove_temporaries();
    throw;
  }
}

}  // namespace fsmc::io
