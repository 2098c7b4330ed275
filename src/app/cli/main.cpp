// `tvm`: the command-line tool. User errors print their message and exit 1; usage errors 2.
#include <CLI/CLI.hpp>
#include <iostream>
#include <new>
#include <string>

#include "app/cli/commands.h"
#include "pipeline/model/error.h"
#include "pipeline/model/progress.h"
#include "tvm_version.h"

namespace {

std::string commandLine(int argc, char** argv) {
  std::string line = "tvm";
  for (int i = 1; i < argc; ++i)
    line.append(" ").append(argv[i]);
  return line;
}

std::vector<std::string> arguments;

}  // namespace

const std::vector<std::string>& tvm::cli::invocationArguments() {
  return arguments;
}

int main(int argc, char** argv) {
  arguments.assign(argv, argv + argc);
  CLI::App app{"tvm: inspect, generate, track and edit time-varying mesh sequences"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tvm " TVM_VERSION);
  tvm::cli::addInfoCommand(app);
  tvm::cli::addSynthCommand(app);
  tvm::cli::addEditCommand(app);
  tvm::cli::addTrackCommand(app);
  tvm::cli::addInspectCommand(app);
  tvm::cli::addFarmCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that exit 0; CLI11 gives real usage errors codes of
    // 100 and up, the documented code (tvm(1), EXIT STATUS) is 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const tvm::Cancelled&) {
    std::cerr << "tvm: cancelled\n";
    return 130;
  } catch (const tvm::Error& e) {
    std::cerr << "tvm: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    // The readers name the file they ran out of memory on (formats/out_of_memory.h); this
    // is the backstop for the work after them, named by the command line that asked for it.
    std::cerr << "tvm: out of memory running '" << commandLine(argc, argv)
              << "' (expected inputs this machine can hold)\n";
    return 1;
  } catch (const std::exception& e) {
    // Not a tvm::Error, so a defect of ours (the fuzz targets check that readers throw
    // nothing else); still a message and status 1 rather than an abort.
    std::cerr << "tvm: " << e.what() << " (running '" << commandLine(argc, argv) << "')\n";
    return 1;
  }
  return 0;
}
