// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Port and blackboard access: a Sequence of N leaves that each read (and
// IncrementInt also writes) one port every tick.
//   port_int/N             IncrementInt in={a} out={b}                N+1 nodes/tick
//   port_string8/N         ReadString in={s}, s is 8 chars            N+1
//   port_string64/N        same, 64 chars (past the small-string buffer)
//   port_double_literal/N  ReadDouble in="3.14159" (parsed literal)   N+1
//   port_subtree3/N        port_int inside 3 nested SubTrees, each
//                          remapping both ports to its parent's        N+4
#include "common/tree_workload.h"
#include "common/xml_text.h"

namespace canopy_bench {

namespace {
WorkloadPtr stringReads(int n, size_t length) {
  return makeSequenceOf("<ReadString in=\"{s}\"/>", n, [length](BT::Blackboard& bb) {
    bb.set("s", std::string(length, 'k'));
  });
}

// Main -> Outer -> Middle -> Inner; each level maps (src, dst) onto the
// parent's pair, so every access from Inner resolves through three remappings.
WorkloadPtr nestedSubtrees(int n) {
  const std::string outer = xml::behaviorTree(
      "Outer", "<SubTree ID=\"Middle\" src=\"{src}\" dst=\"{dst}\"/>\n");
  const std::string middle = xml::behaviorTree(
      "Middle", "<SubTree ID=\"Inner\" src=\"{src}\" dst=\"{dst}\"/>\n");
  const std::string inner = xml::behaviorTree(
      "Inner",
      xml::element("Sequence", "",
                   xml::repeated("<IncrementInt in=\"{src}\" out=\"{dst}\"/>", n)));
  auto workload = std::make_unique<TreeWorkload>(n + 4.0);
  workload->build(xml::document("<SubTree ID=\"Outer\" src=\"{x}\" dst=\"{y}\"/>\n",
                                outer + middle + inner),
                  [](BT::Blackboard& bb) {
                    bb.set("x", 1);
                    bb.set("y", 0);
                  });
  return workload;
}
}  // namespace

void addPortFamilies(FamilyList& out) {
  out.push_back({"port_int", "N x getInput<int> + setOutput<int>", {1, 100}, [](int n) {
                   return makeSequenceOf("<IncrementInt in=\"{a}\" out=\"{b}\"/>", n,
                                         [](BT::Blackboard& bb) {
                                           bb.set("a", 1);
                                           bb.set("b", 0);
                                         });
                 }});
  out.push_back(
      {"port_string8", "N x getInput<std::string>, 8 chars", {1, 100}, [](int n) {
         return stringReads(n, 8);
       }});
  out.push_back(
      {"port_string64", "N x getInput<std::string>, 64 chars", {1, 100}, [](int n) {
         return stringReads(n, 64);
       }});
  out.push_back(
      {"port_double_literal", "N x getInput<double> of a literal", {1, 100}, [](int n) {
         return makeSequenceOf("<ReadDouble in=\"3.14159\"/>", n, {});
       }});
  out.push_back({"port_subtree3",
                 "port_int through 3 levels of SubTree remapping",
                 {1, 100},
                 nestedSubtrees});
}

}  // namespace canopy_bench
