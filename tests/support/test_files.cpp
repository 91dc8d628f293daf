#include "test_files.h"

#include <fstream>
#include <sstream>

namespace stride::test {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace stride::test
