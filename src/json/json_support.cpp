// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// "json:" text for values, on nlohmann-json: the vectors of numbers, bools
// and strings that convertFromString<std::vector<T>> accepts, and the JSON
// text of plain values for toStr().
#include "json/json_support.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "types/json_hooks.h"

namespace BT::detail {

namespace {

template <typename T>
Any vectorFrom(const nlohmann::json& json) {
  if (!json.is_array()) {
    throw std::runtime_error("a JSON array was expected");
  }
  return Any(json.get<std::vector<T>>());
}

Any fromJsonText(std::string_view text, const std::type_info& type) {
  const nlohmann::json json = nlohmann::json::parse(text.begin(), text.end());
  if (type == typeid(std::vector<int>)) {
    return vectorFrom<int>(json);
  }
  if (type == typeid(std::vector<double>)) {
    return vectorFrom<double>(json);
  }
  if (type == typeid(std::vector<bool>)) {
    return vectorFrom<bool>(json);
  }
  if (type == typeid(std::vector<std::string>)) {
    return vectorFrom<std::string>(json);
  }
  throw std::runtime_error(
      StrCat("no JSON converter is registered for [", demangle(type), "]"));
}

std::string toJsonText(const Any& value) {
  nlohmann::json json;
  if (value.isString()) {
    json = value.rawString();
  } else if (value.kind() == AnyKind::INT64) {
    if (value.type() == typeid(bool)) {
      json = value.rawInt64() != 0;
    } else {
      json = value.rawInt64();
    }
  } else if (value.kind() == AnyKind::UINT64) {
    json = value.rawUint64();
  } else if (value.kind() == AnyKind::DOUBLE) {
    json = value.rawDouble();
  } else if (auto* ints = value.castPtr<std::vector<int>>()) {
    json = *ints;
  } else if (auto* doubles = value.castPtr<std::vector<double>>()) {
    json = *doubles;
  } else if (auto* strings = value.castPtr<std::vector<std::string>>()) {
    json = *strings;
  } else if (auto* bools = value.castPtr<std::vector<bool>>()) {
    json = *bools;
  } else {
    return {};
  }
  return "json:" + json.dump();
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
