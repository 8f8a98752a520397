// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// `canopy xsd`: the XML Schema of tree files that use the registered nodes
// (writeTreeXSD), for xmllint or an editor.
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
      << "Prints an XML Schema that accepts the tree files made of the registered "
         "nodes.\n"
      << "\n"
      << "Options:\n"
      << "  --plugin <path>     load a plugin library first (repeatable, in order)\n"
      << "  -h, --help          print this help and exit\n"
      << "\n"
      << "Example:\n"
      << "  " << program << " --plugin ./libmy_nodes.so > trees.xsd\n"
      << "  xmllint --noout --schema trees.xsd mission.xml\n";
}

}  // namespace

int runXsd(const std::string& program, const Args& args) {
  std::vector<std::string> plugins;
  for (std::size_t i = 0; i < args.size(); i++) {
    const std::string& arg = args[i];
    if (arg == "--plugin") {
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
    std::cout << writeTreeXSD(factory);
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << std::endl;
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace BT::cli
