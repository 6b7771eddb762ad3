// groundfusion: the testbed's command-line program. Subcommands register themselves in
// commands.hpp; each returns the process exit code (0 ok, 1 a check failed, 2 bad input).
#include <iostream>

#include <CLI/CLI.hpp>

#include "estimator/io/strict_yaml.hpp"
#include "estimator/runtime/memory_policy.hpp"
#include "tools/cli/commands.hpp"

int main(int argc, char** argv) {
  // Per-frame image buffers stay in the heap instead of being faulted in afresh (memory_policy.hpp).
  gf::keepFreedMemoryInProcess();
  CLI::App app{"groundfusion: simulation-in-the-loop testbed for the Ground-Fusion estimator"};
  app.require_subcommand(1);
  int rc = 0;
  gf::cli::registerAll(app, rc);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int r = app.exit(e);
    return r == 0 ? 0 : 2;
  } catch (const gf::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return rc;
}
