// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#pragma once

#include <string>

#include "behaviortree_cpp/bt_factory.h"
#include "behaviortree_cpp/loggers/abstract_logger.h"

namespace BT {

/// Prints one line per transition on std::cout:
/// "[<seconds>]: <name, padded to 25> <PREV> -> <NEW>" (statuses in colour).
class StdCoutLogger : public StatusChangeLogger {
 public:
  explicit StdCoutLogger(const BT::Tree& tree);
  ~StdCoutLogger() override;

  void callback(Duration timestamp, const TreeNode& node, NodeStatus prev_status,
                NodeStatus status) override;
  void flush() override;

 private:
  std::string line_;  // reused for every line: no allocation once grown
};

}  // namespace BT
