// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// registerFromPlugin: load a shared library and call its registration entry point.
#include <dlfcn.h>

#include "behaviortree_cpp/bt_factory.h"

namespace BT {

void BehaviorTreeFactory::registerFromPlugin(const std::string& file_path) {
  // The handle is never closed: the plugin's code (node classes, vtables)
  // must outlive every tree built from it.
  void* handle = dlopen(file_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    throw RuntimeError("Cannot load the plugin [", file_path,
                       "]: ", reason != nullptr ? reason : "unknown error");
  }
  dlerror();
  void* symbol = dlsym(handle, PLUGIN_SYMBOL);
  if (symbol == nullptr) {
    throw RuntimeError("The plugin [", file_path, "] does not export the function ",
                       PLUGIN_SYMBOL,
                       " (declare it with BT_REGISTER_NODES and compile with "
                       "BT_PLUGIN_EXPORT defined)");
  }
  using Registration = void (*)(BehaviorTreeFactory&);
  reinterpret_cast<Registration>(symbol)(*this);
}

}  // namespace BT
