// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/shared_library.h"

#include <dlfcn.h>

#include "behaviortree_cpp/exceptions.h"
#include "factory/library_file_check.h"

namespace BT {

SharedLibrary::SharedLibrary(const std::string& path, int flags) { load(path, flags); }

void SharedLibrary::load(const std::string& path, int /*flags*/) {
  if (handle_ != nullptr) {
    throw RuntimeError("Library already loaded: ", path);
  }
  const std::string unloadable = detail::unloadableLibraryReason(path);
  if (!unloadable.empty()) {
    throw RuntimeError("Could not load library: ", path, ": ", unloadable);
  }
  // RTLD_GLOBAL as in 4.x: a plugin may use symbols of a plugin loaded before.
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle_ == nullptr) {
    const char* reason = dlerror();
    throw RuntimeError("Could not load library: ", reason != nullptr ? reason : path);
  }
  path_ = path;
}

void SharedLibrary::unload() {
  if (handle_ != nullptr) {
    dlclose(handle_);
    handle_ = nullptr;
  }
}

bool SharedLibrary::isLoaded() const { return handle_ != nullptr; }

bool SharedLibrary::hasSymbol(const std::string& name) {
  if (handle_ == nullptr) {
    return false;
  }
  dlerror();
  return dlsym(handle_, name.c_str()) != nullptr;
}

void* SharedLibrary::getSymbol(const std::string& name) {
  void* symbol = handle_ != nullptr ? dlsym(handle_, name.c_str()) : nullptr;
  if (symbol == nullptr) {
    throw RuntimeError("[SharedLibrary::getSymbol]: can't find symbol ", name);
  }
  return symbol;
}

const std::string& SharedLibrary::getPath() const { return path_; }

std::string SharedLibrary::prefix() { return "lib"; }

std::string SharedLibrary::suffix() { return ".so"; }

std::string SharedLibrary::getOSName(const std::string& name) {
  return prefix() + name + suffix();
}

}  // namespace BT
