#include "stride/host/file_io.h"

#include <fstream>
#include <iterator>

#include "stride/host/error.h"

namespace stride::host {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open (missing or unreadable)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path + ": read failed");
  return data;
}

}  // namespace stride::host
