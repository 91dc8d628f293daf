#include "stride/host/cli.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <regex>

#include "stride/host/data_dir.h"

namespace stride::host {

namespace {

// A default as the help shows it: a path of the data folder as "data/...", so the text is the
// same in a build tree, an install and under $STRIDE_DATA_DIR.
std::string shown_default(const std::string& value) {
  if (value.empty()) return "none";
  const std::string data = data_dir() + "/";
  return value.rfind(data, 0) == 0 ? "data/" + value.substr(data.size()) : value;
}

}  // namespace

void show_defaults(CLI::App& app) {
  static const std::regex kSaysDefault("\\bdefault\\b");
  for (CLI::Option* option : app.get_options()) {
    // Flags (no value), --help, --version and required options have no default to show.
    if (option->get_expected_max() == 0 || option->get_required()) continue;
    const std::string description = option->get_description();
    if (std::regex_search(description, kSaysDefault)) {
      option->default_str("");  // the text says it; CLI11's "=X" would repeat it
      continue;
    }
    option->capture_default_str();
    const std::string value = shown_default(option->get_default_str());
    option->default_str("");  // shown once, in the text
    option->description(description + (description.empty() ? "" : " ") + "(default " + value + ")");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) show_defaults(*sub);
}

int run_tool(CLI::App& app, int argc, char** argv) {
  const std::string name = app.get_name();
  // Every tool answers --version with its name and the project's version.
  app.set_version_flag("--version", name + " " + STRIDE_VERSION);
  show_defaults(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 would print the whole usage; a script wants one line naming the flag.
    std::cerr << name << ": " << e.what() << " (see --help)\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitDone;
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

PendingFile::PendingFile(const std::string& path) : path_(path) {
  // Beside the target, so the rename never crosses file systems.
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  const std::string extension = dot == std::string::npos || dot == 0 ? "" : base.substr(dot);
  temporary_ = dir + "/." + base + ".XXXXXX" + extension;
  fd_ = ::mkstemps(temporary_.data(), static_cast<int>(extension.size()));
  if (fd_ < 0) throw Error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  // mkstemps makes the file 0600; the result gets the mode a plain create would give it.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd_, 0666 & ~mask) != 0) {
    ::close(fd_);
    ::unlink(temporary_.c_str());
    throw Error(path + ": cannot set the mode of its temporary file");
  }
}

PendingFile::~PendingFile() {
  close();
  if (!committed_) ::unlink(temporary_.c_str());
}

bool PendingFile::close() {
  if (fd_ < 0) return true;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  return closed;
}

void PendingFile::commit() {
  if (!close()) throw Error(path_ + ": write failed");
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    throw Error(path_ + ": cannot replace file");
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  PendingFile file(path);
  if (!write_all(file.fd(), contents)) throw Error(path + ": write failed");
  file.commit();
}

}  // namespace stride::host
