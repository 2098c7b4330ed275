// The man pages and the programs cannot drift apart: every option `tvm <command> --help`
// (and `tvm-studio --help`) lists is an item (.TP) of that command's part of the page, and
// every item names an option the command has. The pages' sources are read (packaging/man),
// the options from the programs themselves, so a new flag without a page entry fails here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace tvm {
namespace {

using test::runCommand;
using Flags = std::set<std::string>;

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

// The long options a line of option names holds ("--a", "-h,--help", "--x,--no-x{false}",
// Qt's "-v, --version", roff's "\-\-a").
Flags longOptionsIn(std::string text) {
  text = std::regex_replace(text, std::regex(R"(\\-)"), "-");
  Flags flags;
  const std::regex option(R"((^|[^A-Za-z0-9-])(--[A-Za-z0-9][A-Za-z0-9-]*))");
  for (std::sregex_iterator i(text.begin(), text.end(), option), end; i != end; ++i)
    flags.insert((*i)[2]);
  return flags;
}

// The options of a help text: its lines that start with option names (CLI11 and Qt both
// indent them), only the names before the argument and the description.
Flags helpOptions(const std::string& help) {
  Flags flags;
  const std::regex names(
      R"(^\s+((-{1,2}[A-Za-z0-9?][A-Za-z0-9-]*(\{[^}]*\})?,\s?)*-{1,2}[A-Za-z0-9?][A-Za-z0-9-]*))");
  for (const std::string& line : linesOf(help)) {
    std::smatch m;
    if (std::regex_search(line, m, names)) flags.merge(longOptionsIn(m[1]));
  }
  return flags;
}

std::string helpOf(const std::vector<std::string>& command) {
  const test::CommandResult result = runCommand(command);
  EXPECT_EQ(result.exitCode, 0) << command.front() << " --help failed: " << result.err;
  return result.out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The options a man page's items name, by part: ".SS "tvm track ..."" gives "track", the
// page's ".SH OPTIONS" gives "" (the program's own options). Items elsewhere belong to no
// command (exit codes, files) and are left out.
std::map<std::string, Flags> manPageItems(const std::string& path) {
  const std::string source = slurp(path);
  EXPECT_FALSE(source.empty()) << path << ": not found or empty (expected the man page source)";
  std::map<std::string, Flags> items;
  std::string section, part;
  bool inPart = false;
  const std::vector<std::string> lines = linesOf(source);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind(".SH ", 0) == 0) {
      section = line.substr(4);
      inPart = section == "OPTIONS";
      part.clear();
    } else if (line.rfind(".SS ", 0) == 0 && section == "COMMANDS") {
      std::smatch m;
      const std::regex heading(R"(^\.SS "?[A-Za-z-]+ ([a-z]+( [a-z]+)?))");
      inPart = std::regex_search(line, m, heading);
      part = inPart ? std::string(m[1]) : std::string();
    } else if (line == ".TP" && inPart && i + 1 < lines.size()) {
      const Flags flags = longOptionsIn(lines[i + 1]);
      EXPECT_FALSE(flags.empty()) << path << ":" << i + 2 << ": item without an option ("
                                  << lines[i + 1] << ")";
      items[part].insert(flags.begin(), flags.end());
    }
  }
  return items;
}

std::string joined(const Flags& flags) {
  std::string text;
  for (const std::string& f : flags)
    text += (text.empty() ? "" : " ") + f;
  return text.empty() ? "(none)" : text;
}

void expectSameOptions(const Flags& help, const Flags& page, const std::string& what,
                       const std::string& path) {
  Flags undocumented, unknown;
  for (const std::string& f : help)
    if (!page.count(f)) undocumented.insert(f);
  for (const std::string& f : page)
    if (!help.count(f)) unknown.insert(f);
  EXPECT_TRUE(undocumented.empty())
      << path << ": " << what << " options without an item: " << joined(undocumented)
      << " (expected a .TP item each)";
  EXPECT_TRUE(unknown.empty()) << path << ": items naming options " << what
                               << " does not have: " << joined(unknown);
}

// The commands a help text lists: the lines under "Subcommands:", first word each.
std::vector<std::string> subcommandsOf(const std::string& help) {
  std::vector<std::string> commands;
  bool inCommands = false;
  for (const std::string& line : linesOf(help)) {
    if (line == "Subcommands:") {
      inCommands = true;
    } else if (inCommands && line.size() > 2 && line[0] == ' ') {
      commands.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (inCommands && !line.empty()) {
      inCommands = false;
    }
  }
  return commands;
}

TEST(ManPage, TvmDocumentsEveryOptionOfEveryCommand) {
  const std::string path = std::string(TVM_SOURCE_DIR) + "/packaging/man/tvm.1";
  const std::map<std::string, Flags> page = manPageItems(path);
  const std::string top = helpOf({TVM_CLI, "--help"});
  const std::vector<std::string> commands = subcommandsOf(top);
  ASSERT_THAT(commands, ::testing::Contains("track")) << "tvm --help lists no commands:\n" << top;
  const auto partOf = [&](const std::string& name) {
    const auto found = page.find(name);
    return found == page.end() ? Flags{} : found->second;
  };
  expectSameOptions(helpOptions(top), partOf(""), "tvm", path);
  // A command with commands of its own (tvm farm) has a subsection per command instead.
  std::vector<std::string> parts;
  for (const std::string& command : commands) {
    const std::vector<std::string> subs = subcommandsOf(helpOf({TVM_CLI, command, "--help"}));
    if (subs.empty()) parts.push_back(command);
    for (const std::string& sub : subs)
      parts.push_back(command + " " + sub);
  }
  for (const std::string& command : parts) {
    std::vector<std::string> args = {TVM_CLI};
    std::istringstream words(command);
    for (std::string w; words >> w;)
      args.push_back(w);
    args.push_back("--help");
    Flags flags = helpOptions(helpOf(args));
    flags.erase("--help");  // every command has it; the page says so once, under OPTIONS
    EXPECT_TRUE(page.count(command)) << path << ": no subsection for 'tvm " << command
                                     << "' (expected .SS \"tvm " << command << " ...\")";
    expectSameOptions(flags, partOf(command), "tvm " + command, path);
  }
  // And no subsection for a command that is gone.
  for (const auto& [name, flags] : page) {
    if (name.empty()) continue;
    EXPECT_THAT(parts, ::testing::Contains(name))
        << path << ": subsection for 'tvm " << name << "', which tvm --help does not list";
  }
}

#ifdef TVM_STUDIO  // not in builds without the workstation (the sanitizer presets)
TEST(ManPage, TvmStudioDocumentsEveryOption) {
  const std::string path = std::string(TVM_SOURCE_DIR) + "/packaging/man/tvm-studio.1";
  const Flags help = helpOptions(helpOf({TVM_STUDIO, "--help"}));
  ASSERT_TRUE(help.count("--screenshot")) << "tvm-studio --help lists no --screenshot";
  const std::map<std::string, Flags> page = manPageItems(path);
  const auto options = page.find("");
  expectSameOptions(help, options == page.end() ? Flags{} : options->second, "tvm-studio", path);
}
#endif

}  // namespace
}  // namespace tvm
