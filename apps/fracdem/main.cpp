// fracdem: the command-line interface (INTERFACE.md).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "fracdem/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fracdem: granular dynamics (soft-sphere DEM) with the fractional interaction law", "fracdem"};
  app.set_version_flag("--version", std::string("fracdem ") + fracdem::kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  fmt::print("{}", app.help());
  return 0;
}
