// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// loadSubstitutionRuleFromJSON: substitution rules and TestNode configs
// from a JSON document (spec 06 §4.2), for mocking a tree's hardware nodes
// without recompiling the test.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "factory/factory_impl.h"
#include "json/json_depth.h"
#include "json/json_text.h"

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

// A JSON value in a message: short, so a huge bad value stays readable.
std::string shown(const nlohmann::ordered_json& value) {
  return detail::shownJson(value, 60);
}

// The fields of a TestNodeConfig, in the order the messages list them.
constexpr std::array<const char*, 6> kConfigFields = {
    "return_status",  "return_status_script", "async_delay",
    "success_script", "failure_script",       "post_script"};

bool isConfigField(const std::string& key) {
  return std::any_of(kConfigFields.begin(), kConfigFields.end(),
                     [&](const char* field) { return key == field; });
}

std::string configFieldList() {
  std::string list;
  for (const char* field : kConfigFields) {
    list += list.empty() ? "" : ", ";
    list += field;
  }
  return list;
}

// Every message names the config and the field: nlohmann's own ("type must
// be string, but is number") said neither, and a misspelled field (a mock
// whose "asynk_delay" was ignored completed at once) said nothing.
std::shared_ptr<TestNodeConfig> parseTestNodeConfig(const std::string& name,
                                                    const nlohmann::ordered_json& json) {
  if (!json.is_object()) {
    throw RuntimeError("TestNodeConfig [", name, "] must be a JSON object");
  }
  for (const auto& [key, value] : json.items()) {
    if (!isConfigField(key)) {
      throw RuntimeError("TestNodeConfig [", name, "]: unknown field [", key,
                         "]; the fields are ", configFieldList());
    }
  }
  if (!json.contains("return_status") && !json.contains("return_status_script")) {
    throw RuntimeError("TestNodeConfig [", name,
                       "] must contain return_status or return_status_script");
  }
  const auto text = [&](const char* key) {
    const auto& value = json.at(key);
    if (!value.is_string()) {
      throw RuntimeError("TestNodeConfig [", name, "]: [", key,
                         "] must be a string, not ", shown(value));
    }
    return value.get<std::string>();
  };
  auto config = std::make_shared<TestNodeConfig>();
  if (json.contains("return_status")) {
    const std::string status = text("return_status");
    try {
      config->return_status = convertFromString<NodeStatus>(status);
    } catch (const std::exception& err) {
      throw RuntimeError("TestNodeConfig [", name, "]: [return_status] ", err.what());
    }
    if (config->return_status == NodeStatus::IDLE) {
      throw RuntimeError(
          "TestNodeConfig [", name,
          "]: [return_status] must be SUCCESS, FAILURE, RUNNING or SKIPPED, "
          "not IDLE");
    }
  }
  if (json.contains("return_status_script")) {
    config->return_status_script = text("return_status_script");
  }
  if (json.contains("async_delay")) {
    if (!json.at("async_delay").is_number()) {
      throw RuntimeError("TestNodeConfig [", name,
                         "]: [async_delay] must be a number of milliseconds, not ",
                         shown(json.at("async_delay")));
    }
    config->async_delay = readAsyncDelay(json.at("async_delay"));
  }
  if (json.contains("success_script")) {
    config->success_script = text("success_script");
  }
  if (json.contains("failure_script")) {
    config->failure_script = text("failure_script");
  }
  if (json.contains("post_script")) {
    config->post_script = text("post_script");
  }
  return config;
}

}  // namespace

void BehaviorTreeFactory::loadSubstitutionRuleFromJSON(const std::string& json_text) {
  // The rules and configs are three levels deep and their values strings
  // and numbers; a document nested much deeper (in a member this ignores,
  // too) is refused before the parse, which would copy it recursively
  // (json/json_depth.h). The byte is counted from 1, as nlohmann's are.
  constexpr int kMaxNesting = 1000;
  if (const auto at = detail::firstJsonNestingBeyond(json_text, kMaxNesting)) {
    throw RuntimeError(
        "loadSubstitutionRuleFromJSON: the document nests arrays or objects "
        "more than ",
        std::to_string(kMaxNesting), " levels deep (at byte ", std::to_string(*at + 1),
        ")");
  }
  // ordered_json: rules keep the order of the document (they are tried in order).
  const auto json = nlohmann::ordered_json::parse(json_text);  // parse_error if malformed

  // A root array, string or number: said, not nlohmann's "cannot use at()".
  if (!json.is_object()) {
    throw RuntimeError(
        "the substitution rules document must be a JSON object with "
        "[SubstitutionRules], not ",
        shown(json));
  }
  // Parse everything first: a bad document adds no rule at all.
  std::unordered_map<std::string, std::shared_ptr<TestNodeConfig>> configs;
  // An array or a string here was read as rules named "0", "1" or "".
  if (json.contains("TestNodeConfigs")) {
    if (!json.at("TestNodeConfigs").is_object()) {
      throw RuntimeError("[TestNodeConfigs] must be a JSON object of named configs, not ",
                         shown(json.at("TestNodeConfigs")));
    }
    for (const auto& [name, value] : json.at("TestNodeConfigs").items()) {
      configs[name] = parseTestNodeConfig(name, value);
    }
  }
  const auto& rules_json =
      json.at("SubstitutionRules");  // out_of_range if missing (06 §4.2)
  if (!rules_json.is_object()) {
    throw RuntimeError(
        "[SubstitutionRules] must be a JSON object of \"filter\": \"substitute\", not ",
        shown(rules_json));
  }
  std::vector<std::pair<std::string, SubstitutionRule>> rules;
  for (const auto& [filter, value] : rules_json.items()) {
    if (!value.is_string()) {
      throw RuntimeError("substitution rule [", filter,
                         "] must name a TestNodeConfig or a registered node ID, not ",
                         shown(value));
    }
    const auto target = value.get<std::string>();
    if (auto it = configs.find(target); it != configs.end()) {
      rules.emplace_back(filter, it->second);
    } else {
      rules.emplace_back(filter, target);  // a node ID, checked when a tree is created
    }
  }
  // All or nothing: added to copies, swapped in (out of memory part-way,
  // some rules of the document were added).
  auto all_rules = _p->substitution_rules;
  auto order = _p->substitution_order;
  for (auto& [filter, rule] : rules) {
    PImpl::addRule(all_rules, order, filter, std::move(rule));
  }
  _p->substitution_rules.swap(all_rules);
  _p->substitution_order.swap(order);
}

}  // namespace BT
