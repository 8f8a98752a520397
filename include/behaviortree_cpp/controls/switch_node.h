// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

#include "behaviortree_cpp/control_node.h"

namespace BT {

namespace details {
/// True if a and b are equal as text, as integers (scripting enum names count
/// as their value) or as doubles within FLT_EPSILON.
bool CheckStringEquality(const std::string& v1, const std::string& v2,
                         const ScriptingEnumsRegistry* enums);
}  // namespace details

namespace detail {
/// The tick of SwitchNode<N>, shared by every N.
class SwitchBase : public ControlNode {
 public:
  SwitchBase(const std::string& name, const NodeConfig& config, size_t num_cases);
  void halt() override;

 protected:
  static PortsList makePorts(size_t num_cases);

 private:
  NodeStatus tick() override;

  size_t num_cases_;
  int running_child_ = -1;
  // Kept across ticks, so that reading long texts reuses their capacity.
  std::string variable_;
  std::string case_value_;
};
}  // namespace detail

/// SwitchN: N cases and a default (the last child). Ticks the child of the
/// first case whose value equals `variable`, or the default.
///
/// | event | returns | resets |
/// |---|---|---|
/// | selected child RUNNING | RUNNING | the previously running child, if another |
/// | selected child SKIPPED | SKIPPED | – |
/// | selected child completed | its result | all children |
template <size_t NUM_CASES>
class SwitchNode : public detail::SwitchBase {
 public:
  SwitchNode(const std::string& name, const NodeConfig& config)
      : detail::SwitchBase(name, config, NUM_CASES) {}
  ~SwitchNode() override = default;

  static PortsList providedPorts() { return makePorts(NUM_CASES); }
};

}  // namespace BT
