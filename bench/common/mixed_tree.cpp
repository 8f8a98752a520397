// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "common/mixed_tree.h"

#include <cstdint>

#include <behaviortree_cpp/blackboard.h>

#include "common/xml_text.h"

namespace canopy_bench {

namespace {
struct Module {
  const char* xml;
  int nodes;  // instantiated nodes, SubTree contents included
};

// Sense: 8 nodes, reached through explicit remapping (src -> x, dst -> y).
const char* const kSenseTree =
    "<BehaviorTree ID=\"Sense\">\n<Sequence>\n"
    "<ScriptCondition code=\"src &gt;= 0\"/>\n"
    "<IncrementInt in=\"{src}\" out=\"{dst}\"/>\n"
    "<Fallback><IsNotOk/><IsOk/></Fallback>\n"
    "<ForceSuccess><Noop/></ForceSuccess>\n"
    "</Sequence>\n</BehaviorTree>\n";

// Act: 6 nodes, reached with _autoremap (reads x, writes z and w of the parent).
const char* const kActTree =
    "<BehaviorTree ID=\"Act\">\n<Sequence>\n"
    "<Script code=\"z := x * 2\"/>\n"
    "<IncrementInt in=\"{x}\" out=\"{w}\"/>\n"
    "<Inverter><IsNotOk/></Inverter>\n"
    "<ReadDouble in=\"0.5\"/>\n"
    "</Sequence>\n</BehaviorTree>\n";

// Ordered by size, largest first: module() takes the first one that fits.
// No Repeat or SequenceWithMemory: in 4.x they yield RUNNING between
// children (cycles), and a RUNNING module leaves the rest of the tree
// unticked on alternate ticks.
const Module kModules[] = {
    {"<SubTree ID=\"Sense\" src=\"{x}\" dst=\"{y}\"/>", 9},
    {"<SubTree ID=\"Act\" _autoremap=\"true\"/>", 7},
    {"<Fallback><IsNotOk/><ScriptCondition code=\"x &gt; 0\"/><Noop/></Fallback>", 4},
    {"<ReactiveSequence><IsOk/><IncrementInt in=\"{x}\" out=\"{y}\"/>"
     "<Script code=\"z := x + 1\"/></ReactiveSequence>",
     4},
    {"<Parallel success_count=\"-1\" failure_count=\"1\"><Noop/><ReadDouble in=\"2.5\"/>"
     "<AlwaysSuccess/></Parallel>",
     4},
    {"<Fallback><ForceFailure><Noop/></ForceFailure><IsOk/></Fallback>", 4},
    {"<IfThenElse><IsOk/><Noop/><IsNotOk/></IfThenElse>", 4},
    {"<ReactiveFallback><IsNotOk/><IsOk/></ReactiveFallback>", 3},
    {"<ForceSuccess><Inverter><Noop _skipIf=\"skip\"/></Inverter></ForceSuccess>", 3},
    {"<RetryUntilSuccessful num_attempts=\"3\"><IsOk/></RetryUntilSuccessful>", 2},
    {"<Inverter><IsNotOk/></Inverter>", 2},
    {"<IncrementInt in=\"{x}\" out=\"{w}\"/>", 1},
    {"<Noop/>", 1},
};
constexpr int kModuleCount = sizeof(kModules) / sizeof(kModules[0]);

const char* const kGroupTags[] = {"Sequence", "Sequence", "Sequence", "ReactiveSequence"};

class MixedTreeWriter {
 public:
  std::string write(int node_count) {
    out_.clear();
    if (node_count < 3) {
      // The main tree needs one root element.
      out_ = node_count <= 1 ? "<Noop/>\n" : "<Inverter><IsNotOk/></Inverter>\n";
    } else {
      group(node_count);
    }
    return xml::document(out_, std::string(kSenseTree) + kActTree);
  }

 private:
  // xorshift32: deterministic, no <random> distribution differences.
  uint32_t roll(uint32_t bound) {
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 17;
    rng_ ^= rng_ << 5;
    return rng_ % bound;
  }

  // Appends exactly `budget` (>= 3) nodes: a group element and its children.
  void group(int budget) {
    const char* tag = kGroupTags[roll(4)];
    out_ += std::string("<") + tag + " name=\"g" + std::to_string(serial_++) + "\">\n";
    int left = budget - 1;
    while (left > 0) {
      if (left > 24 && roll(3) == 0) {
        const int share = 3 + static_cast<int>(roll(static_cast<uint32_t>(left / 2)));
        group(share);
        left -= share;
      } else {
        left -= module(left);
      }
    }
    out_ += std::string("</") + tag + ">\n";
  }

  // Appends one module of at most `budget` nodes; returns its size.
  int module(int budget) {
    const int pick = static_cast<int>(roll(kModuleCount));
    for (int i = pick; i < kModuleCount; ++i) {
      if (kModules[i].nodes <= budget) {
        out_ += kModules[i].xml;
        out_ += '\n';
        return kModules[i].nodes;
      }
    }
    out_ += "<Noop/>\n";
    return 1;
  }

  std::string out_;
  uint32_t rng_ = 0x9e3779b9u;
  int serial_ = 0;
};
}  // namespace

std::string mixedTreeXml(int node_count) { return MixedTreeWriter().write(node_count); }

void seedMixedTree(BT::Blackboard& blackboard) {
  blackboard.set("x", 1);
  blackboard.set("y", 0);
  blackboard.set("z", 0);
  blackboard.set("w", 0);
  blackboard.set("skip", false);
}

}  // namespace canopy_bench
