// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "groot2/blackboard_dump.h"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "json/blackboard_export.h"

namespace BT::detail {

namespace {

// The subtrees the request names, each once, in the order of its first
// mention (the order decides which error an ambiguous request gets). A name
// picks the first subtree of that name, and exporting it twice gives the same
// document: one pass over the text, memory per subtree, not per name (a
// string per name made a 15 MiB request of ';' cost about 640 MB, and one
// name repeated a million times was exported a million times).
std::vector<size_t> requestedSubtrees(std::string_view text,
                                      const NamedBlackboards& subtrees) {
  std::unordered_map<std::string_view, size_t> index_of;
  for (size_t i = 0; i < subtrees.size(); i++) {
    index_of.emplace(subtrees[i].first, i);
  }
  std::vector<size_t> picked;
  std::vector<bool> taken(subtrees.size(), false);
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = std::min(text.find(';', start), text.size());
    const auto found = index_of.find(text.substr(start, end - start));
    if (found != index_of.end() && !taken[found->second]) {
      taken[found->second] = true;
      picked.push_back(found->second);
    }
    start = end + 1;
  }
  return picked;
}

}  // namespace

nlohmann::json dumpBlackboards(const std::string& names, const NamedBlackboards& subtrees,
                               std::chrono::nanoseconds lock_wait) {
  nlohmann::json doc;  // null until something matches
  const Blackboard* exported_root = nullptr;
  for (const size_t index : requestedSubtrees(names, subtrees)) {
    const std::string& name = subtrees[index].first;
    const Blackboard::Ptr& blackboard = subtrees[index].second;
    const Blackboard* root = blackboard->rootBlackboard();
    if (name == "ROOT" && (root != blackboard.get() || exported_root != nullptr)) {
      throw std::runtime_error(
          "blackboard dump request uses reserved name [ROOT] together with an external "
          "root blackboard export");
    }
    doc[name] = exportBlackboardWaitingAtMost(*blackboard, lock_wait);
    if (root != blackboard.get() && root != exported_root) {
      if (exported_root != nullptr) {
        throw std::runtime_error(
            "blackboard dump request spans multiple external root blackboards");
      }
      if (doc.contains("ROOT")) {
        throw std::runtime_error(
            "blackboard dump request would overwrite subtree [ROOT] with an external "
            "root blackboard export");
      }
      doc["ROOT"] = exportBlackboardWaitingAtMost(*root, lock_wait);
      exported_root = root;
    }
  }
  return doc;
}

}  // namespace BT::detail
