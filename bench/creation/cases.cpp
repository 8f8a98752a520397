// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tree creation from XML text.
//   create/N  one step = createTreeFromText() of the mixed tree of N nodes
//             (common/mixed_tree.h) + clearRegisteredBehaviorTrees(), so XML
//             parsing, validation, instantiation and remapping are counted and
//             the parsed documents do not pile up. The created trees are kept
//             until settle(): destruction is not measured.
//   create_among/N  one step = createTree(ID) of a 3-node tree of a factory
//             with N trees registered: creation must not depend on N.
#include <behaviortree_cpp/bt_factory.h>

#include <string>
#include <vector>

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
// createTree(ID) of one small tree of a factory with N trees registered
// (one document), cycling through them. Each creation cost O(N) before
// 2026-12-25 (a scan of every registered tree for documents to free):
// creating each of 20,000 trees of one file took 56 s under ASan.
class CreationAmongManyWorkload final : public Workload {
 public:
  explicit CreationAmongManyWorkload(int tree_count) : tree_count_(tree_count) {
    registerBenchNodes(factory_);
    creates_trees = true;
    std::string xml = "<root BTCPP_format=\"4\">\n";
    for (int i = 0; i < tree_count; i++) {
      xml += "<BehaviorTree ID=\"T" + std::to_string(i) +
             "\"><Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence></BehaviorTree>\n";
    }
    xml += "</root>\n";
    factory_.registerBehaviorTreeFromText(xml);
    ids_.reserve(static_cast<size_t>(tree_count));
    for (int i = 0; i < tree_count; i++) {
      ids_.push_back("T" + std::to_string(i));
    }
    step();
    nodes_per_step = static_cast<double>(countTreeNodes(made_.back()));
    settle();
  }

  int step() override {
    made_.push_back(factory_.createTree(ids_[next_]));
    next_ = (next_ + 1) % static_cast<size_t>(tree_count_);
    return static_cast<int>(made_.back().subtrees.size());
  }

  void settle() override { made_.clear(); }
  void prepare(long rounds) override { made_.reserve(static_cast<size_t>(rounds)); }
  int warmUpSteps() const override { return 1; }

 private:
  int tree_count_;
  BT::BehaviorTreeFactory factory_;
  std::vector<std::string> ids_;
  size_t next_ = 0;
  std::vector<BT::Tree> made_;
};
}  // namespace

void addCreationFamilies(FamilyList& out) {
  out.push_back({"create_among",
                 "createTree(ID) of a 3-node tree of a factory with N trees registered",
                 {10, 10000},
                 [](int n) { return std::make_unique<CreationAmongManyWorkload>(n); }});
  out.push_back({"create",
                 "createTreeFromText of the mixed tree of N nodes",
                 {100, 1000, 10000},
                 [](int n) { return std::make_unique<CreationWorkload>(n); }});
}

}  // namespace canopy_bench
