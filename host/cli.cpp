#include "stride/host/cli.h"

#include <cstdio>
#include <fstream>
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

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw Error(path + ": write failed");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw Error(path + ": cannot replace file");
  }
}

}  // namespace stride::host
