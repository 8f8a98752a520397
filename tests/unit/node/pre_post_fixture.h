// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The fixture of the pre/post-condition tests (spec 11), shared by
// pre_conditions_test.cpp, post_conditions_test.cpp and script_nodes_test.cpp:
// all of them add tests to the test suite PrePost.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <typeinfo>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

namespace canopy_test {

/// Ticks its only child twice per tick without resetting it in between, so the
/// second tick reaches a child whose status is still SUCCESS/FAILURE.
class TickTwice : public BT::ControlNode {
 public:
  TickTwice(const std::string& name, const BT::NodeConfig& config)
      : BT::ControlNode(name, config) {}
  static BT::PortsList providedPorts() { return {}; }

 private:
  BT::NodeStatus tick() override {
    setStatus(BT::NodeStatus::RUNNING);
    children_nodes_[0]->executeTick();
    const BT::NodeStatus second = children_nodes_[0]->executeTick();
    resetChildren();
    return second;
  }
};

/// Registers the test nodes and TickTwice; build() creates mainTree(body, extra)
/// on bb_, has()/log() read bb_, tickError() returns the error of tickOnce().
class PrePost : public ::testing::Test {
 protected:
  PrePost() {
    canopy_test::registerTestNodes(factory_);
    factory_.registerNodeType<TickTwice>("TickTwice");
  }

  BT::Tree build(const std::string& body, const std::string& extra = {}) {
    return factory_.createTreeFromText(mainTree(body, extra), bb_);
  }
  bool has(const std::string& key) const { return bb_->getEntry(key) != nullptr; }
  std::string log() const { return bb_->get<std::string>("log"); }

  /// The what() of the NodeExecutionError thrown by tree.tickOnce(), or a failure note.
  static std::string tickError(BT::Tree& tree) {
    try {
      tree.tickOnce();
    } catch (const BT::NodeExecutionError& err) {
      return err.what();
    } catch (const std::exception& err) {
      return std::string("not a NodeExecutionError (") + BT::demangle(typeid(err)) +
             "): " + err.what();
    }
    return "no exception";
  }

  BT::BehaviorTreeFactory factory_;
  BT::Blackboard::Ptr bb_ = BT::Blackboard::create();
};

/// The reason of a NodeExecutionError for a script result that is not a bool.
const char* const kNotBool = "Implicit casting to bool is not allowed";

}  // namespace canopy_test
