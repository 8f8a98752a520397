// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// registerFromPlugin: load a shared library and call its registration entry point.
#include <string>
#include <unordered_set>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/utils/shared_library.h"
#include "factory/factory_impl.h"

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
  const auto registration =
      reinterpret_cast<Registration>(library.getSymbol(PLUGIN_SYMBOL));
  // A registration that throws (an ID registered twice, out of memory)
  // registers no node type: the ones it registered before are taken back,
  // so that loading the plugin again works (it said "ID [...] already
  // registered" for the first of them).
  const std::unordered_set<std::string> before = [this] {
    std::unordered_set<std::string> ids;
    for (const auto& [id, builder] : _p->builders) {
      ids.insert(id);
    }
    return ids;
  }();
  try {
    registration(*this);
  } catch (...) {
    for (auto it = _p->builders.begin(); it != _p->builders.end();) {
      if (before.count(it->first) == 0) {
        _p->manifests.erase(it->first);
        it = _p->builders.erase(it);
      } else {
        ++it;
      }
    }
    throw;
  }
}

}  // namespace BT
