#include "stride/host/cli.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace stride::host {

int run_tool(CLI::App& app, int argc, char** argv) {
  const std::string name = app.get_name();
  // Every tool answers --version with its name and the project's version.
  app.set_version_flag("--version", name + " " + STRIDE_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 would print the whole usage; a script wants one line naming the flag.
    std::cerr << name << ": " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

void print_json(const nlohmann::json& object) { std::cout << object.dump() << std::endl; }

namespace {

// Writes all of `contents` to `fd`; false on any error.
bool write_all(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t wrote = ::write(fd, data, left);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return false;
    data += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
  return true;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  // The temporary file is made by mkstemp beside the target (a rename never crosses file
  // systems): a fresh, unpredictable name opened with O_EXCL, so a file or symlink planted
  // under a guessable name is never written through.
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string temporary = dir + "/." + base + ".XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) throw Error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  // mkstemp makes the file 0600; the result gets the mode a plain create would give it.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool written = ::fchmod(fd, 0666 & ~mask) == 0 && write_all(fd, contents);
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    ::unlink(temporary.c_str());
    throw Error(path + ": write failed");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    ::unlink(temporary.c_str());
    throw Error(path + ": cannot replace file");
  }
}

}  // namespace stride::host
