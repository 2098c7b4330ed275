// `tvm`: the command-line tool. User errors print their message and exit 1; usage errors 2.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/commands.h"
#include "pipeline/model/error.h"
#include "pipeline/model/progress.h"

int main(int argc, char** argv) {
  CLI::App app{"tvm: inspect, generate, track and edit time-varying mesh sequences"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tvm 0.1.0");
  tvm::cli::addInfoCommand(app);
  tvm::cli::addSynthCommand(app);
  tvm::cli::addEditCommand(app);
  tvm::cli::addTrackCommand(app);
  tvm::cli::addInspectCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tvm::Cancelled&) {
    std::cerr << "tvm: cancelled\n";
    return 130;
  } catch (const tvm::Error& e) {
    std::cerr << "tvm: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
