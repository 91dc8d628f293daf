// stride-sim: the command line of contracts.md. The ODE world is not built yet (issue 6), so
// every subcommand parses its flags and then says so, with a non-zero exit.
#include <iostream>
#include <string>

#include "cli.h"

int main(int argc, char** argv) {
  CLI::App app{"Stride simulator: the HIT-2 in ODE", "stride-sim"};
  app.require_subcommand(1);
  std::string chosen;
  for (const char* name : {"marathon", "motion", "stand", "render"}) {
    auto* sub = app.add_subcommand(name);
    sub->allow_extras();
    sub->callback([&chosen, name] { chosen = name; });
  }
  if (const int code = stride::host::run_tool(app, argc, argv); code != 0) return code;
  std::cerr << "stride-sim: '" << chosen
            << "' is not available yet: the ODE simulator has not landed (issue 6)\n";
  return 3;
}
