// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "cli_helpers.h"

#include <exception>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "behaviortree_cpp/bt_factory.h"

namespace BT::cli {

bool takeValue(const Args& args, std::size_t& i, const char* what, std::string& value) {
  if (i + 1 >= args.size()) {
    std::cerr << "Error: " << args[i] << " requires " << what << " argument" << std::endl;
    return false;
  }
  value = args[++i];
  return true;
}

void reportUnknownOption(const std::string& arg) {
  std::cerr << "Error: Unknown option '" << arg << "'" << std::endl;
}

bool isHelpOption(const std::string& arg) { return arg == "-h" || arg == "--help"; }

int checkedOutput(int code) {
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "Error: cannot write the output" << std::endl;
    return kExitFailure;
  }
  return code;
}

bool loadPlugins(BehaviorTreeFactory& factory, const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    try {
      // "libmy_nodes.so" is the file in the current directory when there is
      // one (dlopen would not look there); otherwise the name goes to dlopen
      // as given, which searches LD_LIBRARY_PATH as 4.x's tools did. Any
      // entry of that name here counts: a directory `.` went to the search,
      // and the error named a path the user never gave (/lib/.../.).
      const bool bare_name = !path.empty() && path.find('/') == std::string::npos;
      std::error_code no_entry;
      const bool here = bare_name && std::filesystem::exists(path, no_entry);
      factory.registerFromPlugin(here ? "./" + path : path);
    } catch (const std::exception& error) {
      std::cerr << "Error loading plugin '" << path << "': " << error.what() << std::endl;
      return false;
    } catch (...) {
      // A plugin's registration is user code and may throw anything; it is
      // still a plugin that does not load (exit 1), not a terminated tool.
      std::cerr << "Error loading plugin '" << path << "': unknown exception" << std::endl;
      return false;
    }
  }
  return true;
}

}  // namespace BT::cli
