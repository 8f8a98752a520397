// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A 10 kHz control loop, the way an application runs a tree: one step is
// one loop iteration (tickOnce() + pacing), not one bare tick.
//
//   ReactiveSequence
//     ScriptCondition  battery > 20            re-checked every tick
//     Sequence
//       Script         episodes := episodes + 1  (once per episode)
//       Timeout 1000 ms                          (a timer armed per episode)
//         FollowPath   StatefulActionNode: N onRunning() steps, writes progress
//
//   tickloop_manual/N  ManualClock; pacing is Tree::sleep(100 us), which
//                      advances the virtual clock (the timer service is told).
//   tickloop_steady/N  steady clock; pacing is the deadline bookkeeping of a
//                      real loop (read the clock, next deadline += 100 us),
//                      without actually sleeping.
// N = iterations per episode (100: a 10 ms episode). nodes/tick is counted.
#include <chrono>

#include <behaviortree_cpp/clock.h>

#include "common/tree_workload.h"
#include "common/xml_text.h"

namespace canopy_bench {

namespace {
constexpr std::chrono::microseconds kPeriod{100};  // 10 kHz

class FollowPath final : public BT::StatefulActionNode {
 public:
  using BT::StatefulActionNode::StatefulActionNode;
  static BT::PortsList providedPorts() {
    return {BT::InputPort<int>("steps"), BT::OutputPort<int>("progress")};
  }
  BT::NodeStatus onStart() override {
    auto steps = getInput<int>("steps");
    if (!steps) {
      throw BT::RuntimeError(fullPath(), ": ", steps.error());
    }
    steps_ = steps.value();
    done_ = 0;
    return BT::NodeStatus::RUNNING;
  }
  BT::NodeStatus onRunning() override {
    ++done_;
    auto written = setOutput("progress", done_);
    if (!written) {
      throw BT::RuntimeError(fullPath(), ": ", written.error());
    }
    return done_ >= steps_ ? BT::NodeStatus::SUCCESS : BT::NodeStatus::RUNNING;
  }
  void onHalted() override {}

 private:
  int steps_ = 0;
  int done_ = 0;
};

const char* const kLoopTree =
    "<ReactiveSequence name=\"mission\">\n"
    "<ScriptCondition code=\"battery &gt; 20\"/>\n"
    "<Sequence>\n"
    "<Script code=\"episodes := episodes + 1\"/>\n"
    "<Timeout msec=\"1000\"><FollowPath steps=\"{steps}\" "
    "progress=\"{progress}\"/></Timeout>\n"
    "</Sequence>\n"
    "</ReactiveSequence>\n";

class TickLoopWorkload final : public TreeWorkload {
 public:
  TickLoopWorkload(int steps_per_episode, bool manual_clock) {
    factory().registerNodeType<FollowPath>("FollowPath");
    if (manual_clock) {
      manual_ = std::make_shared<BT::ManualClock>();
      factory().setClock(manual_);
    }
    build(xml::document(kLoopTree), [steps_per_episode](BT::Blackboard& bb) {
      bb.set("battery", 80.0);
      bb.set("episodes", 0);
      bb.set("steps", steps_per_episode);
      bb.set("progress", 0);
    });
    clock_ = tree().clock();
    deadline_ = clock_->now();
  }

  int step() override {
    const auto status = tree().tickOnce();
    if (manual_) {
      tree().sleep(kPeriod);
    } else {
      deadline_ += kPeriod;
      const auto now = clock_->now();
      if (now > deadline_) {
        deadline_ = now;  // overran: a real loop would not try to catch up
      }
    }
    return static_cast<int>(status);
  }

 private:
  std::shared_ptr<BT::ManualClock> manual_;
  std::shared_ptr<BT::TreeClock> clock_;
  std::chrono::nanoseconds deadline_{0};
};
}  // namespace

void addTickLoopFamilies(FamilyList& out) {
  out.push_back({"tickloop_manual",
                 "10 kHz loop, ManualClock, N iterations per episode",
                 {100},
                 [](int n) { return std::make_unique<TickLoopWorkload>(n, true); }});
  out.push_back({"tickloop_steady",
                 "10 kHz loop, steady clock, N iterations per episode",
                 {100},
                 [](int n) { return std::make_unique<TickLoopWorkload>(n, false); }});
}

}  // namespace canopy_bench
