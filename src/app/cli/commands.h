#pragma once
// The subcommands of `tvm`; each file adds one to the app and runs it when chosen.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tvm::cli {

void addInfoCommand(CLI::App& app);     // info_command.cpp
void addSynthCommand(CLI::App& app);    // synth_command.cpp
void addEditCommand(CLI::App& app);     // edit_command.cpp
void addTrackCommand(CLI::App& app);    // track_command.cpp
void addInspectCommand(CLI::App& app);  // inspect_command.cpp
void addFarmCommand(CLI::App& app);     // farm_command.cpp

// The command line `tvm` was started with (argv, in order), for starting workers like it.
const std::vector<std::string>& invocationArguments();

}  // namespace tvm::cli
