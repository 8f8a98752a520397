// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

namespace BT {

/// A dynamically loaded library (dlopen). The destructor does not unload it:
/// code loaded from a plugin must stay mapped while anything built from it
/// lives. Not copyable, not movable, not thread-safe.
class SharedLibrary {
 public:
  enum Flags { SHLIB_GLOBAL = 1, SHLIB_LOCAL = 2 };  // accepted, ignored (as in 4.x)

  SharedLibrary() = default;
  /// Loads `path` at once; RuntimeError("Could not load library: <reason>").
  explicit SharedLibrary(const std::string& path, int flags = 0);
  ~SharedLibrary() = default;

  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// dlopen(path, RTLD_NOW | RTLD_GLOBAL). RuntimeError("Could not load
  /// library: <reason>"), or RuntimeError("Library already loaded: <path>")
  /// when this object already holds a library. A path (a name with '/') that
  /// is not a regular file, or an ELF file cut short of its loadable
  /// segments, is refused before dlopen() (which would block on a FIFO and
  /// end the program with SIGBUS on a truncated file):
  /// RuntimeError("Could not load library: <path>: <why>").
  void load(const std::string& path, int flags = 0);
  /// dlclose. Only when nothing made from the library is alive any more.
  void unload();
  [[nodiscard]] bool isLoaded() const;

  [[nodiscard]] bool hasSymbol(const std::string& name);
  /// RuntimeError("[SharedLibrary::getSymbol]: can't find symbol <name>").
  [[nodiscard]] void* getSymbol(const std::string& name);

  [[nodiscard]] const std::string& getPath() const;

  /// "lib" and ".so": getOSName("foo") is "libfoo.so".
  static std::string prefix();
  static std::string suffix();
  static std::string getOSName(const std::string& name);

 private:
  void* handle_ = nullptr;
  std::string path_;
};

}  // namespace BT
