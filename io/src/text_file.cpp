#include "fsmc/io/text_file.hpp"

#include <fstream>
#include <sstream>

#include "fsmc/core/errors.hpp"

namespace fsmc::io {

std::string read_text_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fsmc::io
