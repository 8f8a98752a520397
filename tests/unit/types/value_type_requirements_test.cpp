// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// What a value type must provide to live on a blackboard and pass through
// ports: copy construction, as in 4.x. A type without a default constructor
// or without a copy assignment (a class built from its data, a struct with a
// const member, one declaring its copy and move constructors only) must
// compile and work through Any::cast/tryCast, Blackboard::set/get<T>(key),
// getAnyLocked and output ports; these did not compile (Any::cast and
// Blackboard::get default-constructed the result, then assigned it).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"

namespace {

using BT::NodeStatus;

// No default constructor.
class Trajectory {
 public:
  explicit Trajectory(std::vector<double> points) : points_(std::move(points)) {}
  const std::vector<double>& points() const { return points_; }

 private:
  std::vector<double> points_;
};

// A const member: no copy assignment.
struct Goal {
  const std::string frame;
  double x;
};

// Copy and move constructors declared, assignments deleted.
struct Handle {
  explicit Handle(int id) : id(id) {}
  Handle(const Handle&) = default;
  Handle(Handle&&) = default;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  int id;
};

class Plan : public BT::SyncActionNode {
 public:
  Plan(const std::string& name, const BT::NodeConfig& config)
      : BT::SyncActionNode(name, config) {}
  static BT::PortsList providedPorts() {
    return {BT::OutputPort<Trajectory>("trajectory"), BT::OutputPort<Goal>("goal")};
  }
  NodeStatus tick() override {
    setOutput("trajectory", Trajectory({1.0, 2.0, 3.0}));
    setOutput("goal", Goal{"map", 4.5});
    return NodeStatus::SUCCESS;
  }
};

}  // namespace

TEST(ValueTypeRequirements, AnyCopiesOutATypeWithoutDefaultConstructorOrAssignment) {
  const BT::Any trajectory(Trajectory({1.0, 2.0}));
  EXPECT_EQ(trajectory.cast<Trajectory>().points(), (std::vector<double>{1.0, 2.0}));
  const auto tried = trajectory.tryCast<Trajectory>();
  ASSERT_TRUE(tried) << tried.error();
  EXPECT_EQ(tried->points().size(), 2u);

  const BT::Any goal(Goal{"odom", 2.0});
  EXPECT_EQ(goal.cast<Goal>().frame, "odom");
  const BT::Any handle(Handle(7));
  EXPECT_EQ(handle.cast<Handle>().id, 7);

  // A const type reads as the type (it did not compile).
  EXPECT_EQ(BT::Any(std::string("text")).cast<const std::string>(), "text");
  EXPECT_EQ(goal.cast<const Goal>().frame, "odom");
  EXPECT_EQ(BT::Any(5).cast<const int>(), 5);
  const auto text = BT::Any(std::string("text")).tryCast<const std::string>();
  ASSERT_TRUE(text) << text.error();
  EXPECT_EQ(*text, "text");

  // A different stored type is still an error, with the cast's message.
  EXPECT_FALSE(BT::Any(3).tryCast<Trajectory>());
  EXPECT_THROW((void)goal.cast<Handle>(), std::runtime_error);
  EXPECT_THROW((void)BT::Any().cast<Goal>(), std::runtime_error);
}

TEST(ValueTypeRequirements, BlackboardStoresAndReturnsThem) {
  auto blackboard = BT::Blackboard::create();
  blackboard->set("goal", Goal{"map", 1.0});
  blackboard->set("handle", Handle(3));
  EXPECT_EQ(blackboard->get<Goal>("goal").frame, "map");
  EXPECT_DOUBLE_EQ(blackboard->get<Goal>("goal").x, 1.0);
  EXPECT_EQ(blackboard->get<Handle>("handle").id, 3);
  blackboard->set("handle", Handle(4));  // a new value replaces the old one
  EXPECT_EQ(blackboard->get<Handle>("handle").id, 4);
  {
    auto locked = blackboard->getAnyLocked("goal");
    ASSERT_TRUE(locked);
    EXPECT_EQ(locked->cast<Goal>().frame, "map");
  }
  blackboard->set("text", std::string("hello"));
  EXPECT_EQ(blackboard->get<const std::string>("text"), "hello");
  EXPECT_EQ(blackboard->get<const Goal>("goal").frame, "map");
  EXPECT_THROW((void)blackboard->get<Handle>("goal"), std::runtime_error);
  EXPECT_THROW((void)blackboard->get<Goal>("missing"), BT::RuntimeError);
}

TEST(ValueTypeRequirements, OutputPortsWriteThem) {
  BT::BehaviorTreeFactory factory;
  factory.registerNodeType<Plan>("Plan");
  auto tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4">
      <BehaviorTree ID="Main">
        <Plan trajectory="{trajectory}" goal="{goal}"/>
      </BehaviorTree>
    </root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  const auto blackboard = tree.rootBlackboard();
  EXPECT_EQ(blackboard->get<Trajectory>("trajectory").points(),
            (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(blackboard->get<Goal>("goal").frame, "map");
}
