// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Scripting: a Sequence of N script-driven leaves.
//   script_assign/N     Script "a := a + 1"                        N+1 nodes/tick
//   script_condition/N  ScriptCondition "a > 10 && b != 'x'"       N+1
//   skipif_false/N      Noop _skipIf="skip", skip == false (runs)  N+1
//   skipif_true/N       the same, skip == true (skipped)           N+1
//   script_compare/N    ScriptCondition "a > 10" (one comparison)   N+1
//   script_derive/N     Script "z := a * 2" (read one, write another) N+1
#include "common/tree_workload.h"
#include "common/xml_text.h"

namespace canopy_bench {

namespace {
WorkloadPtr skipIf(int n, bool skip) {
  return makeSequenceOf("<Noop _skipIf=\"skip\"/>", n,
                        [skip](BT::Blackboard& bb) { bb.set("skip", skip); });
}
}  // namespace

void addScriptingFamilies(FamilyList& out) {
  out.push_back({"script_assign", "N x Script \"a := a + 1\"", {1, 100}, [](int n) {
                   return makeSequenceOf("<Script code=\"a := a + 1\"/>", n,
                                         [](BT::Blackboard& bb) { bb.set("a", 0); });
                 }});
  out.push_back({"script_condition",
                 "N x ScriptCondition \"a > 10 && b != 'x'\"",
                 {1, 100},
                 [](int n) {
                   return makeSequenceOf(
                       "<ScriptCondition code=\"a &gt; 10 &amp;&amp; b != 'x'\"/>", n,
                       [](BT::Blackboard& bb) {
                         bb.set("a", 20);
                         bb.set("b", std::string("y"));
                       });
                 }});
  out.push_back({"script_compare", "N x ScriptCondition \"a > 10\"", {1, 100}, [](int n) {
                   return makeSequenceOf("<ScriptCondition code=\"a &gt; 10\"/>", n,
                                         [](BT::Blackboard& bb) { bb.set("a", 20); });
                 }});
  out.push_back({"script_derive", "N x Script \"z := a * 2\"", {1, 100}, [](int n) {
                   return makeSequenceOf("<Script code=\"z := a * 2\"/>", n,
                                         [](BT::Blackboard& bb) {
                                           bb.set("a", 21);
                                           bb.set("z", 0);
                                         });
                 }});
  out.push_back({"skipif_false", "N x Noop with a false _skipIf", {1, 100}, [](int n) {
                   return skipIf(n, false);
                 }});
  out.push_back({"skipif_true", "N x Noop with a true _skipIf", {1, 100}, [](int n) {
                   return skipIf(n, true);
                 }});
}

}  // namespace canopy_bench
