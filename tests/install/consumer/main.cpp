// The host library through an installed Stride: loads a colour configuration (argv[1]) with
// host::load_color_config and builds the core's colour table from it. Exits 1 on any failure.
#include <cstdio>
#include <exception>

#include "stride/host/color_config.h"
#include "stride/vision/color_table.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: host_consumer COLORS.yaml\n");
    return 1;
  }
  try {
    const stride::host::ColorConfigFile file = stride::host::load_color_config(argv[1]);
    static stride::vision::ColorTable table;
    const stride::Status status = stride::vision::build_color_table(file.config, table);
    std::printf("stride host: %zu colours, table %s\n", file.names.size(),
                stride::to_string(status));
    return stride::ok(status) && !file.names.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "host_consumer: %s\n", e.what());
    return 1;
  }
}
