// Whole-file reading of the inputs, with the limits every command states in --help and README.md:
// an input is a regular file (not a pipe, which could block forever, nor a device such as
// /dev/zero, which never ends) of at most a given size, refused before it is read.
// (Outputs: output_folder.hpp.)
#pragma once

#include <cstddef>
#include <string>

namespace fsmc::io {

//! The largest data file (CSV) a command reads: about 1.5 million rows of t, u, y.
inline constexpr std::size_t max_data_file_bytes = 64u << 20;
//! The largest YAML file (scenario, gains, plant, motor): ours are a few kB, and yaml-cpp needs
//! some 60 times a file's size in memory.
inline constexpr std::size_t max_yaml_file_bytes = 4u << 20;

//! The file's bytes. InputError "<file>: ..." when it cannot be opened, is not a regular file, or
//! is larger than `max_bytes`.
[[nodiscard]] std::string read_text_file(const std::string& file, std::size_t max_bytes = max_data_file_bytes);

}  // namespace fsmc::io
