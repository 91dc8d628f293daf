#include "stride/host/data_dir.h"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace stride::host {
namespace {

bool is_directory(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_directory(path, error);
}

// The running binary's folder ("" when /proc is not there).
std::string executable_dir() {
  std::array<char, 4096> path{};
  const ssize_t length = ::readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (length <= 0) return {};
  return std::filesystem::path(std::string(path.data(), static_cast<std::size_t>(length)))
      .parent_path()
      .string();
}

}  // namespace

std::string data_dir() {
  if (const char* from_environment = std::getenv("STRIDE_DATA_DIR");
      from_environment != nullptr && *from_environment != '\0') {
    return from_environment;
  }
  const std::string binary_dir = executable_dir();
  if (!binary_dir.empty()) {
    const std::string installed = binary_dir + "/../share/stride/data";
    if (is_directory(installed)) return installed;
  }
  if (is_directory(STRIDE_SOURCE_DATA_DIR)) return STRIDE_SOURCE_DATA_DIR;
  return "data";
}

std::string data_path(const std::string& relative) { return data_dir() + "/" + relative; }

}  // namespace stride::host
