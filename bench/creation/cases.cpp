// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tree creation from XML text.
//   create/N  one step = createTreeFromText() of the mixed tree of N nodes
//             (common/mixed_tree.h) + clearRegisteredBehaviorTrees(), so XML
//             parsing, validation, instantiation and remapping are counted and
//             the parsed documents do not pile up. The created trees are kept
//             until settle(): destruction is not measured.
#include <behaviortree_cpp/bt_factory.h>

#include "common/bench_nodes.h"
#include "common/mixed_tree.h"
#include "common/tree_workload.h"

namespace canopy_bench {

namespace {
class CreationWorkload final : public Workload {
 public:
  explicit CreationWorkload(int node_count) : xml_(mixedTreeXml(node_count)) {
    registerBenchNodes(factory_);
    creates_trees = true;
    step();
    nodes_per_step = static_cast<double>(countTreeNodes(made_.back()));
    settle();
  }

  int step() override {
    auto blackboard = BT::Blackboard::create();
    seedMixedTree(*blackboard);
    made_.push_back(factory_.createTreeFromText(xml_, blackboard));
    factory_.clearRegisteredBehaviorTrees();
    return static_cast<int>(made_.back().subtrees.size());
  }

  void settle() override { made_.clear(); }
  void prepare(long rounds) override { made_.reserve(static_cast<size_t>(rounds)); }
  int warmUpSteps() const override { return 1; }

 private:
  BT::BehaviorTreeFactory factory_;
  std::string xml_;
  std::vector<BT::Tree> made_;
};
}  // namespace

void addCreationFamilies(FamilyList& out) {
  out.push_back({"create",
                 "createTreeFromText of the mixed tree of N nodes",
                 {100, 1000, 10000},
                 [](int n) { return std::make_unique<CreationWorkload>(n); }});
}

}  // namespace canopy_bench
