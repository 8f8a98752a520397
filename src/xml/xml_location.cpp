// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "xml/xml_location.h"

#include "behaviortree_cpp/utils/strcat.hpp"
#include "util/strings.h"

namespace BT::detail {

std::string locatedMessage(const XmlLocation& where, std::string_view message,
                           std::string_view hint) {
  std::string out;
  StrAppend(out, where.file.empty() ? kTextDocumentName : where.file, ":",
            std::to_string(where.line), ": ", message);
  if (!where.tree.empty() || !where.node.empty()) {
    out += " (";
    if (!where.tree.empty()) {
      StrAppend(out, "in tree '", shownInMessage(where.tree), "'");
    }
    if (!where.node.empty()) {
      StrAppend(out, where.tree.empty() ? "" : ", ", "node '", shownInMessage(where.node), "'");
    }
    out += ")";
  }
  out += hint;
  return out;
}

}  // namespace BT::detail
