// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// bt4_plugin_manifest <plugin>: the node types a plugin registers and their
// ports, in the format of BehaviorTree.CPP 4.10 (spec 13 §2). Unlike 4.10 the
// IDs and the ports are sorted by name, and a plugin that fails to load is
// reported on stderr (exit 1) instead of terminating the process.
#include <exception>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "cli_helpers.h"

namespace {

void printManifest(const BT::TreeNodeManifest& manifest) {
  std::cout << "---------------" << std::endl;
  std::cout << manifest.registration_ID << " [" << BT::toStr(manifest.type) << "]"
            << std::endl;
  std::cout << "  NodeConfig: " << manifest.ports.size()
            << (manifest.ports.empty() ? "" : ":") << std::endl;
  const std::set<std::string> port_names = [&manifest] {
    std::set<std::string> names;
    for (const auto& [name, info] : manifest.ports) {
      names.insert(name);
    }
    return names;
  }();
  for (const std::string& name : port_names) {
    std::cout << "    - [Key]: \"" << name << "\"" << std::endl;
  }
}

int run(int argc, char** argv) {
  if (argc != 2) {
    std::cout << "Wrong number of command line arguments" << std::endl
              << "Usage: " << (argc > 0 ? argv[0] : "bt4_plugin_manifest")
              << " [filename]" << std::endl;
    return BT::cli::kExitFailure;
  }
  BT::BehaviorTreeFactory factory;
  std::set<std::string> before;
  for (const auto& [id, manifest] : factory.manifests()) {
    before.insert(id);
  }
  if (!BT::cli::loadPlugins(factory, {argv[1]})) {
    return BT::cli::kExitFailure;
  }
  std::map<std::string, const BT::TreeNodeManifest*> added;  // sorted by ID
  for (const auto& [id, manifest] : factory.manifests()) {
    if (before.count(id) == 0) {
      added.emplace(id, &manifest);
    }
  }
  for (const auto& [id, manifest] : added) {
    printManifest(*manifest);
  }
  return BT::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return BT::cli::checkedOutput(run(argc, argv));
  } catch (const std::exception& error) {
    std::cerr << "Error: " << error.what() << std::endl;
    return BT::cli::kExitFailure;
  } catch (...) {
    std::cerr << "Error: an exception that is not a std::exception" << std::endl;
    return BT::cli::kExitFailure;
  }
}
