// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What the command-line tools share: the command entry points, exit codes,
// option parsing helpers and plugin loading (docs/tools.md). Every command
// writes its results to std::cout and its errors to std::cerr; none is
// thread-safe (each runs once per process).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace BT {
class BehaviorTreeFactory;
}  // namespace BT

namespace BT::cli {

/// Exit codes of every tool: 0 on success, 1 for anything else (bad command
/// line, unreadable or invalid input, a plugin that fails to load).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;

/// The arguments after the program (or subcommand) name.
using Args = std::vector<std::string>;

/// Command entry points. `program` is what usage lines show before the
/// options ("bt4_nodes_model", "canopy validate", ...). They return the exit
/// code and catch every exception the library throws.
int runNodesModel(const std::string& program, const Args& args);
int runXsd(const std::string& program, const Args& args);
int runValidate(const std::string& program, const Args& args);
int runReplay(const std::string& program, const Args& args);

/// For an option that takes a value (`--plugin <path>`): when args[i + 1]
/// exists, stores it in `value`, advances `i` past it and returns true.
/// Otherwise prints "Error: <args[i]> requires <what> argument" to stderr and
/// returns false. REQUIRES: i < args.size().
bool takeValue(const Args& args, std::size_t& i, const char* what, std::string& value);

/// Prints "Error: Unknown option '<arg>'" to stderr.
void reportUnknownOption(const std::string& arg);

/// True for "-h" and "--help".
bool isHelpOption(const std::string& arg);

/// `code`, or kExitFailure (with a message on stderr) when standard output
/// could not be written: `canopy xsd > trees.xsd` on a full disk must not
/// report success.
int checkedOutput(int code);

/// Calls factory.registerFromPlugin for each path, left to right. On the
/// first exception prints "Error loading plugin '<path>': <what()>" to stderr
/// and returns false (the plugins loaded before it stay loaded).
bool loadPlugins(BehaviorTreeFactory& factory, const std::vector<std::string>& paths);

}  // namespace BT::cli
