// Whole-file reading of the inputs. (Outputs: output_folder.hpp.)
#pragma once

#include <string>

namespace fsmc::io {

//! The file's bytes; InputError "<file>: cannot open the file" when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& file);

}  // namespace fsmc::io
