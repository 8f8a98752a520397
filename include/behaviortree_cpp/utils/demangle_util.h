// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>
#include <typeindex>
#include <typeinfo>

namespace BT {

/// Human-readable C++ name of a type ("std::string", "int", "std::vector<int>").
/// std::string's long libstdc++ spelling is shortened to "std::string".
/// Never throws except std::bad_alloc; thread-safe.
std::string demangle(const std::type_index& index);
std::string demangle(const std::type_info& info);

}  // namespace BT
