// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// `canopy validate <tree.xml>`: loads a tree file (and its includes) and
// creates its main tree, a given tree, or every tree when there is no main
// tree, the way an application would, without ticking anything.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"
#include "cli_helpers.h"

namespace BT::cli {

namespace {

struct ValidateOptions {
  std::string file;
  std::vector<std::string> plugins;
  std::string tree_id;  // empty: the main tree
  bool strict = false;
};

void printUsage(const std::string& program) {
  std::cout
      << "Usage: " << program << " <tree.xml> [OPTIONS]\n"
      << "Loads a tree file and its includes and creates its trees without ticking "
         "them.\n"
      << "Without --tree it creates the main tree, or every tree when the file has no "
         "main tree.\n"
      << "\n"
      << "Options:\n"
      << "  --plugin <path>     load a plugin library first (repeatable, in order)\n"
      << "  --tree <ID>         create this tree instead of the main tree\n"
      << "  --strict            creation warnings are errors\n"
      << "  -h, --help          print this help and exit\n";
}

// Fills `options`; returns the exit code when the command line says to stop.
std::optional<int> parseOptions(const std::string& program, const Args& args,
                                ValidateOptions& options) {
  bool have_file = false;
  for (std::size_t i = 0; i < args.size(); i++) {
    const std::string& arg = args[i];
    std::string value;
    if (arg == "--plugin") {
      if (!takeValue(args, i, "a path", value)) {
        return kExitFailure;
      }
      options.plugins.push_back(value);
    } else if (arg == "--tree") {
      if (!takeValue(args, i, "an ID", value)) {
        return kExitFailure;
      }
      if (value.empty()) {
        std::cerr << "Error: --tree requires a non-empty ID" << std::endl;
        return kExitFailure;
      }
      // One tree is created: a second --tree silently replaced the first.
      if (!options.tree_id.empty()) {
        std::cerr << "Error: --tree given twice ('" << options.tree_id << "' and '"
                  << value << "'): one tree is validated at a time" << std::endl;
        return kExitFailure;
      }
      options.tree_id = value;
    } else if (arg == "--strict") {
      options.strict = true;
    } else if (isHelpOption(arg)) {
      printUsage(program);
      return kExitOk;
    } else if (arg.empty() || arg[0] != '-') {
      if (have_file) {
        std::cerr << "Error: only one tree file can be validated, got '" << options.file
                  << "' and '" << arg << "'" << std::endl;
        return kExitFailure;
      }
      options.file = arg;
      have_file = true;
    } else {
      reportUnknownOption(arg);
      printUsage(program);
      return kExitFailure;
    }
  }
  if (!have_file) {
    std::cerr << "Error: missing the tree file" << std::endl;
    printUsage(program);
    return kExitFailure;
  }
  return std::nullopt;
}

std::size_t countNodes(const Tree& tree) {
  std::size_t count = 0;
  for (const auto& subtree : tree.subtrees) {
    count += subtree->nodes.size();
  }
  return count;
}

void reportCreated(const BehaviorTreeFactory& factory, const std::string& file,
                   const Tree& tree) {
  const std::string id =
      tree.subtrees.empty() ? std::string() : tree.subtrees.front()->tree_ID;
  std::cout << "OK: " << file << ": " << countNodes(tree) << " nodes in tree '" << id
            << "'" << std::endl;
  // The factory has already written them to stderr; listing them here too
  // keeps stdout a complete report.
  for (const CreationWarning& warning : factory.creationWarnings()) {
    std::cout << "warning: " << warning.message << std::endl;
  }
}

// "Error: <message>", with the file named first when the message does not
// name it (the 4.x texts the library keeps, e.g. "Can't find a tree with
// name: X", carry no location).
// The library's located messages begin with "file:line: " (the validated
// file or one it includes) or "file: "; a file it cannot open is named
// quoted. A mere substring is not enough: a file called "name" would be
// found in "Can't find a tree with name: X".
bool namesALocation(const std::string& message, const std::string& file) {
  if (message.rfind(file + ":", 0) == 0 || message.find("'" + file + "'") != std::string::npos) {
    return true;
  }
  const size_t end_of_first_part = message.find(": ");
  for (size_t colon = message.find(':'); colon < end_of_first_part;
       colon = message.find(':', colon + 1)) {
    size_t digits = colon + 1;
    while (digits < message.size() && message[digits] >= '0' && message[digits] <= '9') {
      digits++;
    }
    if (digits > colon + 1 && digits == end_of_first_part) {
      return true;
    }
  }
  return false;
}

// A plugin's node constructor is user code and may throw anything.
constexpr const char* kNotAnException =
    "creating the tree threw an exception that is not a std::exception";

void reportError(const std::string& file, const std::string& message) {
  // Decided before anything is written: a std::bad_alloc in namesALocation
  // left "Error: " on stderr, and main's own report followed it.
  const bool located = namesALocation(message, file);
  std::cerr << "Error: ";
  if (!located) {
    std::cerr << file << ": ";
  }
  std::cerr << message << std::endl;
}

bool createAndReport(BehaviorTreeFactory& factory, const std::string& file,
                     const std::string& id) {
  try {
    const Tree tree = factory.createTree(id);
    reportCreated(factory, file, tree);
    return true;
  } catch (const std::exception& error) {
    reportError(file, error.what());
    return false;
  } catch (...) {
    reportError(file, std::string(kNotAnException) + " (in tree '" + id + "')");
    return false;
  }
}

// The exception createTreeFromFile throws when the file names no main tree
// and has several trees (the 4.x message, which Canopy locates and explains).
bool isNoMainTreeError(const std::exception& error) {
  return std::string(error.what()).find("[main_tree_to_execute] was not specified correctly") !=
         std::string::npos;
}

}  // namespace

int runValidate(const std::string& program, const Args& args) {
  ValidateOptions options;
  if (const std::optional<int> exit_code = parseOptions(program, args, options)) {
    return *exit_code;
  }
  BehaviorTreeFactory factory;
  factory.setStrictValidation(options.strict);
  if (!loadPlugins(factory, options.plugins)) {
    return kExitFailure;
  }
  // Trees a plugin registered are not the file's: they are neither
  // validated nor counted as the file's trees. (A file's tree with the ID of
  // a plugin's replaces it, and is then taken for the plugin's: tools.md.)
  // The file is read once: it may be a FIFO, and so may its includes.
  const std::vector<std::string> plugin_trees = factory.registeredBehaviorTrees();
  const auto file_trees = [&factory, &plugin_trees] {
    std::vector<std::string> ids;
    for (const std::string& id : factory.registeredBehaviorTrees()) {
      if (std::find(plugin_trees.begin(), plugin_trees.end(), id) == plugin_trees.end()) {
        ids.push_back(id);
      }
    }
    return ids;
  };
  // With plugin trees, "no tree" may be a file whose trees all have a
  // plugin tree's ID: the message says so rather than deny the file's trees
  // (and, for a file with none, does not claim it has one: which of the two
  // it is, the registered IDs cannot tell).
  const auto report_no_tree = [&options, &plugin_trees] {
    reportError(options.file,
                plugin_trees.empty()
                    ? "the file defines no <BehaviorTree>"
                    : "the file defines no <BehaviorTree> of its own (none, or only "
                      "trees with a plugin tree's ID, which are taken for the plugin's)");
  };
  try {
    if (!options.tree_id.empty()) {
      factory.registerBehaviorTreeFromFile(options.file);
      // The same rules as without --tree: the file must define a tree, and
      // a plugin's tree is not the file's (it was reported OK as the file's).
      if (file_trees().empty()) {
        report_no_tree();
        return kExitFailure;
      }
      if (std::find(plugin_trees.begin(), plugin_trees.end(), options.tree_id) !=
          plugin_trees.end()) {
        reportError(options.file, "the tree '" + options.tree_id +
                                      "' is a plugin's, not the file's (a tree of the "
                                      "file with a plugin tree's ID would be taken for "
                                      "the plugin's)");
        return kExitFailure;
      }
      return createAndReport(factory, options.file, options.tree_id) ? kExitOk
                                                                     : kExitFailure;
    }
    // createTreeFromFile picks the main tree exactly as applications do.
    const Tree tree = factory.createTreeFromFile(options.file);
    if (file_trees().empty()) {
      // It picked a plugin's tree, the only one registered.
      report_no_tree();
      return kExitFailure;
    }
    const std::string& created = tree.subtrees.front()->tree_ID;
    if (std::find(plugin_trees.begin(), plugin_trees.end(), created) ==
        plugin_trees.end()) {
      reportCreated(factory, options.file, tree);
      return kExitOk;
    }
    // The tree created is a plugin's: the file named none of its own (the
    // choice fell back on a plugin's document that names one, 06 §1), or it
    // named a plugin's tree or one with a plugin tree's ID (taken for the
    // plugin's, tools.md). The file's own trees were not all created: every
    // one of them is, as when nothing names a main tree.
  } catch (const std::exception& error) {
    if (isNoMainTreeError(error) && file_trees().empty()) {
      report_no_tree();
      return kExitFailure;
    }
    if (!isNoMainTreeError(error)) {
      reportError(options.file, error.what());
      return kExitFailure;
    }
  } catch (...) {
    reportError(options.file, kNotAnException);
    return kExitFailure;
  }
  // The file loaded but has no main tree: every tree must be creatable.
  bool all_ok = true;
  for (const std::string& id : file_trees()) {
    all_ok = createAndReport(factory, options.file, id) && all_ok;
  }
  return all_ok ? kExitOk : kExitFailure;
}

}  // namespace BT::cli
