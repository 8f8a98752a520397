// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// The usual workload: one tree built from XML text, ticked once per step
// with Tree::tickExactlyOnce(), optionally watched by loggers.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <behaviortree_cpp/bt_factory.h>
#include <behaviortree_cpp/loggers/abstract_logger.h>

#include "common/workload.h"

namespace canopy_bench {

/// Owns a factory (with the bench nodes registered), the tree and what
/// observes it; destroys them loggers first, then tree, then factory.
class TreeWorkload : public Workload {
 public:
  using Seed = std::function<void(BT::Blackboard&)>;

  /// `nodes_per_tick`: executeTick() calls per tick, 0 to have them counted.
  explicit TreeWorkload(double nodes_per_tick = 0);
  ~TreeWorkload() override;

  /// Creates the tree from `xml_text`; `seed` fills the root blackboard first.
  /// Throws what createTreeFromText() throws.
  void build(const std::string& xml_text, const Seed& seed = {});

  /// Keeps `logger` alive as long as the tree (destroyed before it).
  void attach(std::shared_ptr<BT::StatusChangeLogger> logger);

  /// A fresh path in the temp directory, removed (with `-journal`/`-wal`
  /// siblings) when this workload is destroyed.
  std::filesystem::path tempFile(const std::string& extension);

  /// Sends file descriptor 1 to /dev/null until destruction (StdCoutLogger).
  void silenceStdout();

  BT::BehaviorTreeFactory& factory() { return factory_; }
  BT::Tree& tree() { return tree_; }

  int step() override { return static_cast<int>(tree_.tickExactlyOnce()); }
  bool installCountingHook(const std::function<void()>& hook) override;

 private:
  BT::BehaviorTreeFactory factory_;
  BT::Tree tree_;
  std::vector<std::shared_ptr<BT::StatusChangeLogger>> loggers_;
  std::vector<std::filesystem::path> temp_files_;
  int saved_stdout_ = -1;
};

/// A TreeWorkload ticking <Sequence> of `count` copies of `leaf` (count+1 nodes/tick).
std::unique_ptr<TreeWorkload> makeSequenceOf(const std::string& leaf, int count,
                                             const TreeWorkload::Seed& seed = {});

/// Number of nodes instantiated in `tree`, SubTree nodes and their contents included.
size_t countTreeNodes(const BT::Tree& tree);

}  // namespace canopy_bench
