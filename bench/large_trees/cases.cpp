// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Ticking big trees: where caches and memory layout start to matter.
//   mixed/N  the generated mixed tree of N nodes (common/mixed_tree.h):
//            controls, decorators, SubTrees with remapping and _autoremap,
//            ports, scripts, _skipIf; nodes/tick is counted (Fallbacks stop
//            early, so fewer than N nodes tick).
// (sequence/10000 belongs to the tick_overhead family.)
#include "common/mixed_tree.h"
#include "common/tree_workload.h"

namespace canopy_bench {

void addLargeTreeFamilies(FamilyList& out) {
  out.push_back({"mixed",
                 "generated tree of N nodes: controls, SubTrees, ports, scripts",
                 {1000, 10000},
                 [](int n) {
                   auto workload =
                       std::make_unique<TreeWorkload>();  // nodes/tick: counted
                   workload->build(mixedTreeXml(n), seedMixedTree);
                   return workload;
                 }});
}

}  // namespace canopy_bench
