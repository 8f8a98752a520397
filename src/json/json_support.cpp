// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// "json:" text for values (convertFromString of vectors and registered
// types, toStr of values with a JSON form), through the JsonExporter.
#include "json/json_support.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/json_export.h"
#include "types/json_hooks.h"
#include "util/strings.h"

namespace BT::detail {

namespace {

Any fromJsonText(std::string_view text, std::type_index type) {
  const auto failed = [&](const std::string& reason) {
    return std::runtime_error(
        StrCat("Cannot convert json:", detail::shownInMessage(text), " to [", demangle(type),
               "]: ", reason));
  };
  // nlohmann's own errors (malformed text, a wrong member type, a missing
  // field) are not std::runtime_error and name neither the text nor the
  // type: 04 §4.4 says std::runtime_error.
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& err) {
    throw failed(err.what());
  }
  JsonExporter::ExpectedEntry entry = nonstd::make_unexpected(std::string());
  try {
    entry = JsonExporter::get().fromJson(json, type);
  } catch (const nlohmann::json::exception& err) {
    throw failed(err.what());
  }
  if (!entry) {
    throw failed(entry.error());
  }
  return std::move(entry->first);
}

std::string toJsonText(const Any& value) {
  nlohmann::json json;
  if (!JsonExporter::get().toJson(value, json)) {
    return {};
  }
  // Text that is not UTF-8 is replaced (U+FFFD), not a type_error thrown.
  return "json:" + json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

const JsonHooks kHooks{&fromJsonText, &toJsonText};

// Installed when the library is loaded.
const bool g_installed = (installJsonHooks(&kHooks), true);

}  // namespace

void installJsonSupport() {
  static_cast<void>(g_installed);
  installJsonHooks(&kHooks);
}

}  // namespace BT::detail
