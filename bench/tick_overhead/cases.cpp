// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Tick overhead of the built-in controls and decorators: N trivial leaves
// under one control, or a chain of N decorators. Same shapes as the shared
// reference benchmark, so instructions per node compare with BT.CPP 4.10.
//   sequence/N  Sequence of N Noop                         N+1 nodes/tick
//   fallback/N  Fallback of N IsNotOk                      N+1
//   reactive/N  ReactiveSequence of N IsOk + KeepRunning   N+2
//   deep/N      N decorators (Inverter, ForceSuccess, ...) around Noop   N+1
//   parallel/N  Parallel(success_count=-1) of N Noop       N+1
//   parallel_all/N  ParallelAll of N Noop                  N+1
#include "common/tree_workload.h"
#include "common/xml_text.h"

namespace canopy_bench {

namespace {
WorkloadPtr underControl(const std::string& control, const std::string& attrs,
                         const std::string& children, double nodes) {
  auto workload = std::make_unique<TreeWorkload>(nodes);
  workload->build(xml::document(xml::element(control, attrs, children)));
  return workload;
}

WorkloadPtr decoratorChain(int depth) {
  std::string open;
  std::string close;
  for (int i = 0; i < depth; ++i) {
    const std::string tag = (i % 2 == 0) ? "Inverter" : "ForceSuccess";
    open += "<" + tag + ">";
    close.insert(0, "</" + tag + ">");
  }
  auto workload = std::make_unique<TreeWorkload>(depth + 1.0);
  workload->build(xml::document(open + "<Noop/>" + close + "\n"));
  return workload;
}
}  // namespace

void addTickOverheadFamilies(FamilyList& out) {
  out.push_back({"sequence", "Sequence of N Noop", {1, 10, 100, 1000, 10000}, [](int n) {
                   return underControl("Sequence", "", xml::repeated("<Noop/>", n),
                                       n + 1.0);
                 }});
  out.push_back({"fallback", "Fallback of N IsNotOk", {10, 100, 1000}, [](int n) {
                   return underControl("Fallback", "", xml::repeated("<IsNotOk/>", n),
                                       n + 1.0);
                 }});
  out.push_back({"reactive",
                 "ReactiveSequence of N IsOk, then KeepRunning",
                 {10, 100, 1000},
                 [](int n) {
                   return underControl("ReactiveSequence", "",
                                       xml::repeated("<IsOk/>", n) + "<KeepRunning/>\n",
                                       n + 2.0);
                 }});
  out.push_back(
      {"deep", "N nested decorators around one Noop", {10, 100}, decoratorChain});
  out.push_back(
      {"parallel", "Parallel (all must succeed) of N Noop", {10, 100, 1000}, [](int n) {
         return underControl("Parallel", "success_count=\"-1\" failure_count=\"1\"",
                             xml::repeated("<Noop/>", n), n + 1.0);
       }});
  out.push_back({"parallel_all", "ParallelAll of N Noop", {10, 100, 1000}, [](int n) {
                   return underControl("ParallelAll", "", xml::repeated("<Noop/>", n),
                                       n + 1.0);
                 }});
}

}  // namespace canopy_bench
