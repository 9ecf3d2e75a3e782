// touchdown — command-line entry point. Thin: parses arguments, calls the libraries.
#include <cstdio>
#include <exception>

#include "commands.h"
#include "touchdown/sim/error.h"

namespace touchdown::cli {
int g_exit_status = 0;

void AddCommonOptions(CLI::App* cmd, CommonOptions* options, const std::string& what) {
  cmd->add_option("problem", options->problem, what)->required();
  cmd->add_option("--set", options->sets, "override one problem value: PATH=VALUE (repeatable)")
      ->type_name("PATH=VALUE");
}
}  // namespace touchdown::cli

int main(int argc, char** argv) {
  using namespace touchdown;
  CLI::App app{"touchdown — backup-bearing design for magnetic-bearing rotors"};
  app.require_subcommand(1);
  cli::RegisterInfo(app);
  cli::RegisterModes(app);
  cli::RegisterSimulate(app);
  cli::RegisterSweep(app);
  cli::RegisterSensitivity(app);
  cli::RegisterOptimize(app);
  cli::RegisterReport(app);
  cli::RegisterIdentify(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const sim::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return cli::g_exit_status;
}
