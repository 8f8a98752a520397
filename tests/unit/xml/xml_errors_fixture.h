// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Helpers and the fixture of the XML error tests, shared by errors_test.cpp,
// subtree_errors_test.cpp and creation_warnings_test.cpp: all of them add
// tests to the test suite XmlErrors.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <functional>
#include <string>
#include <typeinfo>

#include "behaviortree_cpp/bt_factory.h"
#include "test_nodes.h"

namespace canopy_test {

/// The what() of the exception of class E thrown by `f`; records a failure
/// when nothing or something else is thrown.
template <typename E>
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected " << typeid(E).name() << ", got " << typeid(e).name()
                  << ": " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected " << typeid(E).name() << ", nothing was thrown";
  return {};
}

inline ::testing::AssertionResult has(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "[" << part << "] not found in [" << text << "]";
}

inline ::testing::AssertionResult startsWith(const std::string& text,
                                             const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "[" << text << "] does not start with [" << prefix << "]";
}

class TypedPorts : public BT::SyncActionNode {
 public:
  TypedPorts(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("target"), BT::InputPort<double>("speed"),
            BT::InputPort<std::string>("label")};
  }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class IntOut : public BT::SyncActionNode {
 public:
  IntOut(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<int>("out")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class DoubleIn : public BT::SyncActionNode {
 public:
  DoubleIn(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<double>("in")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class StringOut : public BT::SyncActionNode {
 public:
  StringOut(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::OutputPort<std::string>("out")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

class IntIn : public BT::SyncActionNode {
 public:
  IntIn(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("in")}; }
  BT::NodeStatus tick() override { return BT::NodeStatus::SUCCESS; }
};

/// Declares a required input without default and records getInput's result.
class NeedsInput : public BT::SyncActionNode {
 public:
  NeedsInput(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::InputPort<int>("needed")}; }
  BT::NodeStatus tick() override {
    auto res = getInput<int>("needed");
    error = res ? std::string() : res.error();
    return res ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
  }
  std::string error;
};

class XmlErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    canopy_test::registerTestNodes(factory);
    factory.registerNodeType<TypedPorts>("TypedPorts");
    factory.registerNodeType<IntOut>("IntOut");
    factory.registerNodeType<DoubleIn>("DoubleIn");
    factory.registerNodeType<StringOut>("StringOut");
    factory.registerNodeType<IntIn>("IntIn");
    factory.registerNodeType<NeedsInput>("NeedsInput");
  }
  std::function<void()> create(const std::string& xml) {
    return [this, xml] { (void)factory.createTreeFromText(xml); };
  }
  BT::BehaviorTreeFactory factory;
};

}  // namespace canopy_test
