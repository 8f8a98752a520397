// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include <cstdio>
#include <iostream>

#include "behaviortree_cpp/loggers/bt_cout_logger.h"

namespace BT {

StdCoutLogger::StdCoutLogger(const BT::Tree& tree)
    : StatusChangeLogger(tree.rootNode()) {}

StdCoutLogger::~StdCoutLogger() { unsubscribeFromTreeChanges(); }

void StdCoutLogger::callback(Duration timestamp, const TreeNode& node,
                             NodeStatus prev_status, NodeStatus status) {
  constexpr size_t kNameWidth = 25;
  const double seconds = std::chrono::duration<double>(timestamp).count();
  char stamp[64];
  std::snprintf(stamp, sizeof(stamp), "[%.3f]: ", seconds);
  const std::string& name = node.name();
  std::cout << stamp << name
            << std::string(name.size() < kNameWidth ? kNameWidth - name.size() : 0, ' ')
            << ' ' << toStr(prev_status, true) << " -> " << toStr(status, true)
            << std::endl;
}

void StdCoutLogger::flush() { std::cout << std::flush; }

}  // namespace BT
