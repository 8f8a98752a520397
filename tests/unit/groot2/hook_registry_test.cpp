// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The publisher's hook registry (src/groot2/hook_registry.h) driven directly,
// so that a request can be made to arrive at an exact point of a tick's stop:
// the announcement callback is the registry's own seam, where the tick thread
// holds no lock and a real client's request may land.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>

#include "behaviortree_cpp/bt_factory.h"
#include "groot2/hook_registry.h"

using BT::NodeStatus;
using BT::detail::HookMode;
using BT::detail::HookPosition;
using BT::detail::HookRegistry;

namespace {

// A registry whose only node is `node`, announcing stops through `announce`.
std::shared_ptr<HookRegistry> registryFor(BT::TreeNode& node,
                                          HookRegistry::Announce announce) {
  const uint16_t uid = node.UID();
  return std::make_shared<HookRegistry>(
      [&node, uid](uint16_t id, const std::function<void(BT::TreeNode&)>& action) {
        if (id != uid) {
          return false;
        }
        action(node);
        return true;
      },
      std::move(announce));
}

// A tree of one AlwaysSuccess: the node the registry serves.
BT::Tree oneNodeTree() {
  BT::BehaviorTreeFactory factory;
  return factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree></root>)");
}

nlohmann::json hookRequest(uint16_t uid, HookMode mode, const char* status) {
  return {{"uid", uid},       {"position", 0},     {"mode", static_cast<int>(mode)},
          {"enabled", true}, {"once", false},     {"desired_status", status}};
}

// A stop at a breakpoint released by an `I` that turns it into a replace hook
// while the stop is being announced uses the release itself: the next stop,
// once the hook is a breakpoint again, waits for its own `U` (12 §9.4, §9.6).
TEST(HookRegistry, ReleaseGivenDuringTheAnnouncementIsNotKeptForTheNextStop) {
  BT::Tree tree = oneNodeTree();
  BT::TreeNode& node = *tree.rootNode();
  const uint16_t uid = node.UID();

  std::shared_ptr<HookRegistry> registry;
  int announcements = 0;
  registry = registryFor(node, [&](uint16_t) {
    if (++announcements == 1) {
      registry->insert(hookRequest(uid, HookMode::REPLACE, "FAILURE"));
    }
    return true;
  });

  registry->insert(hookRequest(uid, HookMode::BREAKPOINT, "SUCCESS"));
  EXPECT_EQ(registry->run(HookPosition::PRE, uid, node), NodeStatus::FAILURE);

  registry->insert(hookRequest(uid, HookMode::BREAKPOINT, "SUCCESS"));
  auto second_stop = std::async(std::launch::async, [&] {
    return registry->run(HookPosition::PRE, uid, node);
  });
  // Without the fix the stop returns at once; with it, it waits for the `U`
  // below (the wait can only make a correct registry look correct).
  EXPECT_EQ(second_stop.wait_for(std::chrono::milliseconds(200)),
            std::future_status::timeout);
  registry->unlock({{"uid", uid},
                    {"position", 0},
                    {"desired_status", "SUCCESS"},
                    {"remove_when_done", false}});
  EXPECT_EQ(second_stop.get(), NodeStatus::SUCCESS);
  EXPECT_EQ(announcements, 2);
  registry->close();
}

// The heartbeat's question is asked under the registry's lock and its answer
// is what counts: an `I` that stored its request time after the heartbeat's
// own check (so "alive" now) keeps its hook enabled; "gone" disables it, and
// "alive" again restores what the loss disabled.
TEST(HookRegistry, ClientAliveIsDecidedByTheAnswerGivenUnderTheLock) {
  BT::Tree tree = oneNodeTree();
  BT::TreeNode& node = *tree.rootNode();
  const uint16_t uid = node.UID();
  auto registry = registryFor(node, [](uint16_t) { return true; });
  registry->insert(hookRequest(uid, HookMode::REPLACE, "FAILURE"));
  const auto enabled = [&] { return registry->dump().at(0).at("enabled").get<bool>(); };

  int asked = 0;
  EXPECT_TRUE(registry->setClientAlive([&] { return ++asked, true; }));
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(enabled());
  EXPECT_EQ(registry->run(HookPosition::PRE, uid, node), NodeStatus::FAILURE);

  EXPECT_FALSE(registry->setClientAlive([] { return false; }));
  EXPECT_FALSE(enabled());
  EXPECT_EQ(registry->run(HookPosition::PRE, uid, node), NodeStatus::SKIPPED);

  EXPECT_TRUE(registry->setClientAlive([] { return true; }));
  EXPECT_TRUE(enabled());
  registry->close();
}

// The one node of a tree served by two registries, as by two publishers.
struct TwoRegistries {
  BT::Tree tree = oneNodeTree();
  BT::TreeNode& node = *tree.rootNode();
  uint16_t uid = node.UID();
  std::shared_ptr<HookRegistry> first = registryFor(node, [](uint16_t) { return true; });
  std::shared_ptr<HookRegistry> second = registryFor(node, [](uint16_t) { return true; });
};

// A node has one pre-tick slot. Two registries (two publishers on one tree)
// take turns in it: the later insert wins, and the earlier registry going
// away must not clear the later one's hook, nor a callback the user set.
TEST(HookRegistry, RemovingAHookLeavesACallbackSomeoneElseInstalled) {
  TwoRegistries two;
  auto& [tree, node, uid, first, second] = two;

  first->insert(hookRequest(uid, HookMode::REPLACE, "SUCCESS"));
  second->insert(hookRequest(uid, HookMode::REPLACE, "FAILURE"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  first->close();  // what destroying the first publisher does
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  second->remove({{"uid", uid}, {"position", 0}});
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);

  second->insert(hookRequest(uid, HookMode::REPLACE, "FAILURE"));
  int user_calls = 0;
  node.setPreTickFunction([&](BT::TreeNode&) {
    ++user_calls;
    return NodeStatus::FAILURE;
  });
  second->close();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(user_calls, 1);
}

// The same for the post-tick slot, and an `I` for a hook the registry has
// whose slot was taken since takes it back (the latest to set it wins).
TEST(HookRegistry, AnInsertForAHookWhoseSlotWasTakenTakesItBack) {
  TwoRegistries two;
  auto& [tree, node, uid, first, second] = two;
  auto post_hook = [uid = uid](const char* status) {  // (C++17 captures no binding)
    auto request = hookRequest(uid, HookMode::REPLACE, status);
    request["position"] = 1;
    return request;
  };

  first->insert(post_hook("FAILURE"));
  second->insert(post_hook("SUCCESS"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  first->insert(post_hook("FAILURE"));  // known to `first`: an update, and the slot again
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  second->close();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  first->remove({{"uid", uid}, {"position", 1}});
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  first->close();
}

}  // namespace
