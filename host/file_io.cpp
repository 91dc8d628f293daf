#include "stride/host/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "stride/host/error.h"

namespace stride::host {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

// Opens `path` for reading; only a regular file passes. O_NONBLOCK keeps the open of a FIFO
// from waiting for a writer; the check is on the opened file, so nothing can be swapped in
// between.
int open_regular(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw Error(path + ": cannot open (" +
                (errno == ENOENT ? std::string("missing") : std::string(std::strerror(errno))) +
                ")");
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const mode_t mode = info.st_mode;
    ::close(fd);
    throw Error(path + ": not a regular file (" + kind_of(mode) + ")");
  }
  return fd;
}

}  // namespace

StderrSilenced::StderrSilenced() {
  std::fflush(stderr);
  saved_ = ::dup(2);
  const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (saved_ >= 0 && devnull >= 0) ::dup2(devnull, 2);
  if (devnull >= 0) ::close(devnull);
}

void StderrSilenced::restore() {
  if (saved_ < 0) return;
  std::fflush(stderr);
  ::dup2(saved_, 2);
  ::close(saved_);
  saved_ = -1;
}

void check_regular_file(const std::string& path) { ::close(open_regular(path)); }

std::string read_file(const std::string& path) {
  const int fd = open_regular(path);
  std::string data;
  char buffer[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      ::close(fd);
      throw Error(path + ": read failed (" + std::strerror(error) + ")");
    }
    if (got == 0) break;
    data.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fd);
  return data;
}

}  // namespace stride::host
