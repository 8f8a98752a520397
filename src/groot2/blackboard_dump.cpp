// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "groot2/blackboard_dump.h"

#include <stdexcept>

#include "behaviortree_cpp/json_export.h"

namespace BT::detail {

namespace {

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> names;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(';', start), text.size());
    names.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return names;
}

}  // namespace

nlohmann::json dumpBlackboards(const std::string& names,
                               const NamedBlackboards& subtrees) {
  nlohmann::json doc;  // null until something matches
  const Blackboard* exported_root = nullptr;
  for (const std::string& name : splitNames(names)) {
    for (const auto& [subtree_name, blackboard] : subtrees) {
      if (subtree_name != name) {
        continue;
      }
      const Blackboard* root = blackboard->rootBlackboard();
      if (name == "ROOT" && (root != blackboard.get() || exported_root != nullptr)) {
        throw std::runtime_error(
            "blackboard dump request uses reserved name [ROOT] together with an external "
            "root "
            "blackboard export");
      }
      doc[name] = ExportBlackboardToJSON(*blackboard);
      if (root != blackboard.get() && root != exported_root) {
        if (exported_root != nullptr) {
          throw std::runtime_error(
              "blackboard dump request spans multiple external root blackboards");
        }
        if (doc.contains("ROOT")) {
          throw std::runtime_error(
              "blackboard dump request would overwrite subtree [ROOT] with an external "
              "root "
              "blackboard export");
        }
        doc["ROOT"] = ExportBlackboardToJSON(*root);
        exported_root = root;
      }
      break;
    }
  }
  return doc;
}

}  // namespace BT::detail
