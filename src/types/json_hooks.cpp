// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The "json:" text form of values. The JSON exporter (a separate module,
// built on nlohmann-json) installs itself here; until then no type has a
// JSON form and "json:" text is rejected with a clear message.
#include "types/json_hooks.h"

#include <atomic>
#include <stdexcept>

#include "behaviortree_cpp/basic_types.h"
#include "util/strings.h"

namespace BT::detail {

namespace {
std::atomic<const JsonHooks*> g_hooks{nullptr};
}  // namespace

void installJsonHooks(const JsonHooks* hooks) { g_hooks.store(hooks); }

std::string jsonText(const Any& value) {
  const JsonHooks* hooks = g_hooks.load();
  return hooks == nullptr ? std::string() : hooks->to_json_string(value);
}

}  // namespace BT::detail

namespace BT {

Expected<std::string> toJsonString(const Any& value) {
  if (value.empty()) {
    return nonstd::make_unexpected(
        std::string("toJsonString failed: the value is empty"));
  }
  std::string json = detail::jsonText(value);
  if (json.empty()) {
    return nonstd::make_unexpected(
        StrCat("toJsonString failed: the JSON exporter has no "
               "converter for [",
               demangle(value.type()), "]"));
  }
  return json;
}

Any convertFromJSON(StringView json_text, std::type_index type) {
  const detail::JsonHooks* hooks = detail::g_hooks.load();
  if (hooks == nullptr) {
    throw std::runtime_error(StrCat("Cannot convert json:", detail::shownInMessage(json_text),
                                    " to [", demangle(type),
                                    "]: the JSON exporter is not available"));
  }
  return hooks->from_json(json_text, type);
}

}  // namespace BT
