// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// registerFromPlugin: load a shared library and call its registration entry point.
#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/utils/shared_library.h"

namespace BT {

void BehaviorTreeFactory::registerFromPlugin(const std::string& file_path) {
  // The library is never unloaded: its code (node classes, vtables,
  // converters stored in port metadata) must outlive every tree built from it.
  // dlopen("") is the program itself, not a plugin.
  if (file_path.empty()) {
    throw RuntimeError("registerFromPlugin: the path of the library is empty");
  }
  SharedLibrary library(file_path);
  if (!library.hasSymbol(PLUGIN_SYMBOL)) {
    throw RuntimeError("ERROR loading library [", file_path, "]: can't find symbol [",
                       PLUGIN_SYMBOL,
                       "] (declare it with BT_REGISTER_NODES and compile the plugin with "
                       "BT_PLUGIN_EXPORT defined)");
  }
  using Registration = void (*)(BehaviorTreeFactory&);
  reinterpret_cast<Registration>(library.getSymbol(PLUGIN_SYMBOL))(*this);
}

}  // namespace BT
