// Reading whole files for the host tools and stride-robot, without OpenCV (so the ARM build of
// stride-robot, which has no OpenCV, shares the config loaders).
#pragma once

#include <string>

namespace stride::host {

/// Reads a whole file. Throws Error naming the path when it cannot, or when the path is not a
/// regular file (a FIFO, device, socket or directory: "PATH: not a regular file (a FIFO)").
std::string read_file(const std::string& path);

/// Sends stderr to /dev/null until restore() or destruction: libraries (libpng, LCM) print
/// their own complaints there, and a tool's one error line says it all.
class StderrSilenced {
 public:
  StderrSilenced();
  ~StderrSilenced() { restore(); }
  StderrSilenced(const StderrSilenced&) = delete;
  StderrSilenced& operator=(const StderrSilenced&) = delete;
  void restore();

 private:
  int saved_ = -1;
};

/// Throws as read_file() does when `path` is not a readable regular file; reads nothing.
void check_regular_file(const std::string& path);

}  // namespace stride::host
