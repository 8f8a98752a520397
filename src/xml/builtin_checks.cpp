// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Problems of built-in nodes that BehaviorTree.CPP only reports when the node
// is ticked. Valid programs may carry such a node in a branch they never
// reach, so these are warnings (errors in strict mode), never silent.
#include <charconv>
#include <map>

#include "xml/tree_builder.h"

namespace BT::detail {

namespace {

// Ports the built-in nodes read on every tick and throw for when missing.
const std::map<std::string, std::vector<std::string>>& mandatoryPorts() {
  static const std::map<std::string, std::vector<std::string>> ports = {
      {"Repeat", {"num_cycles"}},        {"RetryUntilSuccessful", {"num_attempts"}},
      {"Delay", {"delay_msec"}},         {"Timeout", {"msec"}},
      {"Sleep", {"msec"}},               {"SetBlackboard", {"value", "output_key"}},
      {"UnsetBlackboard", {"key"}},
  };
  return ports;
}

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

}  // namespace

std::vector<std::string> builtinNodeProblems(const std::string& id, const NodeConfig& config,
                                             size_t children) {
  std::vector<std::string> problems;
  if (auto mandatory = mandatoryPorts().find(id); mandatory != mandatoryPorts().end()) {
    for (const auto& port : mandatory->second) {
      if (config.input_ports.count(port) == 0) {
        problems.push_back(StrCat("<", id, "> has no port [", port,
                                  "]: it throws \"Missing parameter [", port,
                                  "]\" when it is ticked"));
      }
    }
  }
  if (id == "Parallel") {
    checkThreshold(config, id, "success_count", children, problems);
    checkThreshold(config, id, "failure_count", children, problems);
  } else if (id == "ParallelAll") {
    checkThreshold(config, id, "max_failures", children, problems);
  } else if (id == "IfThenElse" || id == "WhileDoElse") {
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
