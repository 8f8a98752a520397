// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "common/xml_text.h"

namespace canopy_bench::xml {

std::string document(const std::string& main_body, const std::string& more_trees) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n" +
         behaviorTree("Main", main_body) + more_trees + "</root>\n";
}

std::string behaviorTree(const std::string& id, const std::string& body) {
  return "<BehaviorTree ID=\"" + id + "\">\n" + body + "</BehaviorTree>\n";
}

std::string element(const std::string& tag, const std::string& attrs,
                    const std::string& children) {
  std::string open = "<" + tag;
  if (!attrs.empty()) {
    open += " " + attrs;
  }
  return open + ">\n" + children + "</" + tag + ">\n";
}

std::string repeated(const std::string& fragment, int count) {
  std::string out;
  out.reserve((fragment.size() + 1) * static_cast<size_t>(count > 0 ? count : 0));
  for (int i = 0; i < count; ++i) {
    out += fragment;
    out += '\n';
  }
  return out;
}

}  // namespace canopy_bench::xml
