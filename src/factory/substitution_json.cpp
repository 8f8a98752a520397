// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// loadSubstitutionRuleFromJSON: substitution rules and TestNode configs
// from a JSON document (spec 06 §4.2), for mocking a tree's hardware nodes
// without recompiling the test.
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "factory/factory_impl.h"

namespace BT {

namespace {

// `async_delay` in milliseconds. A number beyond int64 (an unsigned above
// 2^63, or a float such as 1e30) saturates instead of wrapping to a negative
// delay (which completed the mock at once; the float conversion was
// undefined behaviour); the timer then takes it as ten years, as it does
// milliseconds::max() given in C++. A non-number is json's type_error.
std::chrono::milliseconds readAsyncDelay(const nlohmann::ordered_json& value) {
  using Millis = std::chrono::milliseconds;
  constexpr auto kMax = std::numeric_limits<int64_t>::max();
  if (value.is_number_unsigned()) {
    const auto ms = value.get<uint64_t>();
    return ms > static_cast<uint64_t>(kMax) ? Millis::max() : Millis(static_cast<int64_t>(ms));
  }
  if (value.is_number_float()) {
    const double ms = value.get<double>();
    // 2^63 as a double: the first value an int64 cannot hold.
    constexpr double kLimit = 9223372036854775808.0;
    if (std::isnan(ms)) {
      return Millis(0);
    }
    if (ms >= kLimit) {
      return Millis::max();
    }
    if (ms < -kLimit) {
      return Millis::min();
    }
    return Millis(static_cast<int64_t>(ms));
  }
  return Millis(value.get<int64_t>());
}

std::shared_ptr<TestNodeConfig> parseTestNodeConfig(const std::string& name,
                                                    const nlohmann::ordered_json& json) {
  if (!json.is_object()) {
    throw RuntimeError("TestNodeConfig [", name, "] must be a JSON object");
  }
  if (!json.contains("return_status") && !json.contains("return_status_script")) {
    throw RuntimeError("TestNodeConfig [", name,
                       "] must contain return_status or return_status_script");
  }
  auto config = std::make_shared<TestNodeConfig>();
  if (json.contains("return_status")) {
    config->return_status =
        convertFromString<NodeStatus>(json.at("return_status").get<std::string>());
  }
  if (json.contains("return_status_script")) {
    config->return_status_script = json.at("return_status_script").get<std::string>();
  }
  if (json.contains("async_delay")) {
    config->async_delay = readAsyncDelay(json.at("async_delay"));
  }
  if (json.contains("success_script")) {
    config->success_script = json.at("success_script").get<std::string>();
  }
  if (json.contains("failure_script")) {
    config->failure_script = json.at("failure_script").get<std::string>();
  }
  if (json.contains("post_script")) {
    config->post_script = json.at("post_script").get<std::string>();
  }
  return config;
}

}  // namespace

void BehaviorTreeFactory::loadSubstitutionRuleFromJSON(const std::string& json_text) {
  // ordered_json: rules keep the order of the document (they are tried in order).
  const auto json = nlohmann::ordered_json::parse(json_text);  // parse_error if malformed

  // Parse everything first: a bad document adds no rule at all.
  std::unordered_map<std::string, std::shared_ptr<TestNodeConfig>> configs;
  if (json.contains("TestNodeConfigs")) {
    for (const auto& [name, value] : json.at("TestNodeConfigs").items()) {
      configs[name] = parseTestNodeConfig(name, value);
    }
  }
  std::vector<std::pair<std::string, SubstitutionRule>> rules;
  for (const auto& [filter, value] : json.at("SubstitutionRules").items()) {
    const auto target = value.get<std::string>();
    if (auto it = configs.find(target); it != configs.end()) {
      rules.emplace_back(filter, it->second);
    } else {
      rules.emplace_back(filter, target);  // a node ID, checked when a tree is created
    }
  }
  for (auto& [filter, rule] : rules) {
    addSubstitutionRule(filter, std::move(rule));
  }
}

}  // namespace BT
