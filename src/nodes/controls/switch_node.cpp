// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/controls/switch_node.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include "node/inline_tick.h"
#include "node/building_node.h"

namespace BT {

namespace details {

namespace {
bool wholeInt(const std::string& text, const ScriptingEnumsRegistry* enums, int& out) {
  if (enums != nullptr) {
    if (auto it = enums->find(text); it != enums->end()) {
      out = it->second;
      return true;
    }
  }
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && res.ec == std::errc() && res.ptr == text.data() + text.size();
}

bool wholeDouble(const std::string& text, const ScriptingEnumsRegistry* enums, double& out) {
  if (enums != nullptr) {
    if (auto it = enums->find(text); it != enums->end()) {
      out = it->second;
      return true;
    }
  }
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && res.ec == std::errc() && res.ptr == text.data() + text.size();
}
}  // namespace

bool CheckStringEquality(const std::string& v1, const std::string& v2,
                         const ScriptingEnumsRegistry* enums) {
  if (v1 == v2) {
    return true;
  }
  int i1 = 0;
  int i2 = 0;
  if (wholeInt(v1, enums, i1) && wholeInt(v2, enums, i2) && i1 == i2) {
    return true;
  }
  double d1 = 0;
  double d2 = 0;
  return wholeDouble(v1, enums, d1) && wholeDouble(v2, enums, d2) &&
         std::abs(d1 - d2) <= static_cast<double>(FLT_EPSILON);
}

}  // namespace details

namespace detail {

SwitchBase::SwitchBase(const std::string& name, const NodeConfig& config, size_t num_cases)
    : ControlNode(name, config), num_cases_(num_cases) {}

PortsList SwitchBase::makePorts(size_t num_cases) {
  PortsList ports;
  ports.insert(InputPort<std::string>("variable"));
  for (size_t i = 1; i <= num_cases; i++) {
    ports.insert(InputPort<std::string>("case_" + std::to_string(i)));
  }
  return ports;
}

void SwitchBase::halt() {
  running_child_ = -1;
  ControlNode::halt();
}

NodeStatus SwitchBase::tick() {
  if (childrenCount() != num_cases_ + 1) {
    throw LogicError("Wrong number of children in SwitchNode; must be (num_cases + default)");
  }
  size_t match_index = num_cases_;  // default branch
  StringView unused;
  if (detail::NodeConfigAccess::portText(*this, "variable", true, unused) &&
      getInput("variable", variable_)) {
    const ScriptingEnumsRegistry* enums = detail::NodeConfigAccess::enums(*this).get();
    for (size_t index = 0; index < num_cases_; index++) {
      // Port names are formatted on the stack: no allocation per tick. A case
      // the XML leaves out is skipped before its read builds an error text.
      char port_name[32];
      const int length = std::snprintf(port_name, sizeof(port_name), "case_%zu", index + 1);
      const StringView port(port_name, size_t(length));
      if (detail::NodeConfigAccess::portText(*this, port, true, unused) &&
          getInput(port, case_value_) &&
          details::CheckStringEquality(variable_, case_value_, enums)) {
        match_index = index;
        break;
      }
    }
  }
  if (running_child_ != -1 && static_cast<size_t>(running_child_) != match_index) {
    haltChild(size_t(running_child_));
  }
  const NodeStatus result = detail::InlineTick::run(*children_nodes_[match_index]);
  if (result == NodeStatus::SKIPPED) {
    running_child_ = -1;
    return NodeStatus::SKIPPED;
  }
  if (result == NodeStatus::RUNNING) {
    running_child_ = static_cast<int>(match_index);
    return NodeStatus::RUNNING;
  }
  resetChildren();
  running_child_ = -1;
  return result;
}

}  // namespace detail

}  // namespace BT
