#pragma once
// The subcommands of `tvm`; each file adds one to the app and runs it when chosen.
#include <CLI/CLI.hpp>

namespace tvm::cli {

void addInfoCommand(CLI::App& app);     // info_command.cpp
void addSynthCommand(CLI::App& app);    // synth_command.cpp
void addEditCommand(CLI::App& app);     // edit_command.cpp
void addTrackCommand(CLI::App& app);    // track_command.cpp
void addInspectCommand(CLI::App& app);  // inspect_command.cpp

}  // namespace tvm::cli
