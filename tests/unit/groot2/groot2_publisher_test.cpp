// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Groot2Publisher played by a real ZeroMQ client: the tree, statuses and
// blackboards it serves, breakpoints and fault injection, the hook requests,
// the transition recorder and the heartbeat (docs/formats/groot2.md).
#include <gtest/gtest.h>

#include <cstring>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "groot2_client.h"

using BT::NodeStatus;
using canopy_test::AsyncAction;
using canopy_test::findNode;
using canopy_test::mainTree;
using canopy_test::SyncAction;
using canopy_test::TestCondition;
using namespace groot2_test;

namespace {

// UIDs in creation order: Sequence 1, first 2, SubTree child 3 (Sequence 4,
// inner 5), wait 6. The status buffer lists the main tree's nodes first:
// 1, 2, 3, 6, then the subtree's: 4, 5.
const std::string kStatusTree = mainTree(R"(
  <Sequence>
    <SyncAction name="first"/>
    <SubTree ID="Sub" name="child"/>
    <AsyncAction name="wait"/>
  </Sequence>)",
                                         R"(
<BehaviorTree ID="Sub">
  <Sequence>
    <SyncAction name="inner"/>
  </Sequence>
</BehaviorTree>
)");

const std::string kThreeActions = mainTree(R"(
  <Sequence>
    <SyncAction name="before"/>
    <SyncAction name="target"/>
    <SyncAction name="after"/>
  </Sequence>)");

const std::string kFallback = mainTree(R"(
  <Fallback>
    <SyncAction name="primary"/>
    <SyncAction name="backup"/>
  </Fallback>)");

std::string uidJson(uint16_t uid, int position) {
  return "{\"uid\":" + std::to_string(uid) + ",\"position\":" + std::to_string(position) +
         "}";
}

std::string unlockJson(uint16_t uid, const std::string& status,
                       bool remove_when_done = false) {
  return "{\"uid\":" + std::to_string(uid) + ",\"desired_status\":\"" + status +
         "\",\"position\":0,\"remove_when_done\":" +
         (remove_when_done ? "true" : "false") + "}";
}

/// (uid, status code) of each node, in buffer order.
std::vector<std::pair<uint16_t, int>> decodeStatus(const std::string& buffer) {
  std::vector<std::pair<uint16_t, int>> out;
  for (size_t i = 0; i + 2 < buffer.size(); i += 3) {
    out.emplace_back(uint16_t(byteAt(buffer, i) | byteAt(buffer, i + 1) << 8),
                     int(byteAt(buffer, i + 2)));
  }
  return out;
}

std::map<uint16_t, int> statusByUid(const std::string& buffer) {
  std::map<uint16_t, int> out;
  for (const auto& [uid, code] : decodeStatus(buffer)) {
    out[uid] = code;
  }
  return out;
}

class Groot2Publisher : public Groot2Fixture {
 protected:
  std::map<uint16_t, int> status() {
    const Parts body = ok('S');
    return body.size() == 1 ? statusByUid(body[0]) : std::map<uint16_t, int>{};
  }

  /// Waits for the `N` notification of `uid` (skipping any other).
  void expectBreakpointReached(Subscriber& sub, uint16_t uid) {
    const auto deadline = std::chrono::steady_clock::now() + milliseconds(5000);
    while (std::chrono::steady_clock::now() < deadline) {
      const auto message = sub.receive(milliseconds(50));
      if (!message) {
        continue;
      }
      ASSERT_EQ(message->size(), 2u);
      const std::string& header = (*message)[0];
      ASSERT_EQ(header.size(), 6u);
      EXPECT_EQ(byteAt(header, 0), 2);
      EXPECT_EQ(header[1], 'N');
      if ((*message)[1] == std::to_string(uid)) {
        return;
      }
    }
    FAIL() << "no breakpoint notification for node " << uid;
  }

  /// Inserts a PRE breakpoint on `target`, starts a tick on another thread
  /// and waits until it is blocked there.
  void blockAtBreakpoint(Subscriber& sub, const std::string& target) {
    ASSERT_NO_FATAL_FAILURE(syncSubscriber(sub, uidOf("before")));
    for (const char* name : {"before", "target", "after"}) {
      findNode<SyncAction>(tree, name)->ticks = 0;
    }
    // Subscribed before the tick thread starts (a Signal is not thread-safe).
    target_subscription =
        findNode<SyncAction>(tree, target)
            ->subscribeToStatusChange(
                [this](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
                  target_statuses.push_back(now);
                });
    ok('I', hookJson(uidOf(target), kPre, kBreakpoint, "SKIPPED"));
    ticker = std::make_unique<TickThread>(tree);
    ASSERT_NO_FATAL_FAILURE(expectBreakpointReached(sub, uidOf(target)));
  }

  // Statuses of the breakpoint's node from the tick thread: read them after
  // it finished.
  std::vector<NodeStatus> target_statuses;
  BT::TreeNode::StatusChangeSubscriber target_subscription;
};

}  // namespace

//---------------------------------------------------------------- T, S, B

TEST_F(Groot2Publisher, FullTree_ReplyHeaderEchoesRequestAndCarriesUuidThenXml) {
  load(kStatusTree);
  const uint32_t id = 0xDEADBEEF;
  const Parts reply = client->send({requestHeader('T', id)});
  ASSERT_EQ(reply.size(), 2u);
  const std::string& header = reply[0];
  ASSERT_EQ(header.size(), 22u);
  EXPECT_EQ(byteAt(header, 0), 2);
  EXPECT_EQ(header[1], 'T');
  EXPECT_EQ(byteAt(header, 2), 0xEF);  // unique id, little endian
  EXPECT_EQ(byteAt(header, 3), 0xBE);
  EXPECT_EQ(byteAt(header, 4), 0xAD);
  EXPECT_EQ(byteAt(header, 5), 0xDE);
  const std::string uuid = header.substr(6);
  EXPECT_EQ(byteAt(uuid, 6) & 0xF0, 0x40);  // RFC 4122 version 4
  EXPECT_EQ(byteAt(uuid, 8) & 0xC0, 0x80);  // variant

  const std::string& xml = reply[1];
  EXPECT_NE(xml.find("<BehaviorTree ID=\"Main\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<BehaviorTree ID=\"Sub\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("_uid=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("_uid=\"6\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("_fullpath="), std::string::npos) << xml;

  // Same tree UUID on every reply of this publisher, whatever the request.
  const Parts status = client->request('S');
  ASSERT_EQ(status.size(), 2u);
  EXPECT_EQ(status[0].substr(6), uuid);
  EXPECT_EQ(status[0][1], 'S');
  EXPECT_EQ(readU32(status[0], 2), client->lastId());
  const Parts again = client->request('T');
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0].substr(6), uuid);
  EXPECT_EQ(again[1], xml);

  // Another publisher instance gets another UUID.
  client.reset();
  publisher.reset();
  publisher = startPublisher(tree, port);
  client = std::make_unique<Client>(port);
  const Parts other = client->request('T');
  ASSERT_EQ(other.size(), 2u);
  EXPECT_NE(other[0].substr(6), uuid);
}

TEST_F(Groot2Publisher, Status_ThreeBytesPerNodeInSubtreeOrderAndUpdatedByTicks) {
  load(kStatusTree);
  const Parts initial = ok('S');
  ASSERT_EQ(initial.size(), 1u);
  ASSERT_EQ(initial[0].size(), 3u * 6u);
  const std::vector<std::pair<uint16_t, int>> never_ran{{1, 0}, {2, 0}, {3, 0},
                                                        {6, 0}, {4, 0}, {5, 0}};
  EXPECT_EQ(decodeStatus(initial[0]), never_ran);
  // The same order as the tree's subtrees and their node lists.
  std::vector<uint16_t> expected_order;
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      expected_order.push_back(node->UID());
    }
  }
  std::vector<uint16_t> order;
  for (const auto& entry : decodeStatus(initial[0])) {
    order.push_back(entry.first);
  }
  EXPECT_EQ(order, expected_order);

  // UID 1 is 01 00 (little endian).
  EXPECT_EQ(byteAt(initial[0], 0), 1);
  EXPECT_EQ(byteAt(initial[0], 1), 0);

  auto* wait = findNode<AsyncAction>(tree, "wait");
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  // Sequence RUNNING; first SUCCESS; the subtree finished (its nodes were
  // reset: idle after SUCCESS); wait RUNNING.
  const std::map<uint16_t, int> running{{1, 1}, {2, 2}, {3, 2}, {4, 12}, {5, 12}, {6, 1}};
  EXPECT_EQ(status(), running);

  wait->result = NodeStatus::SUCCESS;
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // Everything reset to IDLE after SUCCESS.
  const std::map<uint16_t, int> finished{{1, 12}, {2, 12}, {3, 12},
                                         {4, 12}, {5, 12}, {6, 12}};
  EXPECT_EQ(status(), finished);

  // Halting a RUNNING node gives 11 (idle after RUNNING).
  wait->result = NodeStatus::RUNNING;
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(status()[6], 1);
  tree.haltTree();
  const auto halted = status();
  EXPECT_EQ(halted.at(6), 11);
  EXPECT_EQ(halted.at(1), 11);

  // A FAILURE, once the Sequence reset its children: 13.
  auto* first = findNode<SyncAction>(tree, "first");
  first->result = NodeStatus::FAILURE;
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  const auto failed = status();
  EXPECT_EQ(failed.at(1), 13);
  EXPECT_EQ(failed.at(2), 13);
}

TEST_F(Groot2Publisher, Status_UidsAbove255_LittleEndian) {
  std::string children;
  for (int i = 0; i < 300; i++) {
    children += "<AlwaysSuccess/>";
  }
  load(mainTree("<Sequence>" + children + "</Sequence>"));
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  const Parts body = ok('S');
  ASSERT_EQ(body.size(), 1u);
  ASSERT_EQ(body[0].size(), 3u * 301u);
  // UID 300 = 0x012C, the 300th entry; idle after SUCCESS.
  EXPECT_EQ(byteAt(body[0], 299 * 3), 0x2C);
  EXPECT_EQ(byteAt(body[0], 299 * 3 + 1), 0x01);
  EXPECT_EQ(byteAt(body[0], 299 * 3 + 2), 12);
  const auto codes = statusByUid(body[0]);
  EXPECT_EQ(codes.size(), 301u);
  EXPECT_EQ(codes.rbegin()->first, 301);
}

TEST_F(Groot2Publisher, Status_PolledWhileAnotherThreadTicks_SeesRunningThenDone) {
  load(kStatusTree);
  auto* wait = findNode<AsyncAction>(tree, "wait");
  std::atomic<bool> finish{false};
  std::thread ticking([&] {
    while (!finish) {
      tree.tickExactlyOnce();
      std::this_thread::sleep_for(milliseconds(1));
    }
  });
  EXPECT_TRUE(waitUntil([&] {
    const auto codes = status();
    return codes.count(6) && codes.at(6) == 1 && codes.at(1) == 1;
  }));
  finish = true;
  ticking.join();
  wait->result = NodeStatus::SUCCESS;
  tree.tickExactlyOnce();
  EXPECT_EQ(status().at(6), 12);
}

TEST_F(Groot2Publisher, Blackboard_MsgpackOfRequestedSubtreesPlusRoot) {
  load(mainTree(R"(
  <Sequence>
    <Script code="a:=1; b:=2; msg:='x &lt; y'"/>
    <SubTree ID="Sub" name="child"/>
  </Sequence>)",
                R"(
<BehaviorTree ID="Sub">
  <Script code="local:=42; text:='hi'"/>
</BehaviorTree>
)"));
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);

  const Parts body = ok('B', "Main;child;nonexistent");
  ASSERT_EQ(body.size(), 1u);
  const auto doc = nlohmann::json::from_msgpack(body[0]);
  ASSERT_TRUE(doc.is_object()) << doc.dump();
  std::set<std::string> keys;
  for (const auto& item : doc.items()) {
    keys.insert(item.key());
  }
  EXPECT_EQ(keys, (std::set<std::string>{"Main", "ROOT", "child"})) << doc.dump();
  EXPECT_EQ(doc["Main"]["a"], 1) << doc.dump();
  EXPECT_EQ(doc["Main"]["b"], 2);
  EXPECT_EQ(doc["Main"]["msg"], "x < y");
  EXPECT_EQ(doc["child"]["local"], 42) << doc.dump();
  EXPECT_EQ(doc["child"]["text"], "hi");
  // The subtree's root blackboard is the main tree's.
  EXPECT_EQ(doc["ROOT"], doc["Main"]);

  // Only the main tree: no ROOT (it is its own root).
  const Parts main_only = ok('B', "Main");
  ASSERT_EQ(main_only.size(), 1u);
  const auto main_doc = nlohmann::json::from_msgpack(main_only[0]);
  EXPECT_EQ(main_doc.size(), 1u) << main_doc.dump();
  EXPECT_TRUE(main_doc.contains("Main"));

  // Unknown names only: MessagePack nil.
  const Parts none = ok('B', "nonexistent;other");
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0], std::string(1, '\xC0'));
}

TEST_F(Groot2Publisher, Blackboard_TreeWithExternalParent_ParentExportedAsRoot) {
  auto outer = BT::Blackboard::create();
  outer->set("global", 7);
  tree = factory.createTreeFromText(mainTree(R"(<Script code="x:=5"/>)"),
                                    BT::Blackboard::create(outer));
  publisher = startPublisher(tree, port);
  client = std::make_unique<Client>(port);
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  const Parts body = ok('B', "Main");
  ASSERT_EQ(body.size(), 1u);
  const auto doc = nlohmann::json::from_msgpack(body[0]);
  EXPECT_EQ(doc, nlohmann::json::parse(R"({"Main":{"x":5},"ROOT":{"global":7}})"))
      << doc.dump();
}

//---------------------------------------------------------------- breakpoints

TEST_F(Groot2Publisher, Breakpoint_BlocksTickUntilUnlockedWithSuccess_NodeNotTicked) {
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  auto* before = findNode<SyncAction>(tree, "before");
  auto* target = findNode<SyncAction>(tree, "target");
  auto* after = findNode<SyncAction>(tree, "after");

  // Blocked in the PRE hook: the target did not run, nor the node after it.
  std::this_thread::sleep_for(milliseconds(30));
  EXPECT_FALSE(ticker->done());
  EXPECT_EQ(target->ticks, 0);
  EXPECT_EQ(after->ticks, 0);
  // The server keeps serving while the tick thread waits.
  const auto blocked = status();
  EXPECT_EQ(blocked.at(1), 1);  // the Sequence is RUNNING
  EXPECT_EQ(blocked.at(2), 2);  // before: SUCCESS
  EXPECT_FALSE(ticker->done());

  ok('U', unlockJson(uidOf("target"), "SUCCESS"));
  ASSERT_TRUE(ticker->waitDone());
  ticker->join();
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);
  EXPECT_EQ(before->ticks, 1);
  EXPECT_EQ(target->ticks, 0);  // the breakpoint decided its result
  EXPECT_EQ(after->ticks, 1);
  ASSERT_FALSE(target_statuses.empty());
  EXPECT_EQ(target_statuses.front(), NodeStatus::SUCCESS);

  // The hook stays, with the status of the unlock.
  const Parts hooks = ok('D');
  ASSERT_EQ(hooks.size(), 1u);
  const auto dump = nlohmann::json::parse(hooks[0]);
  ASSERT_EQ(dump.size(), 1u);
  EXPECT_EQ(dump[0]["desired_status"], "SUCCESS");
  EXPECT_EQ(dump[0]["mode"], kBreakpoint);
}

TEST_F(Groot2Publisher, Breakpoint_UnlockedWithFailure_SequenceFails) {
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  ok('U', unlockJson(uidOf("target"), "FAILURE", true));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 0);
  EXPECT_EQ(findNode<SyncAction>(tree, "after")->ticks, 0);
  // remove_when_done: the hook is gone after it fired.
  EXPECT_EQ(ok('D'), Parts{"[]"});
}

TEST_F(Groot2Publisher, Breakpoint_UnlockedWithOtherStatus_NodeTicksNormally) {
  load(kThreeActions);
  Subscriber sub(port);
  auto* target = findNode<SyncAction>(tree, "target");
  target->result = NodeStatus::FAILURE;
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  ok('U', unlockJson(uidOf("target"), "IDLE"));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::FAILURE);
  EXPECT_EQ(target->ticks, 1);
}

TEST_F(Groot2Publisher, Breakpoint_ChangedToReplace_ReleasedWithItsStatus) {
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  ok('I', hookJson(uidOf("target"), kPre, kReplace, "FAILURE"));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 0);
}

TEST_F(Groot2Publisher, Breakpoint_DisabledByInsertWhileBlocked_NodeTicksNormally) {
  // 12 §9.6: a breakpoint blocks until it is marked ready or disabled. An `I`
  // that disables it (its other fields unchanged) must wake the tick thread;
  // it stayed stopped until some other request happened to notify.
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  std::this_thread::sleep_for(milliseconds(30));  // the tick thread is waiting
  ok('I', hookJson(uidOf("target"), kPre, kBreakpoint, "SKIPPED", false, false));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 1);
}

TEST_F(Groot2Publisher, Breakpoint_ChangedToReplaceAndBackWhileNotBlocked_StillStops) {
  // 12 §9.4: changing a breakpoint to REPLACE releases it only if a tick is
  // stopped there. A release kept for later let the next stop pass.
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(syncSubscriber(sub, uidOf("before")));
  findNode<SyncAction>(tree, "target")->ticks = 0;  // syncSubscriber ticked the tree
  const uint16_t target = uidOf("target");
  ok('I', hookJson(target, kPre, kBreakpoint, "SKIPPED"));
  ok('I', hookJson(target, kPre, kReplace, "FAILURE"));
  ok('I', hookJson(target, kPre, kBreakpoint, "SKIPPED"));
  ticker = std::make_unique<TickThread>(tree);
  ASSERT_NO_FATAL_FAILURE(expectBreakpointReached(sub, target));
  std::this_thread::sleep_for(milliseconds(30));
  EXPECT_FALSE(ticker->done());
  ok('U', unlockJson(target, "SUCCESS"));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 0);
}

TEST_F(Groot2Publisher, Breakpoint_RemovedWhileBlocked_NodeTicksNormally) {
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  ok('R', uidJson(uidOf("target"), kPre));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 1);
  EXPECT_EQ(ok('D'), Parts{"[]"});
}

// Tree::requestHalt() from another thread while a tick is stopped at a
// breakpoint: the stop is released (it waited for the client, and the halt
// for the tick), the node ticks as without the hook, a later breakpoint of
// the same tick lets it pass, and the next root tick takes the halt.
TEST_F(Groot2Publisher, Breakpoint_RequestHaltReleasesItAndTheRestOfTheTick) {
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  ok('I', hookJson(uidOf("after"), kPre, kBreakpoint, "SKIPPED"));
  std::this_thread::sleep_for(milliseconds(30));
  EXPECT_FALSE(ticker->done());
  tree.requestHalt();
  ASSERT_TRUE(ticker->waitDone(milliseconds(2000)));
  ticker->join();
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "after")->ticks, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::IDLE);  // the halt, taken
  EXPECT_EQ(findNode<SyncAction>(tree, "before")->ticks, 1);
  // Both hooks stay, and stop the tick again once the halt is taken.
  EXPECT_EQ(nlohmann::json::parse(ok('D').at(0)).size(), 2u);
}

TEST_F(Groot2Publisher, Breakpoint_PublisherDestroyedWhileBlocked_ReleasesTickThread) {
  load(kThreeActions);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  EXPECT_FALSE(ticker->done());
  client.reset();
  finishWithin(milliseconds(5000), "~Groot2Publisher", [this] { publisher.reset(); });
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 1);  // no substitution
  // The tree works on without the publisher.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}

//---------------------------------------------------------------- fault injection

TEST_F(Groot2Publisher, ReplacePreFailure_FallbackTakesOtherBranchUntilRemoved) {
  load(kFallback);
  auto* primary = findNode<SyncAction>(tree, "primary");
  auto* backup = findNode<SyncAction>(tree, "backup");
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(primary->ticks, 1);
  EXPECT_EQ(backup->ticks, 0);

  ok('I', hookJson(uidOf("primary"), kPre, kReplace, "FAILURE"));
  std::vector<NodeStatus> primary_statuses;
  auto subscription = primary->subscribeToStatusChange(
      [&](BT::TimePoint, const BT::TreeNode&, NodeStatus, NodeStatus now) {
        primary_statuses.push_back(now);
      });
  for (int i = 0; i < 3; i++) {
    ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  }
  EXPECT_EQ(primary->ticks, 1);  // never executed
  EXPECT_EQ(backup->ticks, 3);
  ASSERT_FALSE(primary_statuses.empty());
  EXPECT_EQ(primary_statuses.front(), NodeStatus::FAILURE);

  ok('R', uidJson(uidOf("primary"), kPre));
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(primary->ticks, 2);
  EXPECT_EQ(backup->ticks, 3);
}

TEST_F(Groot2Publisher, ReplacePreFailure_OnIfCondition_TakesElseBranch) {
  load(mainTree(R"(
  <IfThenElse>
    <TestCondition name="cond"/>
    <SyncAction name="then"/>
    <SyncAction name="else"/>
  </IfThenElse>)"));
  auto* cond = findNode<TestCondition>(tree, "cond");
  auto* then_branch = findNode<SyncAction>(tree, "then");
  auto* else_branch = findNode<SyncAction>(tree, "else");
  else_branch->result = NodeStatus::FAILURE;  // tells the branches apart
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(then_branch->ticks, 1);

  ok('I', hookJson(uidOf("cond"), kPre, kReplace, "FAILURE"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(cond->ticks, 1);
  EXPECT_EQ(then_branch->ticks, 1);
  EXPECT_EQ(else_branch->ticks, 1);

  ok('R', uidJson(uidOf("cond"), kPre));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(cond->ticks, 2);
  EXPECT_EQ(then_branch->ticks, 2);
}

TEST_F(Groot2Publisher, ReplacePostFailure_OverridesSuccessOfExecutedNode) {
  load(mainTree(R"(
  <Sequence>
    <SyncAction name="act"/>
  </Sequence>)"));
  auto* act = findNode<SyncAction>(tree, "act");
  ok('I', hookJson(uidOf("act"), kPost, kReplace, "FAILURE"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(act->ticks, 1);  // a POST hook lets the node run

  ok('R', uidJson(uidOf("act"), kPost));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(act->ticks, 2);
}

TEST_F(Groot2Publisher, ReplaceSkipped_ChangesNothing) {
  load(kFallback);
  ok('I', hookJson(uidOf("primary"), kPre, kReplace, "SKIPPED"));
  ok('I', hookJson(uidOf("primary"), kPost, kReplace, "RUNNING"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "primary")->ticks, 1);
  EXPECT_EQ(findNode<SyncAction>(tree, "backup")->ticks, 0);
}

//---------------------------------------------------------------- D, A, X, once

TEST_F(Groot2Publisher, HooksDump_PreBeforePostWithSortedKeys_UpdatedInPlace) {
  load(kFallback);
  EXPECT_EQ(ok('D'), Parts{"[]"});
  const uint16_t fallback = 1, primary = uidOf("primary");
  ASSERT_EQ(primary, 2);
  ok('I', "[" + hookJson(primary, kPost, kReplace, "FAILURE") + "," +
              hookJson(fallback, kPre, kBreakpoint, "SKIPPED") + "]");
  EXPECT_EQ(
      ok('D'),
      Parts{"[{\"desired_status\":\"SKIPPED\",\"enabled\":true,\"mode\":0,\"once\":false,"
            "\"position\":0,\"uid\":1},"
            "{\"desired_status\":\"FAILURE\",\"enabled\":true,\"mode\":1,\"once\":false,"
            "\"position\":1,\"uid\":2}]"});

  // Inserting for the same (position, uid) updates the hook.
  ok('I', hookJson(fallback, kPre, kReplace, "SUCCESS", true, false));
  const Parts updated = ok('D');
  ASSERT_EQ(updated.size(), 1u);
  const auto dump = nlohmann::json::parse(updated[0]);
  ASSERT_EQ(dump.size(), 2u);
  EXPECT_EQ(dump[0], nlohmann::json::parse(
                         hookJson(fallback, kPre, kReplace, "SUCCESS", true, false)));
  EXPECT_EQ(dump[1]["uid"], primary);

  ok('A');
  EXPECT_EQ(ok('D'), Parts{"[]"});
  // The hooks were uninstalled from the nodes.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(findNode<SyncAction>(tree, "primary")->ticks, 1);
}

TEST_F(Groot2Publisher, DisableAll_DisabledBreakpointDoesNotBlock) {
  load(kThreeActions);
  ok('I', hookJson(uidOf("target"), kPre, kBreakpoint, "FAILURE"));
  ok('I', hookJson(uidOf("after"), kPost, kReplace, "FAILURE"));
  ok('X');
  const Parts hooks = ok('D');
  ASSERT_EQ(hooks.size(), 1u);
  const auto dump = nlohmann::json::parse(hooks[0]);
  ASSERT_EQ(dump.size(), 2u);  // still installed
  EXPECT_EQ(dump[0]["enabled"], false);
  EXPECT_EQ(dump[1]["enabled"], false);

  ticker = std::make_unique<TickThread>(tree);
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);  // neither hook applied
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 1);
}

TEST_F(Groot2Publisher, OnceHook_FiresOnceThenDisappearsFromDump) {
  load(kFallback);
  auto* primary = findNode<SyncAction>(tree, "primary");
  auto* backup = findNode<SyncAction>(tree, "backup");
  ok('I', hookJson(uidOf("primary"), kPre, kReplace, "FAILURE", true));
  EXPECT_EQ(ok('D').at(0).find("\"once\":true") != std::string::npos, true);

  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(primary->ticks, 0);
  EXPECT_EQ(backup->ticks, 1);
  EXPECT_EQ(ok('D'), Parts{"[]"});

  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(primary->ticks, 1);
  EXPECT_EQ(backup->ticks, 1);
}

//---------------------------------------------------------------- recording

TEST_F(Groot2Publisher, Recording_TransitionsAreNineByteRecordsMovedOutByT) {
  load(mainTree(R"(
  <Sequence>
    <SyncAction name="a"/>
    <SyncAction name="b"/>
  </Sequence>)"));
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);  // not recorded

  const auto before = std::chrono::system_clock::now();
  const Parts started = ok('r', "start");
  const auto after = std::chrono::system_clock::now();
  ASSERT_EQ(started.size(), 1u);
  ASSERT_FALSE(started[0].empty());
  EXPECT_EQ(started[0].find_first_not_of("0123456789"), std::string::npos) << started[0];
  const auto to_us = [](auto t) {
    return std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch())
        .count();
  };
  const long long start_us = std::stoll(started[0]);
  EXPECT_GE(start_us, to_us(before));
  EXPECT_LE(start_us, to_us(after));
  EXPECT_EQ(ok('t'), Parts{""});  // starting cleared the buffer

  std::vector<std::pair<uint16_t, int>> expected;
  std::vector<BT::TreeNode::StatusChangeSubscriber> subscriptions;
  tree.applyVisitor([&](BT::TreeNode* node) {
    subscriptions.push_back(node->subscribeToStatusChange(
        [&](BT::TimePoint, const BT::TreeNode& n, NodeStatus, NodeStatus now) {
          expected.emplace_back(n.UID(), static_cast<int>(now));
        }));
  });
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);

  const Parts transitions = ok('t');
  ASSERT_EQ(transitions.size(), 1u);
  const std::string& records = transitions[0];
  ASSERT_EQ(records.size() % 9, 0u);
  std::vector<std::pair<uint16_t, int>> recorded;
  uint64_t previous_time = 0;
  for (size_t i = 0; i < records.size(); i += 9) {
    uint64_t time_us = 0;
    for (size_t k = 0; k < 6; k++) {
      time_us |= uint64_t(byteAt(records, i + k)) << (8 * k);
    }
    EXPECT_GE(time_us, previous_time);
    EXPECT_LT(time_us, 60'000'000u);  // offsets from the start, not absolute
    previous_time = time_us;
    recorded.emplace_back(uint16_t(byteAt(records, i + 6) | byteAt(records, i + 7) << 8),
                          int(byteAt(records, i + 8)));
  }
  EXPECT_EQ(recorded, expected);
  // Raw statuses (IDLE is 0, not 10 + previous): Sequence RUNNING first.
  ASSERT_GE(recorded.size(), 4u);
  EXPECT_EQ(recorded[0], (std::pair<uint16_t, int>{1, 1}));
  EXPECT_EQ(recorded[1], (std::pair<uint16_t, int>{2, 2}));
  EXPECT_EQ(recorded[2], (std::pair<uint16_t, int>{3, 2}));
  EXPECT_EQ(std::count(recorded.begin(), recorded.end(), std::pair<uint16_t, int>{2, 0}),
            2);

  EXPECT_EQ(ok('t'), Parts{""});  // moved out

  EXPECT_EQ(ok('r', "stop"), Parts{});
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(ok('t'), Parts{""});
}

//---------------------------------------------------------------- heartbeat

// With a delay of 0 the client is "gone" before any hook exists: acting only
// when that changed, the heartbeat never disabled the breakpoint inserted
// next, and the tick waited there for good (docs: a breakpoint never
// deadlocks the program).
TEST_F(Groot2Publisher, Heartbeat_ZeroDelay_ABreakpointInsertedLaterIsReleased) {
  load(kThreeActions);
  publisher->setMaxHeartbeatDelay(milliseconds(0));
  std::this_thread::sleep_for(milliseconds(50));  // the heartbeat has seen it
  ok('I', hookJson(uidOf("target"), kPre, kBreakpoint, "SKIPPED"));
  ticker = std::make_unique<TickThread>(tree);
  ASSERT_TRUE(ticker->waitDone(milliseconds(5000)));
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);  // disabled: no substitution
}

// A PUB socket receives subscriptions; unbounded, one peer's 17 MB
// subscription took seconds of the tick thread's send and a GB of memory.
// Such a peer is now disconnected (by the size limit) as it sends it.
TEST_F(Groot2Publisher, APeerSendingAHugeSubscriptionIsDisconnected) {
  load(kThreeActions);
  zmq::socket_t peer(groot2_test::clientContext(), zmq::socket_type::sub);
  peer.set(zmq::sockopt::linger, 0);
  peer.set(zmq::sockopt::reconnect_ivl, 10000);  // one connection to watch
  zmq::socket_t events(groot2_test::clientContext(), zmq::socket_type::pair);
  const std::string address = "inproc://huge_subscription_monitor";
  ASSERT_EQ(zmq_socket_monitor(peer.handle(), address.c_str(),
                               ZMQ_EVENT_CONNECTED | ZMQ_EVENT_DISCONNECTED),
            0);
  events.connect(address);
  events.set(zmq::sockopt::rcvtimeo, 5000);
  peer.connect("tcp://127.0.0.1:" + std::to_string(port + 1));
  const auto next_event = [&]() -> int {
    zmq::message_t header;
    if (!events.recv(header) || header.size() < 2) {
      return 0;
    }
    zmq::message_t endpoint;
    (void)events.recv(endpoint);
    uint16_t event = 0;
    std::memcpy(&event, header.data(), sizeof event);
    return event;
  };
  ASSERT_EQ(next_event(), ZMQ_EVENT_CONNECTED);
  // 4 KB: over the limit (a SUB keeps its topics in a trie, one level per
  // byte; the 17 MB one would overflow the stack of this socket's own reaper).
  peer.set(zmq::sockopt::subscribe, std::string(4096, 'x'));
  EXPECT_EQ(next_event(), ZMQ_EVENT_DISCONNECTED);
  zmq_socket_monitor(peer.handle(), nullptr, 0);
}

TEST_F(Groot2Publisher, Heartbeat_ClientSilent_BlockedBreakpointReleased) {
  load(kThreeActions);
  EXPECT_EQ(publisher->maxHeartbeatDelay(), milliseconds(5000));
  Subscriber sub(port);
  const auto start = std::chrono::steady_clock::now();  // before the last request
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
  auto* target = findNode<SyncAction>(tree, "target");

  // Blocked; now the client goes silent with a short heartbeat delay.
  publisher->setMaxHeartbeatDelay(milliseconds(50));
  EXPECT_EQ(publisher->maxHeartbeatDelay(), milliseconds(50));
  ASSERT_TRUE(ticker->waitDone(milliseconds(3000)));
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(45));
  EXPECT_EQ(ticker->result(), NodeStatus::SUCCESS);  // disabled: no substitution
  EXPECT_EQ(target->ticks, 1);

  // The client is back: the hooks the heartbeat disabled are enabled again.
  EXPECT_TRUE(waitUntil([&] {
    const Parts hooks = ok('D');
    return hooks.size() == 1 && hooks[0].find("\"enabled\":true") != std::string::npos;
  }));
}

//---------------------------------------------------------------- entries held at a
// breakpoint

namespace {

// Holds its port's entry locked while it ticks its child, as a node that
// edits a shared structure in place (getLockedPortContent) does.
class HoldEntryWhileTicking : public BT::DecoratorNode {
 public:
  HoldEntryWhileTicking(const std::string& name, const BT::NodeConfig& config)
      : DecoratorNode(name, config) {}
  static BT::PortsList providedPorts() { return {BT::BidirectionalPort<int>("value")}; }
  NodeStatus tick() override {
    const auto held = getLockedPortContent("value");
    const NodeStatus status = child()->executeTick();
    if (status != NodeStatus::RUNNING) {
      resetChild();
    }
    return status;
  }
};

const std::string kHeldEntry = mainTree(R"(
  <Sequence>
    <Script code="held := 1; free := 2"/>
    <SyncAction name="before"/>
    <HoldEntry value="{held}">
      <SyncAction name="target"/>
    </HoldEntry>
    <SyncAction name="after"/>
  </Sequence>)");

}  // namespace

// The tick thread stopped at a breakpoint under that node keeps the entry
// for as long as the breakpoint waits. `B` waited for it: the server
// answered nothing else, the heartbeat released the breakpoint 5 s later,
// and the `U` queued behind the `B` then let the next stop pass.
TEST_F(Groot2Publisher,
       Blackboard_EntryLockedAtABreakpoint_ExportedAsNullAfterTheLockWait) {
  factory.registerNodeType<HoldEntryWhileTicking>("HoldEntry");
  load(kHeldEntry);
  Subscriber sub(port);
  ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));

  const auto start = std::chrono::steady_clock::now();
  const Parts held = ok('B', "Main");
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(2000));
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(nlohmann::json::from_msgpack(held[0]),
            nlohmann::json::parse(R"({"Main":{"held":null,"free":2}})"));
  EXPECT_FALSE(ticker->done());  // still stopped at the breakpoint

  ok('U', unlockJson(uidOf("target"), "FAILURE"));
  ASSERT_TRUE(ticker->waitDone());
  EXPECT_EQ(ticker->result(), NodeStatus::FAILURE);
  EXPECT_EQ(findNode<SyncAction>(tree, "target")->ticks, 0);
  const Parts free = ok('B', "Main");  // the entry is free again
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(nlohmann::json::from_msgpack(free[0]),
            nlohmann::json::parse(R"({"Main":{"held":1,"free":2}})"));
}

// The client counts as alive while the server answers a request (a `B` of a
// large blackboard takes seconds), and the delay runs from the reply. Here
// the `B` waits 100 ms for the held entry, longer than the delay: the
// heartbeat released the breakpoint during it, and the `U` queued behind it
// came too late. A run tests this only if its `B` ran while the tick was
// stopped (the held entry is null in the reply); a thread stalled for longer
// than the delay (before the `B`, or between its reply and the `U`) makes a
// release legitimate, so such a run is tried again.
TEST_F(Groot2Publisher, Heartbeat_ClientAliveWhileARequestIsAnswered) {
  factory.registerNodeType<HoldEntryWhileTicking>("HoldEntry");
  load(kHeldEntry);
  Subscriber sub(port);
  Client second(port);
  const uint16_t target = uidOf("target");
  bool held_until_unlocked = false;
  for (int attempt = 0; attempt < 5 && !held_until_unlocked; attempt++) {
    publisher->setMaxHeartbeatDelay(milliseconds(5000));
    ok('A');
    ASSERT_NO_FATAL_FAILURE(blockAtBreakpoint(sub, "target"));
    std::atomic<bool> sending{false};
    std::thread unlock([&] {
      while (!sending.load()) {
        std::this_thread::sleep_for(milliseconds(1));
      }
      std::this_thread::sleep_for(milliseconds(15));  // queued behind the `B`
      second.request('U', unlockJson(target, "FAILURE"));
    });
    ok('S');
    publisher->setMaxHeartbeatDelay(milliseconds(30));
    sending = true;
    const Parts reply = ok('B', "Main");
    unlock.join();
    ASSERT_TRUE(ticker->waitDone());
    const bool answered_while_stopped =
        reply.size() == 1 &&
        nlohmann::json::from_msgpack(reply[0]) ==
            nlohmann::json::parse(R"({"Main":{"held":null,"free":2}})");
    held_until_unlocked =
        answered_while_stopped && ticker->result() == NodeStatus::FAILURE;
    ticker->join();
  }
  EXPECT_TRUE(held_until_unlocked);
}
