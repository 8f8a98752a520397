// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// `canopy <command> [arguments]`: dispatches to the subcommands of
// docs/tools.md. Each subcommand lives in its own file.
#include <exception>
#include <iostream>
#include <string>

#include "cli_helpers.h"

namespace {

using BT::cli::Args;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::string& program, const Args& args);
};

constexpr Command kCommands[] = {
    {"validate", "load a tree file and create its trees without ticking them",
     &BT::cli::runValidate},
    {"replay", "print the nodes and the transitions of a .btlog file",
     &BT::cli::runReplay},
    {"nodes-model", "print the TreeNodesModel XML for Groot2 (as bt4_nodes_model)",
     &BT::cli::runNodesModel},
    {"xsd", "print the XML Schema of tree files for the registered nodes",
     &BT::cli::runXsd},
};

void printUsage(const std::string& program) {
  std::cout << "Usage: " << program << " <command> [arguments]\n"
            << "Command-line tools of Canopy " << CANOPY_VERSION
            << " (BehaviorTree.CPP 4.x compatible).\n"
            << "\n"
            << "Commands:\n";
  for (const Command& command : kCommands) {
    std::string name = command.name;
    name.resize(16, ' ');
    std::cout << "  " << name << command.summary << "\n";
  }
  std::cout << "  help [command]  print this list, or the options of a command\n"
            << "\n"
            << "Options:\n"
            << "  -h, --help      print this list\n"
            << "  --version       print the version\n"
            << "\n"
            << "'" << program << " <command> --help' lists the options of a command.\n"
            << "Exit code: 0 on success, 1 on any error.\n";
}

const Command* findCommand(const std::string& name) {
  for (const Command& command : kCommands) {
    if (name == command.name) {
      return &command;
    }
  }
  return nullptr;
}

int reportUnknownCommand(const std::string& program, const std::string& name) {
  // A dash first is an option: said and followed by the usage, as
  // bt4_nodes_model does (docs/tools.md).
  if (!name.empty() && name.front() == '-') {
    BT::cli::reportUnknownOption(name);
    printUsage(program);
    return BT::cli::kExitFailure;
  }
  std::cerr << "Error: Unknown command '" << name << "'\n"
            << "Run '" << program << " --help' for the list of commands." << std::endl;
  return BT::cli::kExitFailure;
}

int dispatch(const std::string& program, const Args& args) {
  if (args.empty()) {
    std::cerr << "Error: missing command" << std::endl;
    printUsage(program);
    return BT::cli::kExitFailure;
  }
  const std::string& first = args.front();
  // `--version`, `--help` and `help [command]` take nothing more: an extra
  // argument is a bad command line (exit 1), as in every subcommand.
  const size_t takes = first == "help" && args.size() > 1 ? 2 : 1;
  if ((BT::cli::isHelpOption(first) || first == "help" || first == "--version") &&
      args.size() > takes) {
    std::cerr << "Error: unexpected argument '" << args[takes] << "'" << std::endl;
    printUsage(program);
    return BT::cli::kExitFailure;
  }
  if (BT::cli::isHelpOption(first) || first == "help") {
    // `help` about one of the usage's own options is the usage.
    if (first == "help" && args.size() > 1 && args[1] != "help" &&
        !BT::cli::isHelpOption(args[1]) && args[1] != "--version") {
      const Command* command = findCommand(args[1]);
      if (command == nullptr) {
        return reportUnknownCommand(program, args[1]);
      }
      return command->run(program + " " + command->name, {"--help"});
    }
    printUsage(program);
    return BT::cli::kExitOk;
  }
  if (first == "--version") {
    std::cout << "canopy " << CANOPY_VERSION << std::endl;
    return BT::cli::kExitOk;
  }
  const Command* command = findCommand(first);
  if (command == nullptr) {
    return reportUnknownCommand(program, first);
  }
  return command->run(program + " " + command->name, Args(args.begin() + 1, args.end()));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // Inside: a long argv[0] allocates, and its std::bad_alloc ended the
    // program in std::terminate.
    const std::string program = argc > 0 ? argv[0] : "canopy";
    return BT::cli::checkedOutput(dispatch(program, Args(argv + (argc > 0 ? 1 : 0), argv + argc)));
  } catch (const std::exception& error) {
    // The commands catch the library's exceptions; this is for std::bad_alloc and the
    // like.
    std::cerr << "Error: " << error.what() << std::endl;
    return BT::cli::kExitFailure;
  } catch (...) {
    std::cerr << "Error: an exception that is not a std::exception" << std::endl;
    return BT::cli::kExitFailure;
  }
}
