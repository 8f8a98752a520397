// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Fuzz target for the JSON a user or a file hands the library: a
// substitution-rule document (loadSubstitutionRuleFromJSON), a blackboard
// import (ImportBlackboardFromJSON, then the export of what it made and its
// import again), a tree import (ImportTreeFromJSON) and a `json:` port
// literal (convertFromString). Bad documents end in a clean exception
// (nlohmann's for malformed text, BT's for a bad shape); the blackboard
// import never throws (12 §8.2: what cannot be imported is skipped).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/json_export.h"

namespace {
const char* kTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="a := 1; s := 'x'"/>
      <SubTree ID="Inner" value="{a}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <Script code="b := value + 1"/>
  </BehaviorTree>
</root>)";

BT::Tree& sharedTree() {
  static BT::BehaviorTreeFactory factory;
  static BT::Tree tree = factory.createTreeFromText(kTree);
  return tree;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  {
    BT::BehaviorTreeFactory factory;
    try {
      factory.loadSubstitutionRuleFromJSON(text);
    } catch (const nlohmann::json::exception&) {
      // malformed, or a member missing (06 §4.2)
    } catch (const BT::BehaviorTreeException&) {
      // a bad shape, named
    }
  }
  // The depth check of the loader is not needed here: nlohmann::json (a
  // std::map per object) parses deep documents without recursion.
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_discarded()) {
    auto blackboard = BT::Blackboard::create();
    BT::ImportBlackboardFromJSON(json, *blackboard);
    const nlohmann::json exported = BT::ExportBlackboardToJSON(*blackboard);
    auto again = BT::Blackboard::create();
    BT::ImportBlackboardFromJSON(exported, *again);
    try {
      BT::ImportTreeFromJSON(json, sharedTree());
    } catch (const std::runtime_error&) {
      // "Number of blackboards don't match" (4.x's text)
    }
  }
  try {
    static_cast<void>(BT::convertFromString<std::vector<double>>("json:" + text));
  } catch (const std::exception&) {
    // RuntimeError, nlohmann's parse_error, or (as in 4.x) a std::runtime_error
    // naming the type the value is not
  }
  return 0;
}
