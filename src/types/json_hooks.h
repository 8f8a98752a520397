// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>
#include <typeindex>

#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT::detail {

/// Functions the JSON module provides to the core conversions.
struct JsonHooks {
  Any (*from_json)(std::string_view json_text, std::type_index type);
  std::string (*to_json_string)(const Any& value);  // "" when not convertible
};

/// Installs (or, with nullptr, removes) the JSON functions. Thread-safe.
void installJsonHooks(const JsonHooks* hooks);

}  // namespace BT::detail
