// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tutorial 5: subtrees. A robot crosses a door: if it is closed it tries to
// open it, then up to five times to pick the lock (it gives way at the
// third attempt), and smashes it only if that fails. The trees are in
// crossdoor.xml; every status change except those back to IDLE is printed,
// tick by tick.
#include <iostream>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/bt_cout_logger.h"

namespace {

class CrossDoor {
 public:
  void registerNodes(BT::BehaviorTreeFactory& factory) {
    factory.registerSimpleCondition("IsDoorClosed", [this](BT::TreeNode&) {
      std::cout << "  (the door is " << (door_open_ ? "open" : "closed") << ")" << std::endl;
      return door_open_ ? BT::NodeStatus::FAILURE : BT::NodeStatus::SUCCESS;
    });
    factory.registerSimpleAction("PassThroughDoor", [this](BT::TreeNode&) {
      std::cout << "  (walking through the door)" << std::endl;
      return door_open_ ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
    });
    factory.registerSimpleAction("OpenDoor", [this](BT::TreeNode&) {
      std::cout << "  (opening: the door is " << (door_locked_ ? "locked" : "not locked") << ")"
                << std::endl;
      return door_locked_ ? BT::NodeStatus::FAILURE : BT::NodeStatus::SUCCESS;
    });
    factory.registerSimpleAction("PickLock", [this](BT::TreeNode&) {
      // The lock gives way at the third attempt.
      pick_attempts_++;
      std::cout << "  (picking the lock, attempt " << pick_attempts_ << ")" << std::endl;
      if (pick_attempts_ < 3) {
        return BT::NodeStatus::FAILURE;
      }
      door_locked_ = false;
      door_open_ = true;
      return BT::NodeStatus::SUCCESS;
    });
    factory.registerSimpleAction("SmashDoor", [this](BT::TreeNode&) {
      door_locked_ = false;
      door_open_ = true;
      return BT::NodeStatus::SUCCESS;
    });
  }

 private:
  bool door_open_ = false;
  bool door_locked_ = true;
  int pick_attempts_ = 0;
};

}  // namespace

int main() {
  BT::BehaviorTreeFactory factory;
  CrossDoor cross_door;
  cross_door.registerNodes(factory);

  auto tree = factory.createTreeFromFile(std::string(CANOPY_EXAMPLES_DIR) + "/crossdoor.xml");
  BT::printTreeRecursively(tree.rootNode());

  BT::StdCoutLogger logger(tree);
  logger.enableTransitionToIdle(false);

  BT::NodeStatus status = BT::NodeStatus::RUNNING;
  for (int tick = 1; status == BT::NodeStatus::RUNNING; tick++) {
    std::cout << "--- tick " << tick << " ---" << std::endl;
    status = tree.tickExactlyOnce();
  }
  std::cout << "result: " << BT::toStr(status) << std::endl;
  return status == BT::NodeStatus::SUCCESS ? 0 : 1;
}
