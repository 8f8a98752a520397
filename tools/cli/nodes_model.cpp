// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// `bt4_nodes_model` and `canopy nodes-model`: the <TreeNodesModel> XML that
// Groot2 imports, for the nodes of a default factory and of the plugins
// (spec 13 §1).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "cli_helpers.h"

namespace BT::cli {

namespace {

void printUsage(const std::string& program) {
  std::cout
      << "Usage: " << program << " [OPTIONS]\n"
      << "Prints the TreeNodesModel XML (the node palette of Groot2) of the registered "
         "nodes.\n"
      << "\n"
      << "Options:\n"
      << "  --include-builtin   also list the built-in nodes\n"
      << "  --plugin <path>     load a plugin library first (repeatable, in order)\n"
      << "  -h, --help          print this help and exit\n"
      << "\n"
      << "Examples:\n"
      << "  " << program << "\n"
      << "  " << program << " --include-builtin\n"
      << "  " << program << " --plugin ./libmy_nodes.so --plugin ./libother.so\n";
}

}  // namespace

int runNodesModel(const std::string& program, const Args& args) {
  bool include_builtin = false;
  std::vector<std::string> plugins;
  for (std::size_t i = 0; i < args.size(); i++) {
    const std::string& arg = args[i];
    if (arg == "--include-builtin") {
      include_builtin = true;
    } else if (arg == "--plugin") {
      std::string path;
      if (!takeValue(args, i, "a path", path)) {
        return kExitFailure;
      }
      plugins.push_back(path);
    } else if (isHelpOption(arg)) {
      printUsage(program);
      return kExitOk;
    } else {
      reportUnknownOption(arg);
      printUsage(program);
      return kExitFailure;
    }
  }

  BehaviorTreeFactory factory;
  if (!loadPlugins(factory, plugins)) {
    return kExitFailure;
  }
  try {
    std::cout << writeTreeNodesModelXML(factory, include_builtin) << std::endl;
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << std::endl;
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace BT::cli
