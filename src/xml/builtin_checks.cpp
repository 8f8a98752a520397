// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Problems of built-in nodes that BehaviorTree.CPP only reports when the node
// is ticked. Valid programs may carry such a node in a branch they never
// reach, so these are warnings (errors in strict mode), never silent.
#include <charconv>
#include <string_view>

#include "util/strings.h"
#include "xml/tree_builder.h"

namespace BT::detail {

namespace {

// Ports the built-in nodes read on every tick and throw for when missing.
// A flat table compared by string_view: most built-in nodes have no entry,
// and a length mismatch rejects one in a couple of instructions.
struct MandatoryPorts {
  std::string_view id;
  std::string_view ports[2];
  std::string_view thrown;  // how the node's error starts, before "[port]"
};
constexpr MandatoryPorts kMandatoryPorts[] = {
    {"Repeat", {"num_cycles", {}}, "Missing parameter "},
    {"RetryUntilSuccessful", {"num_attempts", {}}, "Missing parameter "},
    {"Delay", {"delay_msec", {}}, "Missing parameter "},
    {"Timeout", {"msec", {}}, "Missing parameter "},
    {"Sleep", {"msec", {}}, "Missing parameter "},
    {"SetBlackboard", {"value", "output_key"}, "missing port "},
    {"UnsetBlackboard", {"key", {}}, "missing input port "},
};

// The literal integer of a port, if the XML gives one.
std::optional<int> literalInt(const NodeConfig& config, const std::string& port) {
  auto it = config.input_ports.find(port);
  if (it == config.input_ports.end() || TreeNode::isBlackboardPointer(it->second)) {
    return std::nullopt;
  }
  int value = 0;
  const auto& text = it->second;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc()) {
    return std::nullopt;
  }
  return value;
}

int resolveThreshold(int threshold, size_t children) {
  return threshold < 0 ? std::max(static_cast<int>(children) + threshold + 1, 0) : threshold;
}

void checkThreshold(const NodeConfig& config, const std::string& id, const std::string& port,
                    size_t children, std::vector<std::string>& problems) {
  if (auto value = literalInt(config, port)) {
    const int resolved = resolveThreshold(*value, children);
    if (resolved > static_cast<int>(children)) {
      problems.push_back(StrCat("<", id, "> has ", port, "=", std::to_string(*value), " but only ",
                                std::to_string(children),
                                " children: BehaviorTree.CPP throws \"Number of children is less "
                                "than threshold\" when it is ticked"));
    }
  }
}

// A literal of a NodeStatus input port that the node returns: anything
// but SUCCESS, FAILURE, RUNNING or SKIPPED throws (a pointer, `{x}` or `=`,
// is read from the blackboard and not checked).
void checkStatusLiteral(const NodeConfig& config, const std::string& id,
                        const std::string& port, std::string_view read_when,
                        std::string_view returned_when,
                        std::vector<std::string>& problems) {
  auto it = config.input_ports.find(port);
  StringView key;
  if (it == config.input_ports.end() || remappedKey(port, it->second, key)) {
    return;
  }
  const std::string& text = it->second;
  if (text == "SUCCESS" || text == "FAILURE" || text == "RUNNING" || text == "SKIPPED") {
    return;
  }
  const std::string_view when = text == "IDLE" ? returned_when : read_when;
  problems.push_back(StrCat("<", id, "> has ", port, "=\"", shownInMessage(text),
                            "\", which is not SUCCESS, FAILURE, RUNNING or SKIPPED: it "
                            "throws when ",
                            when));
}

}  // namespace

std::vector<std::string> builtinNodeProblems(const std::string& id, const NodeConfig& config,
                                             size_t children) {
  std::vector<std::string> problems;
  const std::string_view name = id;
  for (const MandatoryPorts& mandatory : kMandatoryPorts) {
    if (mandatory.id != name) {
      continue;
    }
    for (const std::string_view port : mandatory.ports) {
      if (!port.empty() && config.input_ports.count(std::string(port)) == 0) {
        problems.push_back(StrCat("<", id, "> has no port [", port,
                                  "]: it throws \"", mandatory.thrown, "[", port,
                                  "]\" when it is ticked"));
      }
    }
  }
  // The entry SetBlackboard writes, given as a literal: an empty name is
  // refused by the blackboard when the node is ticked.
  if (name == "SetBlackboard") {
    auto it = config.input_ports.find("output_key");
    if (it != config.input_ports.end() && (it->second.empty() || it->second == "@")) {
      problems.push_back(StrCat("<", id, "> has output_key=\"", it->second,
                                "\": a blackboard entry needs a name, the node throws when it "
                                "is ticked"));
    }
  }
  // A status port has no string converter (an enum, as in 4.x), so its
  // literal is not checked as the other ports' are: Precondition's `else`
  // is read at every tick, the Loop nodes' `if_empty` when nothing is left
  // to pop, and a name that is no status throws then, IDLE (which no node
  // may return) when it is returned.
  if (name == "Precondition") {
    checkStatusLiteral(config, id, "else", "it is ticked", "its condition is false",
                       problems);
  } else if (name == "LoopInt" || name == "LoopBool" || name == "LoopDouble" ||
             name == "LoopString") {
    checkStatusLiteral(config, id, "if_empty", "nothing is left to pop",
                       "nothing is left to pop", problems);
  }
  if (name == "Parallel") {
    checkThreshold(config, id, "success_count", children, problems);
    checkThreshold(config, id, "failure_count", children, problems);
  } else if (name == "ParallelAll") {
    checkThreshold(config, id, "max_failures", children, problems);
  } else if (name == "IfThenElse" || name == "WhileDoElse") {
    if (children != 2 && children != 3) {
      problems.push_back(StrCat("<", id, "> must have either 2 or 3 children, it has ",
                                std::to_string(children), ": it throws when it is ticked"));
    }
  } else if (id.rfind("Switch", 0) == 0 && id.size() == 7 && id[6] >= '2' && id[6] <= '6') {
    const size_t expected = static_cast<size_t>(id[6] - '0') + 1;
    if (children != expected) {
      problems.push_back(StrCat("<", id, "> must have ", std::to_string(expected),
                                " children (the cases and a default), it has ",
                                std::to_string(children), ": it throws when it is ticked"));
    }
  }
  return problems;
}

}  // namespace BT::detail
